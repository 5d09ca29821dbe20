#ifndef WALKOPT_STUDY_RUN_TEXT_FORMAT_H_
#define WALKOPT_STUDY_RUN_TEXT_FORMAT_H_

#include <cstddef>
#include <string>

namespace walkopt {

// `v` with `digits` decimals ("%.*f"), for progress lines and reports.
std::string FormatFixed(double v, int digits);
// `s` right-aligned in `width` columns (unchanged when longer).
std::string PadLeft(const std::string& s, size_t width);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_TEXT_FORMAT_H_
