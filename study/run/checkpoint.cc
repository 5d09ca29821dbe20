#include "study/run/checkpoint.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "problems/record_json.h"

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

// An evaluated point is its record's one form (problems/record_json.h) with where it came from.
nlohmann::json ToJson(const EvaluatedPoint& p) {
  nlohmann::json x = nlohmann::json::array();
  for (double v : p.x) x.push_back(Num(v));
  nlohmann::json j = p.record;
  j["index"] = p.index;
  j["seed"] = p.seed;
  j["x"] = x;
  return j;
}

EvaluatedPoint PointFromJson(const nlohmann::json& j) {
  EvaluatedPoint p;
  p.index = j.at("index").get<int64_t>();
  p.seed = j.at("seed").get<uint64_t>();
  for (const auto& v : j.at("x")) p.x.push_back(NumFrom(v));
  p.record = j.get<EvaluationRecord>();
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
