#include "study/run/parallel_evaluator.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "optimizers/rng.h"
#include "study/run/config.h"
#include "study/tasks/task_scheduler.h"
#include "study/tasks/task_server.h"

namespace walkopt {

class ParallelEvaluator::Impl {
 public:
  Impl(const Problem& prototype, int threads) {
    // Runs side by side (`study bench`) share one prototype and clone it at once, unlocked:
    // every Clone() only reads the prototype's plain members (EnvConfig, genome, bounds), and
    // the walking problem's YAML::Clone of its settings walks the tree through yaml-cpp's
    // const accessors, which write nothing (its only mutable caches are filled by size(),
    // which Clone() does not call).
    prototype_ = prototype.Clone();
    const int n = ResolveThreads(threads);
    // One clone per worker, kept across batches: a walking problem builds its Simbody system
    // on first use and should do so once per thread, not once per batch.
    for (int i = 0; i < n; ++i) clones_.push_back(prototype.Clone());
  }

  std::vector<EvaluationRecord> Evaluate(const std::vector<Vector>& xs, uint64_t base_seed,
                                         int64_t first_index) {
    std::vector<EvaluationRecord> out(xs.size());
    auto seed = [&](int64_t i) {
      return DeriveSeed(base_seed, static_cast<uint64_t>(first_index + i));
    };
    TaskBatch batch;
    batch.total = static_cast<int64_t>(xs.size());
    batch.local_workers = static_cast<int>(clones_.size());
    batch.run_local = [&](int64_t i, int worker) {
      if (delay_ms_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms_));
      out[static_cast<size_t>(i)] =
          clones_[static_cast<size_t>(worker)]->Evaluate(xs[static_cast<size_t>(i)], seed(i));
    };
    batch.remote = remote_.get();
    batch.request = [&](int64_t i) { return EvaluateRequest(xs[static_cast<size_t>(i)], seed(i)); };
    batch.accept = [&](int64_t i, const nlohmann::json& answer) {
      out[static_cast<size_t>(i)] = RecordFromAnswer(answer);
    };
    batch.progress = progress_;
    batch.interval_s = interval_s_;
    RunTasks(batch);
    return out;
  }

  std::unique_ptr<Problem> prototype_;
  std::vector<std::unique_ptr<Problem>> clones_;
  std::unique_ptr<RemoteWorkers> remote_;
  ProgressFn progress_;
  double interval_s_ = 0;
  int delay_ms_ = 0;
};

ParallelEvaluator::ParallelEvaluator(const Problem& prototype, int threads)
    : impl_(std::make_unique<Impl>(prototype, threads)) {}

ParallelEvaluator::~ParallelEvaluator() = default;

std::vector<EvaluationRecord> ParallelEvaluator::Evaluate(const std::vector<Vector>& xs,
                                                          uint64_t base_seed, int64_t first_index) {
  return impl_->Evaluate(xs, base_seed, first_index);
}

int ParallelEvaluator::threads() const {
  return static_cast<int>(impl_->clones_.size()) + (impl_->remote_ ? impl_->remote_->slots() : 0);
}

int ParallelEvaluator::ranks() const { return 1 + (impl_->remote_ ? impl_->remote_->ranks() : 0); }

void ParallelEvaluator::Distribute(const nlohmann::json& spec, int threads_per_rank) {
  impl_->remote_ = RemoteWorkers::Connect(spec, threads_per_rank, impl_->delay_ms_);
}

const Problem& ParallelEvaluator::prototype() const { return *impl_->prototype_; }

void ParallelEvaluator::set_progress(ProgressFn fn, double interval_s) {
  impl_->progress_ = std::move(fn);
  impl_->interval_s_ = interval_s;
}

void ParallelEvaluator::set_eval_delay_ms(int ms) { impl_->delay_ms_ = std::max(0, ms); }

}  // namespace walkopt
