#include "python/src/loop_ask_tell.h"

#include <stdexcept>

namespace walkopt {

// The objective seen by Minimize() on the worker thread.
class LoopAskTell::Channel : public BatchObjective {
 public:
  explicit Channel(LoopAskTell& owner) : owner_(owner) {}
  std::vector<double> EvaluateBatch(const std::vector<Vector>& xs) override {
    std::unique_lock<std::mutex> lock(owner_.mutex_);
    if (owner_.abandoned_) throw std::runtime_error("ask/tell abandoned");
    owner_.batch_ = xs;
    owner_.batch_pending_ = true;
    owner_.answer_.reset();
    owner_.changed_.notify_all();
    owner_.changed_.wait(lock, [&] { return owner_.answer_.has_value() || owner_.abandoned_; });
    if (!owner_.answer_) throw std::runtime_error("ask/tell abandoned");
    std::vector<double> out = std::move(*owner_.answer_);
    owner_.answer_.reset();
    return out;
  }

 private:
  LoopAskTell& owner_;
};

LoopAskTell::LoopAskTell(Optimizer& optimizer, const Budget& budget)
    : optimizer_(optimizer), budget_(budget), channel_(std::make_unique<Channel>(*this)) {
  worker_ = std::thread([this] {
    OptimizeResult result;
    try {
      result = optimizer_.Minimize(*channel_, budget_, nullptr);
    } catch (const std::exception& e) {
      result.optimizer = optimizer_.Name();
      result.stop_reason = StopReason::kFailure;
      result.message = e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(result);
    done_ = true;
    batch_pending_ = false;
    batch_.clear();
    changed_.notify_all();
  });
}

LoopAskTell::~LoopAskTell() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    abandoned_ = true;
    changed_.notify_all();
  }
  worker_.join();
}

void LoopAskTell::WaitForBatchOrEnd(std::unique_lock<std::mutex>& lock) {
  changed_.wait(lock, [&] { return batch_pending_ || done_; });
}

const std::vector<Vector>& LoopAskTell::Ask() {
  std::unique_lock<std::mutex> lock(mutex_);
  WaitForBatchOrEnd(lock);
  return batch_;
}

void LoopAskTell::Tell(const std::vector<double>& objectives) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!batch_pending_) throw std::logic_error("tell: no batch asked");
  if (objectives.size() != batch_.size()) {
    throw std::logic_error("tell: " + std::to_string(objectives.size()) + " objectives for " +
                           std::to_string(batch_.size()) + " asked points");
  }
  batch_pending_ = false;
  answer_ = objectives;
  changed_.notify_all();
  // Wait until the worker has taken the answer and either asks again or returns, so that
  // best point and stop state are current when Tell() returns.
  WaitForBatchOrEnd(lock);
}

bool LoopAskTell::finished() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

}  // namespace walkopt
