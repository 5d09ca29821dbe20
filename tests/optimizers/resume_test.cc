// Save after some evaluations, load into a fresh instance, continue: the continued run must
// be bit-identical to an uninterrupted one (same points asked, same best).
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "optimizers/registry.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

struct ResumeCase {
  std::string label;
  std::string name;
  nlohmann::json params;
};

void PrintTo(const ResumeCase& c, std::ostream* os) { *os << c.label; }

class ResumeTest : public ::testing::TestWithParam<ResumeCase> {};

void CheckResume(const ResumeCase& c, const Budget& first_leg, int64_t total_evaluations) {
  const Bounds bounds = testing::Box(4, -3, 3);
  Budget full;
  full.max_evaluations = total_evaluations;

  auto straight = MakeOptimizer(c.name, c.params);
  straight->Initialize(bounds, 42);
  testing::RecordingObjective straight_objective(testing::Rosenbrock);
  const OptimizeResult expected =
      RunAskTell(*straight->AsAskTell(), straight_objective, full, nullptr);

  auto first = MakeOptimizer(c.name, c.params);
  first->Initialize(bounds, 42);
  testing::RecordingObjective objective(testing::Rosenbrock);
  const OptimizeResult head = RunAskTell(*first->AsAskTell(), objective, first_leg, nullptr);
  // Through text, as the study stores it.
  const std::string saved = first->SaveState().dump();
  first.reset();

  auto second = MakeOptimizer(c.name, c.params);
  second->LoadState(nlohmann::json::parse(saved));
  const OptimizeResult tail = RunAskTell(*second->AsAskTell(), objective, full, nullptr,
                                         head.evaluations, head.generations);

  EXPECT_EQ(objective.points, straight_objective.points);
  EXPECT_EQ(tail.best_x, expected.best_x);
  EXPECT_EQ(tail.best_objective, expected.best_objective);
  EXPECT_EQ(tail.evaluations, expected.evaluations);
  EXPECT_EQ(second->SaveState(), straight->SaveState());
}

TEST_P(ResumeTest, MidGenerationSaveContinuesBitIdentically) {
  // 437 is no multiple of any population here: the state is saved inside a generation.
  Budget first_leg;
  first_leg.max_evaluations = 437;
  CheckResume(GetParam(), first_leg, 2500);
}

TEST_P(ResumeTest, GenerationBoundarySaveContinuesBitIdentically) {
  Budget first_leg;
  first_leg.max_generations = 9;
  CheckResume(GetParam(), first_leg, 2500);
}

INSTANTIATE_TEST_SUITE_P(
    AskTell, ResumeTest,
    ::testing::Values(
        ResumeCase{"ga", "ga", nlohmann::json::object()},
        ResumeCase{"ga_variants",
                   "ga",
                   {{"population", 30},
                    {"selection", "tournament"},
                    {"elitism", 3},
                    {"bound_handling", "reflect"},
                    {"evaluate_copies", true}}},
        ResumeCase{"cmaes", "cmaes", nlohmann::json::object()},
        // Several trust-region restarts within the budget; a small model keeps it fast.
        ResumeCase{
            "turbo", "turbo", {{"candidates", 100}, {"max_model_points", 40}, {"batch_size", 7}}},
        // The ARD fit is refitted from the data after a resume: it must not depend on history.
        ResumeCase{"turbo_ard",
                   "turbo",
                   {{"candidates", 100},
                    {"max_model_points", 40},
                    {"batch_size", 7},
                    {"kernel", "ard"},
                    {"output_transform", "rank"}}},
        // Restarts within the budget (tolfun is loose), re-evaluation and mirrored bounds.
        ResumeCase{"cmaes_bipop",
                   "cmaes",
                   {{"restarts", "bipop"},
                    {"tolfun", 1e-2},
                    {"reevaluations", 2},
                    {"bound_handling", "mirror"},
                    {"initial_mean", "random"}}},
        ResumeCase{"random", "random", {{"batch_size", 7}}}),
    [](const ::testing::TestParamInfo<ResumeCase>& info) { return info.param.label; });

}  // namespace
}  // namespace walkopt
