#include "problems/record_json.h"

#include <cmath>
#include <limits>

namespace walkopt {
namespace {

using nlohmann::json;

json Num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

const json& Field(const json& j, const std::string& key) {
  if (!j.is_object()) throw RecordJsonError("", "expected a mapping");
  const auto it = j.find(key);
  if (it == j.end()) throw RecordJsonError(key, "missing");
  return *it;
}

double NumberFrom(const json& v, const std::string& key) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  throw RecordJsonError(key, "expected a number");
}

double Number(const json& j, const std::string& key) { return NumberFrom(Field(j, key), key); }

bool Bool(const json& j, const std::string& key) {
  const json& v = Field(j, key);
  if (!v.is_boolean()) throw RecordJsonError(key, "expected true or false");
  return v.get<bool>();
}

std::string String(const json& j, const std::string& key) {
  const json& v = Field(j, key);
  if (!v.is_string()) throw RecordJsonError(key, "expected a string");
  return v.get<std::string>();
}

const json& Array(const json& j, const std::string& key) {
  const json& v = Field(j, key);
  if (!v.is_array()) throw RecordJsonError(key, "expected a list");
  return v;
}

// Every field, whatever the run; to_json leaves out the ones a run of its kind does not have.
json CompleteJson(const RunRecord& r) {
  return {{"seed", r.seed},
          {"duration_s", Num(r.duration_s)},
          {"dx", Num(r.dx)},
          {"dy", Num(r.dy)},
          {"distance", Num(r.distance)},
          {"vx", Num(r.vx)},
          {"fell", r.fell},
          {"blew_up", r.blew_up},
          {"end_reason", r.end_reason},
          {"score", Num(r.score)},
          {"along", Num(r.along)},
          {"completed", r.completed},
          {"work_positive", Num(r.work_positive)},
          {"work_negative", Num(r.work_negative)},
          {"weight", Num(r.weight)},
          {"switches", r.switches}};
}

}  // namespace

RecordJsonError::RecordJsonError(const std::string& key, const std::string& problem)
    : std::runtime_error(key.empty() ? problem : key + ": " + problem),
      key_(key),
      problem_(problem) {}

bool IsCourseRun(const RunRecord& run) { return run.along != 0 || run.completed; }

void to_json(json& j, const GaitSwitch& s) {
  j = {{"time", Num(s.time)}, {"x", Num(s.x)}, {"gait", s.gait}, {"slope", Num(s.slope)}};
}

void from_json(const json& j, GaitSwitch& s) {
  s.time = Number(j, "time");
  s.x = Number(j, "x");
  s.gait = String(j, "gait");
  s.slope = Number(j, "slope");
}

void to_json(json& j, const RunRecord& r) {
  j = CompleteJson(r);
  if (!IsCourseRun(r)) {
    j.erase("along");
    j.erase("completed");
  }
  if (r.weight == 0) {  // only walking runs meter the servos' work (a cost of transport)
    for (const char* key : {"work_positive", "work_negative", "weight"}) j.erase(key);
  }
  if (r.switches.empty()) j.erase("switches");
}

void from_json(const json& j, RunRecord& r) {
  r = RunRecord();
  if (j.contains("seed")) {
    const json& seed = j.at("seed");
    if (!seed.is_number_unsigned()) throw RecordJsonError("seed", "expected an unsigned integer");
    r.seed = seed.get<uint64_t>();
  }
  r.duration_s = Number(j, "duration_s");
  r.dx = Number(j, "dx");
  r.dy = Number(j, "dy");
  r.distance = j.contains("distance") ? Number(j, "distance") : std::hypot(r.dx, r.dy);
  r.vx = Number(j, "vx");
  r.fell = Bool(j, "fell");
  r.blew_up = Bool(j, "blew_up");
  r.end_reason = String(j, "end_reason");
  r.score = Number(j, "score");
  if (j.contains("along")) r.along = Number(j, "along");
  if (j.contains("completed")) r.completed = Bool(j, "completed");
  if (j.contains("weight")) {
    r.work_positive = Number(j, "work_positive");
    r.work_negative = Number(j, "work_negative");
    r.weight = Number(j, "weight");
  }
  if (!j.contains("switches")) return;
  const json& switches = Array(j, "switches");
  for (size_t i = 0; i < switches.size(); ++i) {
    try {
      r.switches.push_back(switches[i].get<GaitSwitch>());
    } catch (const RecordJsonError& e) {
      const std::string at = "switches[" + std::to_string(i) + "]";
      throw RecordJsonError(e.key().empty() ? at : at + "." + e.key(), e.problem());
    }
  }
}

void to_json(json& j, const EvaluationRecord& r) {
  json residuals = json::array();
  for (double v : r.residuals) residuals.push_back(Num(v));
  j = {{"fitness", Num(r.fitness)}, {"runs", r.runs}, {"residuals", residuals}, {"error", r.error}};
  // Only a multi-objective record has the key, so single-objective files stay as they were.
  if (!r.objectives.empty()) {
    json objectives = json::array();
    for (double v : r.objectives) objectives.push_back(Num(v));
    j["objectives"] = objectives;
  }
}

void from_json(const json& j, EvaluationRecord& r) {
  r = EvaluationRecord();
  r.fitness = Number(j, "fitness");
  const json& runs = Array(j, "runs");
  for (size_t i = 0; i < runs.size(); ++i) {
    try {
      r.runs.push_back(runs[i].get<RunRecord>());
    } catch (const RecordJsonError& e) {
      const std::string at = "runs[" + std::to_string(i) + "]";
      throw RecordJsonError(e.key().empty() ? at : at + "." + e.key(), e.problem());
    }
  }
  for (const json& v : Array(j, "residuals")) r.residuals.push_back(NumberFrom(v, "residuals"));
  r.error = String(j, "error");
  if (j.contains("objectives")) {
    for (const json& v : Array(j, "objectives")) {
      r.objectives.push_back(NumberFrom(v, "objectives"));
    }
  }
}

json RunJson(const RunRecord& run, const std::vector<std::string>& keys) {
  const json all = CompleteJson(run);
  json j = json::object();
  for (const std::string& key : keys) j[key] = all.at(key);
  return j;
}

}  // namespace walkopt
