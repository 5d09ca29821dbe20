// `study bench` on multi-objective problems: the hypervolume-at-budget tables.
#include <cstdio>
#include <sstream>

#include "study/benchmark/bench.h"
#include "study/run/csv_table.h"
#include "study/run/results_writer.h"

namespace walkopt {
namespace {

struct HypervolumeCell {
  const BenchProblem* problem = nullptr;
  std::string optimizer;
  int runs = 0;  // with a hypervolume
  Quartiles hv;
};

std::vector<HypervolumeCell> Cells(const BenchConfig& config, const std::vector<BenchRun>& runs) {
  std::vector<HypervolumeCell> cells;
  for (const BenchProblem& p : config.problems) {
    if (p.problem->NumObjectives() < 2) continue;
    for (const BenchOptimizer& o : config.optimizers) {
      std::vector<double> values;
      for (const BenchRun& r : runs) {
        if (r.problem == p.label && r.optimizer == o.label && r.hypervolume) {
          values.push_back(*r.hypervolume);
        }
      }
      HypervolumeCell c{&p, o.label, static_cast<int>(values.size()), {}};
      if (!values.empty()) c.hv = ComputeQuartiles(values);
      cells.push_back(c);
    }
  }
  return cells;
}

std::string Fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4f", v);
  return buf;
}

std::string Reference(const Problem& p) {
  std::string out = "(";
  for (double v : p.ReferencePoint()) out += (out.size() > 1 ? ", " : "") + FormatDouble(v);
  return out + ")";
}

}  // namespace

std::string HypervolumeTableCsv(const BenchConfig& config, const std::vector<BenchRun>& runs) {
  const std::vector<HypervolumeCell> cells = Cells(config, runs);
  if (cells.empty()) return "";
  std::ostringstream csv;
  csv << "problem,dim,objectives,optimizer,runs,hv_median,hv_q1,hv_q3,known_front_hv\n";
  for (const HypervolumeCell& c : cells) {
    const Problem& p = *c.problem->problem;
    const auto known = p.KnownFrontHypervolume();
    csv << CsvField(c.problem->label) << "," << p.Dimension() << "," << p.NumObjectives() << ","
        << CsvField(c.optimizer) << "," << c.runs << ","
        << (c.runs ? FormatDouble(c.hv.median) + "," + FormatDouble(c.hv.q1) + "," +
                         FormatDouble(c.hv.q3)
                   : std::string(",,"))
        << "," << (known ? FormatDouble(*known) : "") << "\n";
  }
  return csv.str();
}

std::string HypervolumeTableMarkdown(const BenchConfig& config, const std::vector<BenchRun>& runs) {
  const std::vector<HypervolumeCell> cells = Cells(config, runs);
  if (cells.empty()) return "";
  std::ostringstream out;
  out << "# Bench `" << config.name << "`: hypervolume at budget\n\n"
      << "Config `" << config.file << "`: " << config.seeds.size() << " seeds, budget "
      << config.max_evaluations << " evaluations per run. Hypervolume of the optimizer's final "
      << "non-dominated set against the problem's reference point: median [q1, q3] over seeds, "
      << "and the median as a share of the true front's.\n\n"
      << "| problem | optimizer | median HV | q1 | q3 | true front | median / true |\n"
      << "|---|---|---:|---:|---:|---:|---:|\n";
  for (const HypervolumeCell& c : cells) {
    const Problem& p = *c.problem->problem;
    const auto known = p.KnownFrontHypervolume();
    out << "| " << c.problem->label << " (" << p.Dimension() << "-D, " << p.NumObjectives()
        << " objectives, ref " << Reference(p) << ") | " << c.optimizer << " | ";
    if (c.runs == 0) {
      out << "- | - | - | ";
    } else {
      out << Fixed(c.hv.median) << " | " << Fixed(c.hv.q1) << " | " << Fixed(c.hv.q3) << " | ";
    }
    out << (known ? Fixed(*known) : "-") << " | "
        << (known && *known > 0 && c.runs ? Fixed(c.hv.median / *known) : "-") << " |\n";
  }
  return out.str();
}

}  // namespace walkopt
