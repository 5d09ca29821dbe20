#include "study/run/checkpoint.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace walkopt {
namespace {

// JSON has no infinity or NaN; doubles that may be non-finite (a failed evaluation's
// objective) go through text so they survive a checkpoint exactly.
nlohmann::json Num(double v) {
  if (std::isfinite(v)) return v;
  return FormatDouble(v);
}

double NumFrom(const nlohmann::json& j) {
  if (j.is_string()) return std::stod(j.get<std::string>());
  return j.get<double>();
}

nlohmann::json RunToJson(const RunRecord& r) {
  nlohmann::json j = {{"seed", r.seed},
                      {"duration_s", Num(r.duration_s)},
                      {"dx", Num(r.dx)},
                      {"dy", Num(r.dy)},
                      {"distance", Num(r.distance)},
                      {"vx", Num(r.vx)},
                      {"fell", r.fell},
                      {"blew_up", r.blew_up},
                      {"end_reason", r.end_reason},
                      {"score", Num(r.score)}};
  if (r.along != 0 || r.completed) {  // course runs only: other checkpoints keep their layout
    j["along"] = Num(r.along);
    j["completed"] = r.completed;
  }
  if (r.weight != 0) {  // walking runs: the servos' work, for a cost of transport
    j["work_positive"] = Num(r.work_positive);
    j["work_negative"] = Num(r.work_negative);
    j["weight"] = Num(r.weight);
  }
  if (!r.switches.empty()) {  // gait library runs only; also what a rank sends back
    nlohmann::json switches = nlohmann::json::array();
    for (const GaitSwitch& s : r.switches) {
      switches.push_back({{"time", s.time}, {"x", s.x}, {"gait", s.gait}, {"slope", s.slope}});
    }
    j["switches"] = switches;
  }
  return j;
}

RunRecord RunFromJson(const nlohmann::json& j) {
  RunRecord r;
  r.seed = j.at("seed").get<uint64_t>();
  r.duration_s = NumFrom(j.at("duration_s"));
  r.dx = NumFrom(j.at("dx"));
  r.dy = NumFrom(j.at("dy"));
  r.distance = NumFrom(j.at("distance"));
  r.vx = NumFrom(j.at("vx"));
  r.fell = j.at("fell").get<bool>();
  r.blew_up = j.at("blew_up").get<bool>();
  r.end_reason = j.at("end_reason").get<std::string>();
  r.score = NumFrom(j.at("score"));
  if (j.contains("along")) r.along = NumFrom(j.at("along"));
  if (j.contains("completed")) r.completed = j.at("completed").get<bool>();
  if (j.contains("weight")) {
    r.work_positive = NumFrom(j.at("work_positive"));
    r.work_negative = NumFrom(j.at("work_negative"));
    r.weight = NumFrom(j.at("weight"));
  }
  if (j.contains("switches")) {
    for (const auto& s : j.at("switches")) {
      r.switches.push_back({s.at("time").get<double>(), s.at("x").get<double>(),
                            s.at("gait").get<std::string>(), s.at("slope").get<double>()});
    }
  }
  return r;
}

nlohmann::json StatsToJson(const GenerationStats& s) {
  return {{"generation", s.generation},
          {"evaluations", s.evaluations},
          {"best", Num(s.best)},
          {"mean", Num(s.mean)},
          {"median", Num(s.median)},
          {"q1", Num(s.q1)},
          {"q3", Num(s.q3)},
          {"min", Num(s.min)},
          {"max", Num(s.max)},
          {"best_so_far", Num(s.best_so_far)},
          {"elapsed_s", s.elapsed_s}};
}

GenerationStats StatsFromJson(const nlohmann::json& j) {
  GenerationStats s;
  s.generation = j.at("generation").get<int64_t>();
  s.evaluations = j.at("evaluations").get<int64_t>();
  s.best = NumFrom(j.at("best"));
  s.mean = NumFrom(j.at("mean"));
  s.median = NumFrom(j.at("median"));
  s.q1 = NumFrom(j.at("q1"));
  s.q3 = NumFrom(j.at("q3"));
  s.min = NumFrom(j.at("min"));
  s.max = NumFrom(j.at("max"));
  s.best_so_far = NumFrom(j.at("best_so_far"));
  s.elapsed_s = j.at("elapsed_s").get<double>();
  return s;
}

}  // namespace

nlohmann::json ToJson(const EvaluatedPoint& p) {
  nlohmann::json x = nlohmann::json::array();
  for (double v : p.x) x.push_back(Num(v));
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : p.record.runs) runs.push_back(RunToJson(r));
  nlohmann::json residuals = nlohmann::json::array();
  for (double v : p.record.residuals) residuals.push_back(Num(v));
  nlohmann::json j = {{"index", p.index},
                      {"seed", p.seed},
                      {"x", x},
                      {"fitness", Num(p.record.fitness)},
                      {"runs", runs},
                      {"residuals", residuals},
                      {"error", p.record.error}};
  // Only a multi-objective point has the key, so single-objective checkpoints stay as they were.
  if (!p.record.objectives.empty()) {
    nlohmann::json objectives = nlohmann::json::array();
    for (double v : p.record.objectives) objectives.push_back(Num(v));
    j["objectives"] = objectives;
  }
  return j;
}

EvaluatedPoint PointFromJson(const nlohmann::json& j) {
  EvaluatedPoint p;
  p.index = j.at("index").get<int64_t>();
  p.seed = j.at("seed").get<uint64_t>();
  for (const auto& v : j.at("x")) p.x.push_back(NumFrom(v));
  p.record.fitness = NumFrom(j.at("fitness"));
  for (const auto& r : j.at("runs")) p.record.runs.push_back(RunFromJson(r));
  for (const auto& v : j.at("residuals")) p.record.residuals.push_back(NumFrom(v));
  p.record.error = j.at("error").get<std::string>();
  if (j.contains("objectives")) {
    for (const auto& v : j.at("objectives")) p.record.objectives.push_back(NumFrom(v));
  }
  return p;
}

nlohmann::json ToJson(const Checkpoint& c) {
  nlohmann::json j;
  j["version"] = 1;
  j["fingerprint"] = c.fingerprint;
  j["optimizer"] = c.optimizer;
  j["optimizer_state"] = c.optimizer_state;
  j["evaluations"] = c.evaluations;
  j["generations"] = c.generations;
  j["elapsed_s"] = c.elapsed_s;
  j["evaluations_csv_bytes"] = c.evaluations_csv_bytes;
  j["residuals_csv_bytes"] = c.residuals_csv_bytes;
  if (c.best) {
    j["best"] = {{"generation", c.best->generation}, {"point", ToJson(c.best->point)}};
  } else {
    j["best"] = nullptr;
  }
  j["stats"] = nlohmann::json::array();
  for (const auto& s : c.stats) j["stats"].push_back(StatsToJson(s));
  j["finished"] = c.finished;
  j["stop_reason"] = c.stop_reason;
  j["message"] = c.message;
  return j;
}

Checkpoint CheckpointFromJson(const nlohmann::json& j) {
  if (j.value("version", 0) != 1) throw std::runtime_error("unsupported checkpoint version");
  Checkpoint c;
  c.fingerprint = j.at("fingerprint").get<std::string>();
  c.optimizer = j.at("optimizer").get<std::string>();
  c.optimizer_state = j.at("optimizer_state");
  c.evaluations = j.at("evaluations").get<int64_t>();
  c.generations = j.at("generations").get<int64_t>();
  c.elapsed_s = j.at("elapsed_s").get<double>();
  c.evaluations_csv_bytes = j.at("evaluations_csv_bytes").get<uint64_t>();
  c.residuals_csv_bytes = j.value("residuals_csv_bytes", uint64_t{0});
  if (!j.at("best").is_null()) {
    BestRecord b;
    b.generation = j["best"].at("generation").get<int64_t>();
    b.point = PointFromJson(j["best"].at("point"));
    c.best = b;
  }
  for (const auto& s : j.at("stats")) c.stats.push_back(StatsFromJson(s));
  c.finished = j.at("finished").get<bool>();
  c.stop_reason = j.at("stop_reason").get<std::string>();
  c.message = j.at("message").get<std::string>();
  return c;
}

void SaveCheckpoint(const std::filesystem::path& path, const Checkpoint& checkpoint) {
  WriteFileAtomic(path, ToJson(checkpoint).dump(1) + "\n");
}

std::optional<Checkpoint> LoadCheckpoint(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  try {
    return CheckpointFromJson(nlohmann::json::parse(in));
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": unreadable checkpoint: " + e.what());
  }
}

}  // namespace walkopt
