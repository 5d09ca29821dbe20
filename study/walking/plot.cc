// `study plot`: the gnuplot scripts of the paper's Figures 11-14. The data they draw is read
// by study/walking/plot_data.cc.
#include "study/walking/plot.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "base/config_reader.h"
#include "study/run/gnuplot.h"
#include "study/run/results_writer.h"
#include "study/walking/check.h"
#include "study/walking/pareto_plot.h"
#include "study/walking/plot_data.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;
using plot_internal::FigureData;
using plot_internal::Line;
using plot_internal::Trace;

// Blocks separated by two blank lines, for gnuplot's `index`.
std::string LinesData(const std::vector<Line>& lines) {
  std::ostringstream out;
  for (const Line& line : lines) {
    out << "# " << line.label << "\n";
    for (const auto& [x, y] : line.xy) out << FormatDouble(x) << " " << FormatDouble(y) << "\n";
    out << "\n\n";
  }
  return out.str();
}

std::string Header(const std::string& png, const std::string& title, int w, int h) {
  return GnuplotTerminal(w, h) + "\nset output " + GnuplotString(png) + "\nset title " +
         GnuplotString(title) + "\nset grid\n";
}

std::string Render(const fs::path& out, const std::string& stem, const std::string& script) {
  WriteFileAtomic(out / (stem + ".gp"), script);
  RunGnuplot((out / (stem + ".gp")).string());
  return (out / (stem + ".png")).string();
}

std::string PlotBoxes(const fs::path& out, const FigureData& d) {
  std::ostringstream box, outliers;
  for (const auto& [g, b] : d.boxes) {
    box << FormatDouble(g) << " " << FormatDouble(b.quartiles.q1) << " "
        << FormatDouble(b.whisker_low) << " " << FormatDouble(b.whisker_high) << " "
        << FormatDouble(b.quartiles.q3) << " " << FormatDouble(b.quartiles.median) << "\n";
    for (double v : b.outliers) outliers << FormatDouble(g) << " " << FormatDouble(v) << "\n";
  }
  WriteFileAtomic(out / "fig11_scores.dat", box.str());
  WriteFileAtomic(out / "fig11_outliers.dat", outliers.str());
  std::ostringstream gp;
  gp << Header("fig11_scores.png", "Score distribution per generation (" + d.boxes_source + ")",
               900, 560)
     << "set xlabel 'generation'\nset ylabel " << GnuplotString(d.score_label) << "\n"
     << "set boxwidth 0.6 absolute\nset style fill solid 0.35 border -1\nset key top left\n"
     << "set xrange [" << d.boxes.front().first - 1 << ":" << d.boxes.back().first + 1 << "]\n"
     << (d.boxes.size() <= 30 ? "set xtics 1\n" : "")
     << "plot 'fig11_scores.dat' using 1:2:3:4:5 with candlesticks whiskerbars 0.5 "
        "lc rgb '#3060b0' title 'quartiles, whiskers', \\\n"
        "     '' using 1:6:6:6:6 with candlesticks lc rgb 'black' lw 2 title 'median'";
  if (!outliers.str().empty()) {
    gp << ", \\\n     'fig11_outliers.dat' using 1:2 with points pt 6 ps 0.6 "
          "lc rgb '#3060b0' title 'outliers'";
  }
  gp << "\n";
  return Render(out, "fig11_scores", gp.str());
}

std::string PlotLines(const fs::path& out, const std::string& stem, const std::string& title,
                      const std::vector<Line>& lines, bool by_generation) {
  WriteFileAtomic(out / (stem + ".dat"), LinesData(lines));
  std::ostringstream gp;
  gp << Header(stem + ".png", title, 900, 600)
     << "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset key outside right top\n";
  if (by_generation) {  // light to dark blue as generations pass
    const double lo = lines.front().key, hi = lines.back().key;
    gp << "set palette defined (0 '#9ecae1', 1 '#08306b')\nset cblabel 'generation'\n"
       << "set cbrange [" << (lo < hi ? lo : lo - 1) << ":" << (lo < hi ? hi : hi + 1) << "]\n";
    if (hi - lo <= 20) gp << "set cbtics 1\n";  // whole generations only
  }
  std::ostringstream ends;  // where each run stopped (a fall, or the distance limit)
  for (const Line& line : lines) {
    if (!line.xy.empty()) {
      ends << FormatDouble(line.xy.back().first) << " " << FormatDouble(line.xy.back().second);
    }
    ends << "\n\n\n";
  }
  if (!by_generation) WriteFileAtomic(out / (stem + "_ends.dat"), ends.str());
  gp << "plot";
  for (size_t i = 0; i < lines.size(); ++i) {
    gp << (i ? ", \\\n     " : " ") << GnuplotString(stem + ".dat") << " index " << i
       << " using 1:2 with lines lw 2 ";
    if (by_generation) {
      gp << "lc palette cb " << FormatDouble(lines[i].key) << " notitle";
    } else {
      gp << SeriesStyle(i) << " title " << GnuplotString(lines[i].label) << ", \\\n     "
         << GnuplotString(stem + "_ends.dat") << " index " << i << " using 1:2 with points pt 7 "
         << "ps 1 " << SeriesStyle(i) << " notitle";
    }
  }
  gp << "\n";
  return Render(out, stem, gp.str());
}

// Figure 13 as a bar per long run: the distance it reached, coloured by whether it fell, with
// the paper's 50 m mark and 200 m cap.
std::string PlotLongDistances(const fs::path& out, const FigureData& d) {
  std::ostringstream data;
  data << "# run distance_m fell (1, 0; -1 not recorded)\n";
  int lo = d.long_distances.front().run, hi = lo, past_mark = 0, reached_cap = 0;
  double longest = 0;
  bool categories[3] = {false, false, false};  // not recorded, did not fall, fell
  for (const auto& r : d.long_distances) {
    data << r.run << " " << FormatDouble(r.distance_m) << " " << r.fell << "\n";
    lo = std::min(lo, r.run);
    hi = std::max(hi, r.run);
    longest = std::max(longest, r.distance_m);
    past_mark += r.distance_m >= kLongTestMarkMeters;
    reached_cap += r.distance_m >= kLongTestCapMeters - 1e-6;
    categories[r.fell + 1] = true;
  }
  WriteFileAtomic(out / "fig13_long_distances.dat", data.str());
  const std::string n = std::to_string(d.long_distances.size());
  const std::string title = "Long test: distance reached per run (no time limit, up to " +
                            FormatDouble(kLongTestCapMeters) + " m): " + std::to_string(past_mark) +
                            "/" + n + " past " + FormatDouble(kLongTestMarkMeters) + " m, " +
                            std::to_string(reached_cap) + "/" + n + " reached " +
                            FormatDouble(kLongTestCapMeters) + " m";
  std::ostringstream gp;
  gp << Header("fig13_long_distances.png", title, 900, 560)
     << "set xlabel 'long run'\nset ylabel 'distance from the start (m)'\n"
     << "set style fill solid 0.6 border -1\nset boxwidth 0.7 absolute\n"
     << "set key outside right top\nset grid noxtics\n"
     << "set xrange [" << lo - 0.6 << ":" << hi + 0.6 << "]\n"
     << (hi - lo <= 30 ? "set xtics 1\n" : "")
     << "set yrange [0:" << FormatDouble(std::max(1.1 * kLongTestCapMeters, 1.1 * longest))
     << "]\nplot";
  static const struct {
    int fell;
    const char* colour;
    const char* title;
  } kCategories[] = {
      {-1, "#1f77b4", "distance"}, {0, "#2ca02c", "did not fall"}, {1, "#d62728", "fell"}};
  const char* sep = " ";
  for (const auto& c : kCategories) {
    if (!categories[c.fell + 1]) continue;  // gnuplot rejects a series without points
    gp << sep << "'fig13_long_distances.dat' using 1:($3 == " << c.fell
       << " ? $2 : 1/0) with boxes lc rgb '" << c.colour << "' title '" << c.title << "'";
    sep = ", \\\n     ";
  }
  gp << sep << "'fig13_long_distances.dat' using 1:2:(sprintf('%.1f', $2)) with labels "
     << "offset 0,0.7 notitle" << sep << FormatDouble(kLongTestMarkMeters)
     << " with lines dt 2 lw 2 lc rgb '#555555' title '" << FormatDouble(kLongTestMarkMeters)
     << " m'" << sep << FormatDouble(kLongTestCapMeters)
     << " with lines dt 3 lw 2 lc rgb 'black' title '" << FormatDouble(kLongTestCapMeters)
     << " m (cap)'\n";
  return Render(out, "fig13_long_distances", gp.str());
}

std::string PlotJoints(const fs::path& out, const FigureData& d) {
  std::ostringstream data;
  for (const Trace& t : d.traces) {
    data << "# " << t.label << ": " << t.file << "\n";
    for (const auto& row : t.rows) {
      for (size_t c = 0; c < row.size(); ++c) data << (c ? " " : "") << FormatDouble(row[c]);
      data << "\n";
    }
    data << "\n\n";
  }
  WriteFileAtomic(out / "fig14_joints.dat", data.str());
  const size_t n = d.joints.size();
  const size_t cols = n > 1 ? 2 : 1, rows = (n + cols - 1) / cols;
  std::ostringstream gp;
  gp << GnuplotTerminal(1000, static_cast<int>(280 * rows + 60))
     << "\nset output 'fig14_joints.png'\nset grid\n"
     << "set multiplot layout " << rows << "," << cols
     << " title 'Joint commands of the best individual'\n"
     << "set xlabel 't (s)'\nset ylabel 'angle (rad)'\nset key top right opaque\n";
  for (size_t j = 0; j < n; ++j) {
    gp << "set title " << GnuplotString(d.joints[j]) << "\nplot";
    for (size_t i = 0; i < d.traces.size(); ++i) {
      gp << (i ? "," : "") << " 'fig14_joints.dat' index " << i << " using 1:" << j + 2
         << " with lines lw 2 lc " << i + 1 << " title " << GnuplotString(d.traces[i].label);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  return Render(out, "fig14_joints", gp.str());
}

}  // namespace

PlotResult PlotStudyResults(const PlotOptions& options) {
  const fs::path dir(options.results_dir);
  if (!fs::is_directory(dir)) throw ConfigError(options.results_dir + ": no such directory");
  const fs::path out = options.out_dir.empty() ? dir / "plots" : fs::path(options.out_dir);
  if (!(options.t_to > options.t_from)) {
    throw ConfigError("--t-to: must be greater than --t-from (" + FormatDouble(options.t_from) +
                      ")");
  }
  // Read everything first, so bad input leaves nothing half-written.
  const FigureData data =
      plot_internal::LoadFigureData(options, fs::absolute(out).lexically_normal());
  const FrontFigureData front = LoadFrontFigureData(dir);
  if (data.boxes.empty() && data.generations.empty() && data.long_runs.empty() &&
      data.long_distances.empty() && data.traces.empty()) {
    throw ConfigError(options.results_dir +
                      ": nothing to plot (no evaluations.csv, generations.csv, "
                      "trajectories/gen_*.csv, long_runs.csv, long_run_*.csv or --trace)");
  }
  GnuplotTerminal(100, 100);  // fails here, before any output, when gnuplot is missing
  fs::create_directories(out);
  PlotResult result;
  std::vector<std::string>& written = result.written;
  if (!data.boxes.empty()) written.push_back(PlotBoxes(out, data));
  for (const std::string& png : PlotFrontFigures(out, front)) written.push_back(png);
  if (!data.generations.empty()) {
    written.push_back(PlotLines(out, "fig12_trajectories",
                                "Torso trajectory of each generation's best", data.generations,
                                true));
  }
  if (!data.long_runs.empty()) {
    written.push_back(PlotLines(out, "fig13_long_runs", "Long runs of the best individual",
                                data.long_runs, false));
  }
  if (!data.long_distances.empty()) {
    written.push_back(PlotLongDistances(out, data));
  } else {
    result.skipped.push_back("skipped Figure 13 (distance reached by each long run): " +
                             (data.has_long_runs_csv
                                  ? (dir / "long_runs.csv").string() + " holds no runs"
                                  : "no " + (dir / "long_runs.csv").string()) +
                             "; `study check` on a flat study writes it");
  }
  if (!data.traces.empty()) written.push_back(PlotJoints(out, data));
  return result;
}

}  // namespace walkopt
