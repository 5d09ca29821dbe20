#include "python/src/ask_tell_driver.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "optimizers/registry.h"
#include "optimizers/state_json.h"

namespace walkopt {
namespace {

constexpr int kStateVersion = 1;

nlohmann::json BudgetToJson(const Budget& b) {
  nlohmann::json j = {{"max_evaluations", b.max_evaluations},
                      {"max_generations", b.max_generations},
                      {"max_wall_seconds", b.max_wall_seconds}};
  j["target"] = b.target ? DoubleToJson(*b.target) : nlohmann::json();
  return j;
}

Budget BudgetFromJson(const nlohmann::json& j) {
  Budget b;
  b.max_evaluations = j.at("max_evaluations").get<int64_t>();
  b.max_generations = j.at("max_generations").get<int64_t>();
  b.max_wall_seconds = j.at("max_wall_seconds").get<double>();
  if (!j.at("target").is_null()) b.target = DoubleFromJson(j.at("target"));
  return b;
}

}  // namespace

AskTellDriver::AskTellDriver(Setup setup) : setup_(std::move(setup)) {
  // Ask/tell carries one objective per point.
  if (IsMultiObjectiveOptimizer(setup_.name)) {
    throw std::invalid_argument(setup_.name +
                                " needs a problem with at least 2 objectives; ask/tell "
                                "takes one objective per point");
  }
  optimizer_ = MakeOptimizer(setup_.name, setup_.params);
  optimizer_->SetStartPoint(setup_.start);
  optimizer_->Initialize(setup_.bounds, setup_.seed);
  if (optimizer_->OwnsLoop()) loop_ = std::make_unique<LoopAskTell>(*optimizer_, setup_.budget);
}

// The loop (which uses optimizer_) must end before the optimizer is destroyed.
AskTellDriver::~AskTellDriver() { loop_.reset(); }

std::vector<Vector> AskTellDriver::Ask(int64_t max_count) {
  if (max_count < 1) throw std::invalid_argument("ask: max_count must be >= 1");
  if (loop_) return loop_->Ask();
  return optimizer_->AsAskTell()->Ask(max_count);
}

void AskTellDriver::Tell(const std::vector<Vector>& xs, std::vector<double> objectives) {
  if (xs.size() != objectives.size()) {
    throw std::invalid_argument("tell: " + std::to_string(xs.size()) + " points but " +
                                std::to_string(objectives.size()) + " objectives");
  }
  for (const Vector& x : xs) {
    if (static_cast<int>(x.size()) != setup_.bounds.Dimension()) {
      throw std::invalid_argument("tell: a point of dimension " + std::to_string(x.size()) +
                                  ", expected " + std::to_string(setup_.bounds.Dimension()));
    }
  }
  for (double& f : objectives) {
    if (std::isnan(f)) f = std::numeric_limits<double>::infinity();
  }
  if (loop_) {
    if (loop_->finished() || xs != loop_->Ask()) {
      throw std::invalid_argument("tell: " + setup_.name +
                                  " owns its loop and must be told exactly the points it asked");
    }
    loop_->Tell(objectives);
    history_.push_back({VectorsToJson(xs), VectorToJson(objectives)});
  } else {
    optimizer_->AsAskTell()->Tell(xs, objectives);
  }
  for (size_t i = 0; i < xs.size(); ++i) best_.Offer(xs[i], objectives[i]);
  evaluations_ += static_cast<int64_t>(xs.size());
  generations_ += 1;
}

StopReason AskTellDriver::ShouldStop() const {
  if (!loop_) return optimizer_->AsAskTell()->ShouldStop();
  return loop_->finished() ? loop_->result()->stop_reason : StopReason::kNone;
}

std::string AskTellDriver::StopMessage() const {
  if (!loop_) return optimizer_->AsAskTell()->StopMessage();
  return loop_->finished() ? loop_->result()->message : "";
}

Vector AskTellDriver::BestX() const { return loop_ ? best_.x : optimizer_->BestX(); }

double AskTellDriver::BestObjective() const {
  return loop_ ? best_.f : optimizer_->BestObjective();
}

nlohmann::json AskTellDriver::SaveState() const {
  nlohmann::json state = {{"walkopt_ask_tell", kStateVersion},
                          {"name", setup_.name},
                          {"params", setup_.params},
                          {"bounds", BoundsToJson(setup_.bounds)},
                          {"seed", setup_.seed},
                          {"budget", BudgetToJson(setup_.budget)},
                          {"evaluations", evaluations_},
                          {"generations", generations_},
                          {"best", best_.Save()}};
  state["start"] = setup_.start ? VectorToJson(*setup_.start) : nlohmann::json();
  if (loop_) {
    state["history"] = history_;
  } else {
    state["optimizer"] = optimizer_->SaveState();
  }
  return state;
}

std::unique_ptr<AskTellDriver> AskTellDriver::FromState(const nlohmann::json& state) {
  Setup setup;
  std::unique_ptr<AskTellDriver> driver;
  try {
    if (!state.is_object() || state.value("walkopt_ask_tell", 0) != kStateVersion) {
      throw std::invalid_argument("not a walkopt ask/tell state");
    }
    setup.name = state.at("name").get<std::string>();
    setup.params = state.at("params");
    setup.bounds = BoundsFromJson(state.at("bounds"));
    setup.seed = state.at("seed").get<uint64_t>();
    setup.budget = BudgetFromJson(state.at("budget"));
    if (!state.at("start").is_null()) setup.start = VectorFromJson(state.at("start"));
    driver = std::make_unique<AskTellDriver>(std::move(setup));
    if (driver->loop_) {
      // Replays the told batches; the rebuilt run must ask the same points.
      for (const nlohmann::json& entry : state.at("history")) {
        const std::vector<Vector> xs = VectorsFromJson(entry.at(0));
        if (driver->loop_->Ask() != xs) {
          throw std::invalid_argument("replaying the told batches asked other points");
        }
        driver->Tell(xs, VectorFromJson(entry.at(1)));
      }
    } else {
      driver->optimizer_->LoadState(state.at("optimizer"));
    }
    driver->best_.Load(state.at("best"));
    driver->evaluations_ = state.at("evaluations").get<int64_t>();
    driver->generations_ = state.at("generations").get<int64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("state: ") + e.what());
  }
  return driver;
}

}  // namespace walkopt
