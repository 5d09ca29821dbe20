#ifndef WALKOPT_STUDY_RUN_PROGRESS_H_
#define WALKOPT_STUDY_RUN_PROGRESS_H_

#include <cstdint>
#include <ostream>
#include <string>

#include "study/run/recorder.h"
#include "study/run/results_writer.h"

namespace walkopt {

// What the ETA is estimated against.
struct ProgressBudget {
  int64_t max_evaluations = 0;
  int64_t max_generations = 0;
  double max_wall_seconds = 0;
};

// Fraction of the budget spent (0..1), the largest over the active limits; 0 when none.
double BudgetFraction(const ProgressBudget& budget, int64_t evaluations, int64_t generations,
                      double elapsed_s);
// "12s", "3m05s", "1h02m"; "?" for a negative or non-finite time.
std::string FormatDuration(double seconds);

// Progress of `study run` on stderr. On a terminal one line is rewritten in place; otherwise
// (a log file, CI) each generation and heartbeat is its own plain line.
class ProgressReporter {
 public:
  ProgressReporter(std::ostream& out, bool tty, ProgressBudget budget);

  // Where a resumed run starts, so its ETA uses only its own pace.
  void SetStart(int64_t evaluations, int64_t generations, double elapsed_s);
  void Line(const std::string& text);  // a permanent line (start, resume, finish)
  // Evaluations finished so far during a generation still running.
  void Heartbeat(int64_t generation, int64_t evaluations, double elapsed_s);
  void Generation(const GenerationStats& stats, int64_t evaluations_this_run,
                  double seconds_this_run);
  void Finish();  // ends an in-place line

 private:
  void Emit(const std::string& text, bool transient);

  std::ostream& out_;
  bool tty_;
  ProgressBudget budget_;
  bool line_open_ = false;
  double rate_ = 0;
  double start_fraction_ = 0;  // evaluations per second, this process
};

// `study run`'s lines on stderr: the start, each generation, a heartbeat while one runs, notes,
// and the end.
class ProgressRecorder : public RunRecorder {
 public:
  ProgressRecorder(std::ostream& out, bool tty, ProgressBudget budget)
      : reporter_(out, tty, budget) {}
  void OnStart(const RunStart& start) override;
  void OnMessage(const std::string& text) override { reporter_.Line(text); }
  void OnHeartbeat(int64_t generation, int64_t evaluations, double elapsed_s) override {
    reporter_.Heartbeat(generation, evaluations, elapsed_s);
  }
  void OnGeneration(const GenerationRecord& generation) override;
  void OnFinish(const RunEnd& end) override;

 private:
  ProgressReporter reporter_;
  std::string study_;
  std::string dir_;
};

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_PROGRESS_H_
