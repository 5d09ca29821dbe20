#include "study/walking/pareto_plot.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "base/config_reader.h"
#include "study/run/csv_table.h"
#include "study/run/gnuplot.h"
#include "study/run/results_writer.h"
#include "study/run/text_format.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  return out;
}

double Number(const fs::path& file, size_t row, const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw ConfigError(file.string() + ": row " + std::to_string(row) + ": bad number '" + text + "'");
}

// pareto.csv: generation, index, objectives..., genes...; the objectives are the columns
// before the first gene, which the header names after evaluations.csv's.
void LoadFronts(const fs::path& file, FrontFigureData& d) {
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(file.string() + ": empty");
  const std::vector<std::string> header = Cells(line);
  const fs::path evaluations = file.parent_path() / "evaluations.csv";
  std::ifstream ev(evaluations);
  std::string ev_header;
  std::getline(ev, ev_header);
  const std::vector<std::string> ev_cells = Cells(ev_header);
  // Its genes are evaluations.csv's (index, generation, seed, genes...): the objectives are the
  // columns before the first gene.
  const std::string first_gene = ev_cells.size() > 3 ? ev_cells[3] : "";
  size_t m = 0;
  while (2 + m < header.size() && header[2 + m] != first_gene) ++m;
  d.objectives.assign(header.begin() + 2, header.begin() + 2 + static_cast<long>(m));
  size_t row = 1;
  while (std::getline(in, line)) {
    ++row;
    const std::vector<std::string> c = Cells(line);
    if (c.size() != header.size()) {
      throw ConfigError(file.string() + ": row " + std::to_string(row) + " has " +
                        std::to_string(c.size()) + " columns, expected " +
                        std::to_string(header.size()));
    }
    const long long generation = static_cast<long long>(Number(file, row, c[0]));
    std::vector<double> f;
    for (size_t i = 0; i < m; ++i) f.push_back(Number(file, row, c[2 + i]));
    if (d.first.empty() || generation == d.first_generation) {
      d.first_generation = generation;
      d.first.push_back(f);
    }
    if (generation != d.last_generation) d.last.clear();
    d.last_generation = generation;
    d.last.push_back(f);
  }
}

void LoadHypervolume(const fs::path& file, FrontFigureData& d) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  size_t row = 1;
  while (std::getline(in, line)) {
    ++row;
    const std::vector<std::string> c = Cells(line);
    if (c.size() != 4)
      throw ConfigError(file.string() + ": row " + std::to_string(row) + " has " +
                        std::to_string(c.size()) + " columns, expected 4");
    d.hypervolume.emplace_back(Number(file, row, c[1]), Number(file, row, c[3]));
  }
}

// pareto_rescored.csv: label, index, the objectives rescored, ...; index -1 marks a gait.
void LoadRescored(const fs::path& file, FrontFigureData& d) {
  const CsvTable t = ReadCsv(file.string());
  const int label = t.Column("label"), index = t.Column("index");
  if (label < 0 || index < 0 || d.objectives.size() != 2) return;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<double> f;
    for (const std::string& o : d.objectives) {
      const int c = t.Column(o);
      if (c < 0) throw ConfigError(file.string() + ": no column " + o);
      f.push_back(t.Number(r, c));
    }
    if (t.Number(r, index) >= 0) {
      d.rescored.push_back(f);
    } else {
      d.gaits.emplace_back(t.rows[r][static_cast<size_t>(label)], f);
    }
  }
}

std::string Points(const std::vector<std::vector<double>>& front) {
  std::ostringstream out;
  for (const auto& f : front) out << FormatDouble(f[0]) << " " << FormatDouble(f[1]) << "\n";
  return out.str();
}

// The box around the fronts (first, last, rescored) with a margin; gaits far from the front
// are drawn on its edge, their values in the legend, so they do not squash the front.
struct Box {
  double lo[2], hi[2];
  bool Inside(const std::vector<double>& f) const {
    return f[0] >= lo[0] && f[0] <= hi[0] && f[1] >= lo[1] && f[1] <= hi[1];
  }
  std::vector<double> Clamp(const std::vector<double>& f) const {
    return {std::clamp(f[0], lo[0], hi[0]), std::clamp(f[1], lo[1], hi[1])};
  }
};

Box FrontBox(const FrontFigureData& d);

// With gaits beside the front, the axes hold the front's box (gaits outside sit on its edge).
std::string RangeLines(const FrontFigureData& d) {
  if (d.gaits.empty()) return "";
  const Box b = FrontBox(d);
  return "set xrange [" + FormatDouble(b.lo[0]) + ":" + FormatDouble(b.hi[0]) + "]\nset yrange [" +
         FormatDouble(b.lo[1]) + ":" + FormatDouble(b.hi[1]) + "]\n";
}

Box FrontBox(const FrontFigureData& d) {
  Box b{{1e300, 1e300}, {-1e300, -1e300}};
  for (const auto* set : {&d.first, &d.last, &d.rescored}) {
    for (const auto& f : *set) {
      for (int k = 0; k < 2; ++k) {
        b.lo[k] = std::min(b.lo[k], f[k]);
        b.hi[k] = std::max(b.hi[k], f[k]);
      }
    }
  }
  for (int k = 0; k < 2; ++k) {
    const double margin = std::max(0.25 * (b.hi[k] - b.lo[k]), 0.05 * std::abs(b.hi[k]) + 1e-3);
    b.lo[k] -= margin;
    b.hi[k] += margin;
  }
  return b;
}

std::string Render(const fs::path& out, const std::string& stem, const std::string& script) {
  WriteFileAtomic(out / (stem + ".gp"), script);
  RunGnuplot((out / (stem + ".gp")).string());
  return (out / (stem + ".png")).string();
}

}  // namespace

FrontFigureData LoadFrontFigureData(const fs::path& dir) {
  FrontFigureData d;
  if (fs::exists(dir / "pareto.csv")) LoadFronts(dir / "pareto.csv", d);
  if (fs::exists(dir / "hypervolume.csv")) LoadHypervolume(dir / "hypervolume.csv", d);
  if (fs::exists(dir / "pareto_rescored.csv")) LoadRescored(dir / "pareto_rescored.csv", d);
  return d;
}

std::vector<std::string> PlotFrontFigures(const fs::path& out, const FrontFigureData& d) {
  std::vector<std::string> written;
  if (d.objectives.size() == 2 && !d.last.empty()) {
    WriteFileAtomic(out / "pareto_first.dat", Points(d.first));
    WriteFileAtomic(out / "pareto_last.dat", Points(d.last));
    std::ostringstream gp;
    gp << GnuplotTerminal(800, 640) << "\nset output 'pareto_front.png'\nset title "
       << GnuplotString("Non-dominated set after the first and the last generation") << "\n"
       << "set grid\nset key outside below\nset xlabel " << GnuplotString(d.objectives[0])
       << "\nset ylabel " << GnuplotString(d.objectives[1]) << "\n"
       << RangeLines(d) << "plot 'pareto_first.dat' using 1:2 with points pt 6 ps 1 title "
       << GnuplotString("generation " + std::to_string(d.first_generation)) << ", \\\n"
       << "     'pareto_last.dat' using 1:2 with points pt 7 ps 1 title "
       << GnuplotString("generation " + std::to_string(d.last_generation));
    if (!d.rescored.empty()) {
      WriteFileAtomic(out / "pareto_rescored.dat", Points(d.rescored));
      gp << ", \\\n     'pareto_rescored.dat' using 1:2 with points pt 4 ps 1.2 title "
         << GnuplotString("last front rescored on unseen runs");
    }
    const Box box = FrontBox(d);
    for (size_t g = 0; g < d.gaits.size(); ++g) {
      const std::string file = "pareto_gait" + std::to_string(g + 1) + ".dat";
      const std::vector<double>& f = d.gaits[g].second;
      std::string title = d.gaits[g].first + " (unseen runs)";
      if (!box.Inside(f)) {
        title += ", off the chart at " + FormatFixed(f[0], 3) + ", " + FormatFixed(f[1], 3);
      }
      WriteFileAtomic(out / file, Points({box.Clamp(f)}));
      gp << ", \\\n     '" << file << "' using 1:2 with points pt " << 9 + 2 * static_cast<int>(g)
         << " ps 2 title " << GnuplotString(title);
    }
    gp << "\n";
    written.push_back(Render(out, "pareto_front", gp.str()));
  }
  if (!d.hypervolume.empty()) {
    std::ostringstream data;
    for (const auto& [e, hv] : d.hypervolume)
      data << FormatDouble(e) << " " << FormatDouble(hv) << "\n";
    WriteFileAtomic(out / "hypervolume.dat", data.str());
    std::ostringstream gp;
    gp << GnuplotTerminal(800, 500) << "\nset output 'hypervolume.png'\nset title "
       << GnuplotString("Hypervolume of the non-dominated set against the reference point")
       << "\nset grid\nset key off\nset xlabel 'evaluations'\nset ylabel 'hypervolume'\n"
       << "plot 'hypervolume.dat' using 1:2 with linespoints pt 7 ps 0.6\n";
    written.push_back(Render(out, "hypervolume", gp.str()));
  }
  return written;
}

}  // namespace walkopt
