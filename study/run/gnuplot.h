#ifndef WALKOPT_STUDY_RUN_GNUPLOT_H_
#define WALKOPT_STUDY_RUN_GNUPLOT_H_

#include <cstddef>
#include <string>

namespace walkopt {

// Talking to gnuplot, shared by `study plot` and `study bench`'s ECDF figures.

// "set terminal pngcairo ..." (plain `png` when cairo is unavailable). Throws
// std::runtime_error naming the package to install when gnuplot is not on PATH.
std::string GnuplotTerminal(int width, int height);
// Runs gnuplot on a script; throws std::runtime_error with gnuplot's own message on failure.
void RunGnuplot(const std::string& script_path);
// Line colour and dash of the i-th series of a figure.
std::string SeriesStyle(size_t i);
// A single-quoted gnuplot string literal.
std::string GnuplotString(const std::string& text);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_GNUPLOT_H_
