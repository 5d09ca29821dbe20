#include "study/run/pareto_recorder.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "optimizers/pareto.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;

std::string JoinCells(const std::vector<std::string>& cells) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
  return out + "\n";
}

void OpenAppend(std::ofstream& out, const fs::path& path) {
  out.open(path, std::ios::binary | std::ios::app);
  if (!out) throw std::runtime_error("cannot append to " + path.string());
}

}  // namespace

void StudyFront::Offer(const EvaluatedPoint& point) {
  const Vector f = MinimizedObjectives(senses_, point.record);
  for (const auto& m : members_) {
    const Vector g = MinimizedObjectives(senses_, m.record);
    if (g == f || Dominates(g, f)) return;
  }
  std::erase_if(members_, [&](const EvaluatedPoint& m) {
    return Dominates(f, MinimizedObjectives(senses_, m.record));
  });
  members_.push_back(point);
}

double StudyFront::Hypervolume(const std::vector<double>& reference) const {
  std::vector<Vector> objectives;
  for (const auto& m : members_) objectives.push_back(MinimizedObjectives(senses_, m.record));
  return objectives.empty() ? 0.0 : walkopt::Hypervolume(objectives, reference);
}

ParetoRecorder::ParetoRecorder(const Problem& problem)
    : problem_(problem), front_(problem.ObjectiveSenses()) {}

std::vector<std::string> ParetoRecorder::ParetoHeader() const {
  std::vector<std::string> h = {"generation", "index"};
  for (const auto& n : problem_.ObjectiveNames()) h.push_back(n);
  for (const auto& n : problem_.VariableNames()) h.push_back(n);
  return h;
}

std::vector<std::string> ParetoRecorder::HypervolumeHeader() {
  return {"generation", "evaluations", "front_size", "hypervolume"};
}

std::pair<std::string, std::string> ParetoRecorder::Close(const std::vector<EvaluatedPoint>& points,
                                                          int64_t generation, int64_t evaluations) {
  for (const auto& p : points) front_.Offer(p);
  std::string pareto;
  for (const auto& m : front_.members()) {
    std::vector<std::string> cells = {std::to_string(generation), std::to_string(m.index)};
    for (double v : m.record.objectives) cells.push_back(FormatDouble(v));
    for (double v : m.x) cells.push_back(FormatDouble(v));
    pareto += JoinCells(cells);
  }
  const std::string hv = JoinCells({std::to_string(generation), std::to_string(evaluations),
                                    std::to_string(front_.members().size()),
                                    FormatDouble(front_.Hypervolume(problem_.ReferencePoint()))});
  generations_ = generation;
  return {pareto, hv};
}

void ParetoRecorder::OnStart(const RunStart& start) {
  dir_ = start.dir;
  std::string pareto = JoinCells(ParetoHeader()), hv = JoinCells(HypervolumeHeader());
  if (const auto& c = start.resumed_from; c && c->evaluations > 0) {
    // evaluations.csv is already cut back to the checkpoint; its generations are the stats'.
    const std::vector<EvaluatedPoint> points =
        EvaluationsCsv(problem_).Read(dir_ / "evaluations.csv", c->evaluations);
    size_t next = 0;
    for (const GenerationStats& s : c->stats) {
      std::vector<EvaluatedPoint> generation;
      while (next < points.size() && points[next].index < s.evaluations) {
        generation.push_back(points[next++]);
      }
      auto [p, h] = Close(generation, s.generation, s.evaluations);
      pareto += p;
      hv += h;
    }
  }
  WriteFileAtomic(dir_ / "pareto.csv", pareto);
  WriteFileAtomic(dir_ / "hypervolume.csv", hv);
  OpenAppend(pareto_, dir_ / "pareto.csv");
  OpenAppend(hypervolume_, dir_ / "hypervolume.csv");
}

void ParetoRecorder::OnGeneration(const GenerationRecord& g) {
  auto [p, h] = Close(g.points, g.stats.generation, g.stats.evaluations);
  pareto_ << p;
  hypervolume_ << h;
  pareto_.flush();
  hypervolume_.flush();
  if (!pareto_ || !hypervolume_) throw std::runtime_error("pareto.csv: write failed");
}

void ParetoRecorder::OnFinish(const RunEnd&) {
  // summary.json is written just before (ResultsRecorder); the front joins it.
  const fs::path file = dir_ / "summary.json";
  nlohmann::json summary = nlohmann::json::object();
  if (fs::exists(file)) {
    std::ifstream in(file);
    summary = nlohmann::json::parse(in);
  }
  summary["pareto"] = FrontSummaryJson(problem_, front_);
  WriteFileAtomic(file, summary.dump(2) + "\n");
}

nlohmann::json FrontSummaryJson(const Problem& problem, const StudyFront& front) {
  const std::vector<double> reference = problem.ReferencePoint();
  const double hv = front.Hypervolume(reference);
  nlohmann::json j = {{"objectives", problem.ObjectiveNames()},
                      {"front_size", front.members().size()},
                      {"reference_point", reference},
                      {"hypervolume", hv}};
  if (const auto known = problem.KnownFrontHypervolume()) {
    j["known_front_hypervolume"] = *known;
    j["hypervolume_ratio"] = *known > 0 ? hv / *known : 0.0;
  }
  return j;
}

}  // namespace walkopt
