#ifndef WALKOPT_PYTHON_SRC_LOOP_ASK_TELL_H_
#define WALKOPT_PYTHON_SRC_LOOP_ASK_TELL_H_

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "optimizers/optimizer.h"

namespace walkopt {

// Ask/tell over an optimizer whose library owns the loop (NLopt, Ceres): Minimize() runs on a
// worker thread whose objective hands each batch to Ask() and blocks until Tell() answers it.
// So every registered optimizer can be driven from outside, one batch at a time, and the
// sequence of points is the one Minimize() makes with the same budget (study optimize's).
// Not thread-safe: one caller thread asks and tells.
class LoopAskTell {
 public:
  // `optimizer` must be initialized; `budget` is passed to Minimize().
  LoopAskTell(Optimizer& optimizer, const Budget& budget);
  ~LoopAskTell();  // abandons a pending batch (Minimize() ends with kFailure) and joins
  LoopAskTell(const LoopAskTell&) = delete;
  LoopAskTell& operator=(const LoopAskTell&) = delete;

  // The batch Minimize() wants evaluated next; empty once it has returned.
  const std::vector<Vector>& Ask();
  // Answers the batch of the last Ask(); throws std::logic_error if none is pending or the
  // sizes differ.
  void Tell(const std::vector<double>& objectives);

  bool finished() const;
  // Minimize()'s result, once finished().
  const std::optional<OptimizeResult>& result() const { return result_; }

 private:
  class Channel;
  void WaitForBatchOrEnd(std::unique_lock<std::mutex>& lock);

  Optimizer& optimizer_;
  Budget budget_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Vector> batch_;
  std::optional<std::vector<double>> answer_;
  bool batch_pending_ = false;
  bool abandoned_ = false;
  bool done_ = false;
  std::optional<OptimizeResult> result_;
  std::unique_ptr<Channel> channel_;
  std::thread worker_;
};

}  // namespace walkopt

#endif  // WALKOPT_PYTHON_SRC_LOOP_ASK_TELL_H_
