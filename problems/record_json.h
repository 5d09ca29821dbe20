#ifndef WALKOPT_PROBLEMS_RECORD_JSON_H_
#define WALKOPT_PROBLEMS_RECORD_JSON_H_

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "problems/problem.h"

namespace walkopt {

// The one JSON form of a run record and of an evaluation's record, found by nlohmann's
// argument-dependent lookup (`json j = run;`, `j.get<RunRecord>()`). Every field keeps its
// struct name. JSON has no infinity or NaN, so a number that is not finite is the text "nan",
// "inf" or "-inf" and reads back exactly. A course run's fields (along, completed) are written
// only for a course run (IsCourseRun) and a gait library's switches only when there are any,
// so the records of plain walking studies keep the layout they always had.
void to_json(nlohmann::json& j, const GaitSwitch& s);
void from_json(const nlohmann::json& j, GaitSwitch& s);
void to_json(nlohmann::json& j, const RunRecord& r);
// Reads what to_json writes. Required: duration_s, dx, dy, vx, fell, blew_up, end_reason,
// score; seed, distance (else the length of dx, dy), along, completed and switches may be
// absent. Throws RecordJsonError.
void from_json(const nlohmann::json& j, RunRecord& r);
// fitness, runs, residuals, error; objectives only for a multi-objective problem.
void to_json(nlohmann::json& j, const EvaluationRecord& r);
void from_json(const nlohmann::json& j, EvaluationRecord& r);

// A record's JSON that misses a key or holds the wrong type there; key() is the path inside
// the record ("dx", "switches[1].gait"), so a reader can name the file's full key path.
class RecordJsonError : public std::runtime_error {
 public:
  RecordJsonError(const std::string& key, const std::string& problem);
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string key_;
  std::string problem_;
};

// A run on a terrain course: it has covered some distance along it or passed the finish.
bool IsCourseRun(const RunRecord& run);

// What a file shows of a run: the fields named by `keys`, each exactly as to_json writes it
// (every field can be named, a course's and a library's included, whatever the run).
nlohmann::json RunJson(const RunRecord& run, const std::vector<std::string>& keys);

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_RECORD_JSON_H_
