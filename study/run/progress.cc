#include "study/run/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "study/run/config.h"
#include "study/run/text_format.h"

namespace walkopt {
namespace {

std::string Number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

}  // namespace

double BudgetFraction(const ProgressBudget& b, int64_t evaluations, int64_t generations,
                      double elapsed_s) {
  double f = 0;
  if (b.max_evaluations > 0) {
    f = std::max(f, static_cast<double>(evaluations) / static_cast<double>(b.max_evaluations));
  }
  if (b.max_generations > 0) {
    f = std::max(f, static_cast<double>(generations) / static_cast<double>(b.max_generations));
  }
  if (b.max_wall_seconds > 0) f = std::max(f, elapsed_s / b.max_wall_seconds);
  return std::min(f, 1.0);
}

std::string FormatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long total = std::lround(s);
  char buf[32];
  if (total < 60) {
    std::snprintf(buf, sizeof(buf), "%lds", total);
  } else if (total < 3600) {
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", total / 60, total % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", total / 3600, (total % 3600) / 60);
  }
  return buf;
}

ProgressReporter::ProgressReporter(std::ostream& out, bool tty, ProgressBudget budget)
    : out_(out), tty_(tty), budget_(budget) {}

void ProgressReporter::Emit(const std::string& text, bool transient) {
  if (tty_) {
    out_ << "\r\033[K" << text;
    line_open_ = transient;
    if (!transient) out_ << "\n";
  } else {
    out_ << text << "\n";
  }
  out_.flush();
}

void ProgressReporter::Line(const std::string& text) {
  Finish();
  Emit(text, false);
}

void ProgressReporter::Heartbeat(int64_t generation, int64_t evaluations, double elapsed_s) {
  std::ostringstream line;
  line << "gen " << generation << " running: " << evaluations << " evals, "
       << FormatDuration(elapsed_s) << " elapsed";
  Emit(line.str(), true);
}

void ProgressReporter::Generation(const GenerationStats& s, int64_t evaluations_this_run,
                                  double seconds_this_run) {
  // The rate of this process only: a resumed run's earlier evaluations took other time.
  if (seconds_this_run > 0) rate_ = static_cast<double>(evaluations_this_run) / seconds_this_run;
  const double f = BudgetFraction(budget_, s.evaluations, s.generation, s.elapsed_s);
  std::string eta = "?";
  if (f >= 1) {
    eta = "0s";
  } else if (f > start_fraction_ && seconds_this_run > 0) {
    // This process's pace over the part of the budget it has spent, applied to what is left.
    eta = FormatDuration(seconds_this_run * (1 - f) / (f - start_fraction_));
  }
  std::ostringstream line;
  line << "gen " << s.generation << ": " << s.evaluations << " evals, best " << Number(s.best)
       << ", median " << Number(s.median) << ", best so far " << Number(s.best_so_far) << ", "
       << FormatFixed(rate_, rate_ < 10 ? 2 : 0) << " evals/s, elapsed "
       << FormatDuration(s.elapsed_s) << ", ETA " << eta;
  Emit(line.str(), tty_);
}

void ProgressReporter::SetStart(int64_t evaluations, int64_t generations, double elapsed_s) {
  start_fraction_ = BudgetFraction(budget_, evaluations, generations, elapsed_s);
}

void ProgressReporter::Finish() {
  if (tty_ && line_open_) {
    out_ << "\n";
    out_.flush();
    line_open_ = false;
  }
}

void ProgressRecorder::OnStart(const RunStart& start) {
  const StudyConfig& config = start.config;
  study_ = config.name;
  dir_ = start.dir.string();
  std::ostringstream line;
  line << "study " << config.name << ": " << config.optimizer_name << " on "
       << config.problem->Name() << " (" << config.problem->Dimension() << " variables), budget "
       << config.DescribeBudget() << ", " << start.threads << " threads"
       << (start.ranks > 1 ? " on " + std::to_string(start.ranks) + " ranks" : "") << " -> "
       << dir_;
  reporter_.Line(line.str());
  if (const std::optional<Checkpoint>& c = start.resumed_from) {
    reporter_.Line("resuming after generation " + std::to_string(c->generations) + " (" +
                   std::to_string(c->evaluations) + " evaluations, " +
                   FormatDuration(c->elapsed_s) + ")");
    reporter_.SetStart(c->evaluations, c->generations, c->elapsed_s);
  }
}

void ProgressRecorder::OnGeneration(const GenerationRecord& generation) {
  reporter_.Generation(generation.stats, generation.evaluations_this_run,
                       generation.seconds_this_run);
}

void ProgressRecorder::OnFinish(const RunEnd& end) {
  reporter_.Finish();
  const OptimizeResult& result = end.result;
  std::ostringstream line;
  line << "study " << study_ << ": " << result.BriefReport() << ", " << end.state.generations
       << " generations, " << FormatDuration(result.wall_seconds);
  if (end.state.best) {
    line << "; best fitness " << FormatDouble(end.state.best->point.record.fitness)
         << " (evaluation " << end.state.best->point.index << ")";
  }
  line << " -> " << dir_;
  reporter_.Line(line.str());
}

}  // namespace walkopt
