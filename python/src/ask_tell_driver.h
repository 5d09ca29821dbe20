#ifndef WALKOPT_PYTHON_SRC_ASK_TELL_DRIVER_H_
#define WALKOPT_PYTHON_SRC_ASK_TELL_DRIVER_H_

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "optimizers/best_point.h"
#include "optimizers/optimizer.h"
#include "python/src/loop_ask_tell.h"

namespace walkopt {

// What the Python module calls an optimizer: any registered one behind pycma's ask/tell.
// Native ask/tell optimizers are driven directly and save their own state; loop-owning ones
// (NLopt, Ceres) run under LoopAskTell and save the batches told so far, which LoadState()
// replays through a fresh Minimize() (it is deterministic for a seed, so the replayed run
// asks the same points and needs no objective values).
class AskTellDriver {
 public:
  struct Setup {
    std::string name;
    nlohmann::json params = nlohmann::json::object();
    Bounds bounds;
    uint64_t seed = 0;
    std::optional<Vector> start;
    Budget budget;  // handed to a loop-owning optimizer's Minimize(); ignored otherwise
  };
  // Throws OptimizerConfigError (bad name or parameter), std::invalid_argument (bounds).
  explicit AskTellDriver(Setup setup);
  ~AskTellDriver();

  const std::string& name() const { return setup_.name; }
  const Setup& setup() const { return setup_; }
  bool owns_loop() const { return loop_ != nullptr; }

  // At most `max_count` candidates (native) or the batch the loop waits on (loop-owning,
  // asked again until told). Empty once a loop-owning run has ended.
  std::vector<Vector> Ask(int64_t max_count);
  // NaN objectives count as +inf, as in RunAskTell. Throws std::invalid_argument when a
  // loop-owning optimizer is told other points than it asked.
  void Tell(const std::vector<Vector>& xs, std::vector<double> objectives);

  StopReason ShouldStop() const;
  std::string StopMessage() const;
  Vector BestX() const;
  double BestObjective() const;
  int64_t evaluations() const { return evaluations_; }
  int64_t generations() const { return generations_; }

  nlohmann::json SaveState() const;
  // A driver in the saved state; throws std::invalid_argument for a malformed state.
  static std::unique_ptr<AskTellDriver> FromState(const nlohmann::json& state);

 private:
  Setup setup_;
  std::unique_ptr<Optimizer> optimizer_;
  std::unique_ptr<LoopAskTell> loop_;
  BestPoint best_;
  int64_t evaluations_ = 0;
  int64_t generations_ = 0;
  nlohmann::json history_ = nlohmann::json::array();  // loop-owning: [[xs, fs], ...]
};

}  // namespace walkopt

#endif  // WALKOPT_PYTHON_SRC_ASK_TELL_DRIVER_H_
