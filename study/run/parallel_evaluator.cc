#include "study/run/parallel_evaluator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "optimizers/rng.h"
#include "study/run/config.h"

namespace walkopt {

class ParallelEvaluator::Impl {
 public:
  Impl(const Problem& prototype, int threads) : prototype_(prototype.Clone()) {
    const int n = ResolveThreads(threads);
    // One clone per worker, kept across batches: a walking problem builds its Simbody system
    // on first use and should do so once per thread, not once per batch.
    for (int i = 0; i < n; ++i) clones_.push_back(prototype.Clone());
  }

  std::vector<EvaluationRecord> Evaluate(const std::vector<Vector>& xs, uint64_t base_seed,
                                         int64_t first_index) {
    const int64_t total = static_cast<int64_t>(xs.size());
    std::vector<EvaluationRecord> out(xs.size());
    if (total == 0) return out;
    std::atomic<int64_t> next{0};
    int64_t done = 0;
    std::exception_ptr error;
    std::mutex mutex;
    std::condition_variable cv;

    auto work = [&](Problem& problem) {
      while (true) {
        const int64_t i = next.fetch_add(1);
        if (i >= total) return;
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (error) return;
        }
        try {
          if (delay_ms_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms_));
          const uint64_t seed = DeriveSeed(base_seed, static_cast<uint64_t>(first_index + i));
          out[static_cast<size_t>(i)] = problem.Evaluate(xs[static_cast<size_t>(i)], seed);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex);
          if (!error) error = std::current_exception();
        }
        {
          std::lock_guard<std::mutex> lock(mutex);
          ++done;
        }
        cv.notify_one();
      }
    };

    const int workers = static_cast<int>(std::min<int64_t>(total, clones_.size()));
    if (workers == 1 && (total == 1 || !progress_)) {
      // Nothing to overlap and no heartbeat to keep: a thread per batch would cost more than
      // a one-point NLopt "batch" of a test function.
      work(*clones_[0]);
      if (error) std::rethrow_exception(error);
      return out;
    }
    std::vector<std::thread> pool;
    pool.reserve(static_cast<size_t>(workers));
    for (int w = 0; w < workers; ++w) pool.emplace_back(work, std::ref(*clones_[w]));
    {
      // The calling thread only watches, so the heartbeat keeps coming while workers run.
      std::unique_lock<std::mutex> lock(mutex);
      const auto interval = std::chrono::duration<double>(interval_s_ > 0 ? interval_s_ : 1e9);
      while (done < total && !error) {
        if (!cv.wait_for(lock, interval, [&] { return done >= total || error != nullptr; }) &&
            progress_) {
          const int64_t now_done = done;
          lock.unlock();
          progress_(now_done, total);
          lock.lock();
        }
      }
    }
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
    return out;
  }

  std::unique_ptr<Problem> prototype_;
  std::vector<std::unique_ptr<Problem>> clones_;
  ProgressFn progress_;
  double interval_s_ = 0;
  int delay_ms_ = 0;
};

ParallelEvaluator::ParallelEvaluator(const Problem& prototype, int threads)
    : impl_(std::make_unique<Impl>(prototype, threads)) {}

ParallelEvaluator::~ParallelEvaluator() = default;

std::vector<EvaluationRecord> ParallelEvaluator::Evaluate(const std::vector<Vector>& xs,
                                                          uint64_t base_seed,
                                                          int64_t first_index) {
  return impl_->Evaluate(xs, base_seed, first_index);
}

int ParallelEvaluator::threads() const { return static_cast<int>(impl_->clones_.size()); }

const Problem& ParallelEvaluator::prototype() const { return *impl_->prototype_; }

void ParallelEvaluator::set_progress(ProgressFn fn, double interval_s) {
  impl_->progress_ = std::move(fn);
  impl_->interval_s_ = interval_s;
}

void ParallelEvaluator::set_eval_delay_ms(int ms) { impl_->delay_ms_ = std::max(0, ms); }

}  // namespace walkopt
