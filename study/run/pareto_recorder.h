#ifndef WALKOPT_STUDY_RUN_PARETO_RECORDER_H_
#define WALKOPT_STUDY_RUN_PARETO_RECORDER_H_

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "problems/problem.h"
#include "study/run/recorder.h"

namespace walkopt {

// The non-dominated set of every evaluation so far, in the order its members arrived; a point
// equal in every objective to a kept one is not kept. Objectives each in its own sense
// (Problem::ObjectiveSenses()).
class StudyFront {
 public:
  explicit StudyFront(std::vector<Sense> senses) : senses_(std::move(senses)) {}
  void Offer(const EvaluatedPoint& point);
  const std::vector<EvaluatedPoint>& members() const { return members_; }
  // Against `reference` (minimised objectives, as Problem::ReferencePoint()).
  double Hypervolume(const std::vector<double>& reference) const;

 private:
  std::vector<Sense> senses_;
  std::vector<EvaluatedPoint> members_;
};

// A multi-objective study's front files (docs/study.md):
//   pareto.csv       the non-dominated set after each generation:
//                    generation, index, objectives by name, genes by name
//   hypervolume.csv  generation, evaluations, front_size, hypervolume (against the problem's
//                    declared reference point)
// and a "pareto" entry in summary.json (the final front's size and hypervolume, the reference,
// the true front's hypervolume when known). A resume rebuilds both files from evaluations.csv
// as the checkpoint counts it, so they need no byte counts of their own.
class ParetoRecorder : public RunRecorder {
 public:
  explicit ParetoRecorder(const Problem& problem);
  void OnStart(const RunStart& start) override;
  void OnGeneration(const GenerationRecord& generation) override;
  void OnFinish(const RunEnd& end) override;

  std::vector<std::string> ParetoHeader() const;
  static std::vector<std::string> HypervolumeHeader();

 private:
  // Offers `points` and returns the rows the generation adds to pareto.csv and hypervolume.csv.
  std::pair<std::string, std::string> Close(const std::vector<EvaluatedPoint>& points,
                                            int64_t generation, int64_t evaluations);

  const Problem& problem_;
  StudyFront front_;
  std::filesystem::path dir_;
  std::ofstream pareto_, hypervolume_;
  int64_t generations_ = 0;
};

// The summary.json entry of a front.
nlohmann::json FrontSummaryJson(const Problem& problem, const StudyFront& front);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_PARETO_RECORDER_H_
