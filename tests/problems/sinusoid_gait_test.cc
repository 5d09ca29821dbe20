#include "problems/sinusoid_gait.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace walkopt {
namespace {

// Output indices, in SinusoidGait::JointNames() order.
enum {
  kLHipRoll,
  kLHipPitch,
  kLKnee,
  kLAnklePitch,
  kLAnkleRoll,
  kRHipRoll,
  kRHipPitch,
  kRKnee,
  kRAnklePitch,
  kRAnkleRoll,
  kLShoulder,
  kRShoulder
};

constexpr double kTick = 0.025;
constexpr double kTol = 1e-12;

// T = 250 ms with 25 ms ticks: the phase grows by exactly 0.1 per tick, 10 ticks per cycle.
// Every gene distinct and non-zero so that a mixed-up gene shows.
std::map<std::string, double> Genes() {
  return {{"T", 250},   {"A", -0.6},  {"B", -0.2},  {"Oc", -0.3}, {"C", 1.0},  {"Oj", 0.5},
          {"tj", 0.25}, {"Dp", 0.4},  {"Dn", 0.3},  {"E", 0.1},   {"th", 0.0}, {"Os", 1.57},
          {"ts", 0.0},  {"Or", 0.02}, {"Cb", 0.05}, {"Eb", 0.03}};
}

std::vector<std::vector<double>> RunTicks(SinusoidGait& gait, int ticks) {
  std::vector<std::vector<double>> out;
  for (int i = 0; i < ticks; ++i) out.push_back(gait.NextTargets());
  return out;
}

double S(double phase) { return std::sin(2 * std::numbers::pi * phase); }

TEST(SinusoidGaitTest, JointNamesAndTargetCount) {
  const auto& names = SinusoidGait::JointNames();
  ASSERT_EQ(names.size(), 12u);
  EXPECT_EQ(names[kLHipRoll], "LHipRoll");
  EXPECT_EQ(names[kLAnklePitch], "LAnklePitch");
  EXPECT_EQ(names[kRKnee], "RKneePitch");
  EXPECT_EQ(names[kRShoulder], "RShoulderPitch");
  SinusoidGait gait(Genes(), kTick);
  EXPECT_EQ(gait.NextTargets().size(), 12u);
}

TEST(SinusoidGaitTest, FirstCycleHoldsNeutralAngles) {
  // f = 0 until a joint's first wrap: the right knee (phase 0.75) wraps first, at tick 3.
  SinusoidGait gait(Genes(), kTick);
  for (const auto& t : RunTicks(gait, 3)) {
    EXPECT_NEAR(t[kLHipRoll], 0.02, kTol);
    EXPECT_NEAR(t[kLHipPitch], -0.3, kTol);
    EXPECT_NEAR(t[kLKnee], 0.5, kTol);
    EXPECT_NEAR(t[kLAnklePitch], -0.2, kTol);
    EXPECT_NEAR(t[kLAnkleRoll], -0.02, kTol);
    EXPECT_NEAR(t[kRHipRoll], 0.02, kTol);
    EXPECT_NEAR(t[kRHipPitch], -0.3, kTol);
    EXPECT_NEAR(t[kRKnee], 0.5, kTol);
    EXPECT_NEAR(t[kLShoulder], 1.57, kTol);
    EXPECT_NEAR(t[kRShoulder], 1.57, kTol);
  }
}

TEST(SinusoidGaitTest, HipPitchRampsInByQuarterPerCycle) {
  SinusoidGait gait(Genes(), kTick);
  const auto t = RunTicks(gait, 60);
  // Left hip pitch: phase 0 at ticks 0, 10, 20, ...; f = 0, .25, .5, .75, 1, 1.
  EXPECT_NEAR(t[2][kLHipPitch], -0.3, kTol);
  EXPECT_NEAR(t[12][kLHipPitch], -0.3 + 0.25 * -0.6 * S(0.2), kTol);
  EXPECT_NEAR(t[22][kLHipPitch], -0.3 + 0.50 * -0.6 * S(0.2), kTol);
  EXPECT_NEAR(t[32][kLHipPitch], -0.3 + 0.75 * -0.6 * S(0.2), kTol);
  EXPECT_NEAR(t[42][kLHipPitch], -0.3 + 1.00 * -0.6 * S(0.2), kTol);
  EXPECT_NEAR(t[52][kLHipPitch], -0.3 + 1.00 * -0.6 * S(0.2), kTol);  // capped at 1
  // Second half-cycle uses beta.
  EXPECT_NEAR(t[17][kLHipPitch], -0.3 + 0.25 * -0.2 * S(0.7), kTol);
  EXPECT_NEAR(t[47][kLHipPitch], -0.3 + 1.00 * -0.2 * S(0.7), kTol);
  // Exactly half-way the amplitude switches to beta and sin(pi) = 0.
  EXPECT_NEAR(t[45][kLHipPitch], -0.3, kTol);
}

TEST(SinusoidGaitTest, RightSideRunsHalfACycleBehind) {
  SinusoidGait gait(Genes(), kTick);
  const auto t = RunTicks(gait, 60);
  // Right hip pitch starts at phase 0.5, so it wraps (f = .25) at tick 5, then every 10 ticks.
  EXPECT_NEAR(t[4][kRHipPitch], -0.3, kTol);
  EXPECT_NEAR(t[7][kRHipPitch], -0.3 + 0.25 * -0.6 * S(0.2), kTol);
  EXPECT_NEAR(t[12][kRHipPitch], -0.3 + 0.25 * -0.2 * S(0.7), kTol);
  EXPECT_NEAR(t[17][kRHipPitch], -0.3 + 0.50 * -0.6 * S(0.2), kTol);
  // Once both are at f = 1 the right leg repeats the left leg 5 ticks later.
  for (int i = 42; i < 55; ++i) {
    EXPECT_NEAR(t[i + 5][kRHipPitch], t[i][kLHipPitch], kTol) << "tick " << i;
    EXPECT_NEAR(t[i + 5][kRShoulder], t[i][kLShoulder], kTol) << "tick " << i;
  }
}

TEST(SinusoidGaitTest, KneePhaseAndWrapRoundsCycleUpToWholeTicks) {
  SinusoidGait gait(Genes(), kTick);
  const auto t = RunTicks(gait, 40);
  // Left knee starts at tau = 0.25: phase 0.95 at tick 7, 1.05 >= 1 -> restarts at 0 at tick 8
  // (the 0.05 overshoot is dropped), so its cycles last 10 ticks from tick 8 on.
  EXPECT_NEAR(t[7][kLKnee], 0.5, kTol);
  EXPECT_NEAR(t[8][kLKnee], 0.5, kTol);  // phase 0, f = .25, sin 0
  EXPECT_NEAR(t[11][kLKnee], 0.5 + 0.25 * 1.0 * S(0.3), kTol);
  EXPECT_NEAR(t[17][kLKnee], 0.5 + 0.25 * 0.05 * S(0.9), kTol);  // Cb in the second half
  EXPECT_NEAR(t[21][kLKnee], 0.5 + 0.50 * 1.0 * S(0.3), kTol);
  // Right knee: 0.25 + 0.5 = 0.75, wraps at tick 3, then 13, 23.
  EXPECT_NEAR(t[2][kRKnee], 0.5, kTol);
  EXPECT_NEAR(t[4][kRKnee], 0.5 + 0.25 * 1.0 * S(0.1), kTol);
  EXPECT_NEAR(t[14][kRKnee], 0.5 + 0.50 * 1.0 * S(0.1), kTol);
}

TEST(SinusoidGaitTest, WholeTickPeriodWrapsDespiteRounding) {
  // 0.1 added ten times is 0.9999999999999999: the cycle must still be 10 ticks, not 11.
  SinusoidGait gait(Genes(), kTick);
  const auto t = RunTicks(gait, 12);
  EXPECT_NEAR(t[10][kLHipPitch], -0.3, kTol);  // phase 0 with f = .25
  EXPECT_NEAR(t[11][kLHipPitch], -0.3 + 0.25 * -0.6 * S(0.1), kTol);
}

TEST(SinusoidGaitTest, AnklesCompensateCommandedHipAndKnee) {
  SinusoidGait gait(Genes(), kTick);
  const auto t = RunTicks(gait, 50);
  // Tick 42: left hip/roll phase 0.2, left knee phase 0.4 (wraps at 8, 18, 28, 38), all f = 1.
  const double l_hip = -0.3 + -0.6 * S(0.2);
  const double l_knee = 0.5 + 1.0 * S(0.4);
  const double l_roll = 0.02 + 0.1 * S(0.2);
  EXPECT_NEAR(t[42][kLHipPitch], l_hip, kTol);
  EXPECT_NEAR(t[42][kLKnee], l_knee, kTol);
  EXPECT_NEAR(t[42][kLAnklePitch], -(l_hip + l_knee), kTol);
  EXPECT_NEAR(t[42][kLAnkleRoll], -l_roll, kTol);
  // Right at tick 42: hip phase 0.7 (wraps at 35), knee phase 0.9 (wraps at 33).
  const double r_hip = -0.3 + -0.2 * S(0.7);
  const double r_knee = 0.5 + 0.05 * S(0.9);
  EXPECT_NEAR(t[42][kRAnklePitch], -(r_hip + r_knee), kTol);
  EXPECT_NEAR(t[42][kRAnkleRoll], -(0.02 - 0.03 * S(0.7)), kTol);
  for (const auto& v : t) {
    EXPECT_DOUBLE_EQ(v[kLAnklePitch], -(v[kLHipPitch] + v[kLKnee]));
    EXPECT_DOUBLE_EQ(v[kRAnkleRoll], -v[kRHipRoll]);
  }
}

// Beyond the paper: genes Oa, F, Fb, ta add a sinusoid to the foot-parallel ankle pitch, with
// the same phase, ramp and half-cycle rules as the other joints; absent, the ankle is the paper's.
TEST(SinusoidGaitTest, AnkleGenesAddASinusoidToTheCompensation) {
  auto genes = Genes();
  genes["Oa"] = 0.05;
  genes["F"] = 0.2;
  genes["Fb"] = 0.1;
  genes["ta"] = 0.1;
  SinusoidGait gait(genes, kTick);
  const auto t = RunTicks(gait, 50);
  // First cycle: amplitude ramp 0, only the offset.
  EXPECT_NEAR(t[0][kLAnklePitch], -(t[0][kLHipPitch] + t[0][kLKnee]) + 0.05, kTol);
  // Tick 42: left ankle phase 0.3 (wraps after ticks 8, 18, 28, 38: f = 1), first half-cycle.
  EXPECT_NEAR(t[42][kLAnklePitch], -(t[42][kLHipPitch] + t[42][kLKnee]) + 0.05 + 0.2 * S(0.3),
              kTol);
  // Right: phase 0.6 at tick 0, 0.8 at tick 42 (wraps after 3, 13, 23, 33), second half-cycle.
  EXPECT_NEAR(t[42][kRAnklePitch], -(t[42][kRHipPitch] + t[42][kRKnee]) + 0.05 + 0.1 * S(0.8),
              kTol);
  // The other joints do not move with the ankle genes.
  SinusoidGait paper_gait(Genes(), kTick);
  const auto paper = RunTicks(paper_gait, 50);
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t[k][kLKnee], paper[k][kLKnee]);
    EXPECT_EQ(t[k][kRHipPitch], paper[k][kRHipPitch]);
    EXPECT_EQ(t[k][kRAnkleRoll], paper[k][kRAnkleRoll]);
  }
  genes["F"] = std::nan("");
  EXPECT_THROW(SinusoidGait(genes, kTick), std::invalid_argument);
}

TEST(SinusoidGaitTest, HeadingGainScalesHipPitchAmplitudesAgainstTheYaw) {
  SinusoidGait open(Genes(), kTick);
  std::map<std::string, double> genes = Genes();
  genes["Ky"] = 2.0;
  SinusoidGait steered(genes, kTick);
  EXPECT_FALSE(open.uses_feedback());
  EXPECT_TRUE(steered.uses_feedback());
  SinusoidGait reference(Genes(), kTick);
  const auto plain_ticks = RunTicks(reference, 43);
  const auto plain = plain_ticks.back();
  for (int i = 0; i < 42; ++i) {
    open.NextTargets(0.1);  // ignored: Ky = 0
    const auto targets = steered.NextTargets(0.1);
    // The loop acts on the mean yaw of a finished cycle: the first cycle (ticks 0-9,
    // T = 10 ticks) is the open-loop gait.
    if (i < 10) {
      EXPECT_EQ(targets, plain_ticks[i]) << i;
    }
  }
  const auto o = open.NextTargets(0.1);
  const auto t = steered.NextTargets(0.1);
  EXPECT_EQ(o, plain);  // Ky = 0 is the paper's open-loop gait, bit for bit
  // Yaw 0.1 rad, Ky 2: left amplitude x 1.2, right x 0.8, around the neutral angle Oc.
  EXPECT_NEAR(t[kLHipPitch], -0.3 + 1.2 * (plain[kLHipPitch] + 0.3), kTol);
  EXPECT_NEAR(t[kRHipPitch], -0.3 + 0.8 * (plain[kRHipPitch] + 0.3), kTol);
  EXPECT_DOUBLE_EQ(t[kLAnklePitch], -(t[kLHipPitch] + t[kLKnee]));  // ankles follow
  EXPECT_EQ(t[kLKnee], plain[kLKnee]);
  // The factor stays within [0, 2]: a huge yaw stops the right leg's swing, doubles the left.
  SinusoidGait saturated(genes, kTick);
  std::vector<double> big;
  for (int i = 0; i < 43; ++i) big = saturated.NextTargets(5.0);
  EXPECT_NEAR(big[kLHipPitch], -0.3 + 2.0 * (plain[kLHipPitch] + 0.3), kTol);
  EXPECT_NEAR(big[kRHipPitch], -0.3, kTol);
  // Kl adds the sideways offset: yaw 0.1 rad and dy 0.2 m with Kl 0.5 steer like yaw 0.2 rad.
  genes["Kl"] = 0.5;
  SinusoidGait lateral(genes, kTick);
  std::vector<double> l;
  for (int i = 0; i < 43; ++i) l = lateral.NextTargets(0.1, 0.2);
  EXPECT_NEAR(l[kLHipPitch], -0.3 + 1.4 * (plain[kLHipPitch] + 0.3), kTol);
  EXPECT_NEAR(l[kRHipPitch], -0.3 + 0.6 * (plain[kRHipPitch] + 0.3), kTol);
  // Files without Ky are open-loop gaits; a non-finite gain is an error.
  genes["Ky"] = std::nan("");
  EXPECT_THROW(SinusoidGait(genes, kTick), std::invalid_argument);
}

TEST(SinusoidGaitTest, PitchLoopAddsAFilteredCorrectionToBothAnkles) {
  std::map<std::string, double> genes = Genes();
  genes["Kp"] = 0.5;
  genes["Pr"] = 0.1;
  SinusoidGait loop(genes, kTick);
  EXPECT_TRUE(loop.uses_feedback());
  SinusoidGait reference(Genes(), kTick);
  const auto plain = RunTicks(reference, 30);
  // Pitch 0.1 (= Pr) for the first tick starts the filter there: no correction; then a step to
  // 0.3 rad: the filtered pitch moves a tenth of the way per tick (T = 10 ticks), 0.1 + 0.2
  // (1 - 0.9^k) after k ticks, times Kp.
  for (int k = 0; k < 30; ++k) {
    const auto t = loop.NextTargets(0.0, 0.0, k == 0 ? 0.1 : 0.3);
    const double correction = 0.5 * 0.2 * (1 - std::pow(0.9, k));
    EXPECT_NEAR(t[kLAnklePitch], plain[k][kLAnklePitch] + correction, kTol) << k;
    EXPECT_NEAR(t[kRAnklePitch], plain[k][kRAnklePitch] + correction, kTol) << k;
    EXPECT_EQ(t[kLHipPitch], plain[k][kLHipPitch]);  // nothing else moves
    EXPECT_EQ(t[kLKnee], plain[k][kLKnee]);
  }
  // The correction is bounded.
  genes["Kp"] = 100.0;
  SinusoidGait strong(genes, kTick);
  std::vector<double> t;
  for (int k = 0; k < 30; ++k) t = strong.NextTargets(0.0, 0.0, k == 0 ? 0.1 : -1.0);
  SinusoidGait reference2(Genes(), kTick);
  const auto plain2 = RunTicks(reference2, 30);
  EXPECT_NEAR(t[kLAnklePitch], plain2[29][kLAnklePitch] - SinusoidGait::kMaxPitchCorrection, kTol);
  // Reset restarts the filter at the next pitch read: at Pr, no correction.
  strong.Reset();
  EXPECT_EQ(strong.NextTargets(0.0, 0.0, 0.1)[kLAnklePitch], plain2[0][kLAnklePitch]);
  genes["Pr"] = std::nan("");
  EXPECT_THROW(SinusoidGait(genes, kTick), std::invalid_argument);
}

TEST(SinusoidGaitTest, PitchRateGainAddsTheFilteredRateToBothAnkles) {
  std::map<std::string, double> genes = Genes();
  genes["Kd"] = 0.01;
  SinusoidGait loop(genes, kTick);
  EXPECT_TRUE(loop.uses_feedback());  // Kd alone reads the pitch
  SinusoidGait reference(Genes(), kTick);
  const auto plain = RunTicks(reference, 12);
  // A step of 0.1 rad after the first tick: 4 rad/s for one tick, low-passed with weight
  // a = tick / (tick + 25 ms) per tick, then decaying by (1 - a) while the pitch holds.
  const double a = kTick / (kTick + SinusoidGait::kPitchRateTau);
  for (int k = 0; k < 12; ++k) {
    const auto t = loop.NextTargets(0.0, 0.0, k == 0 ? 0.1 : 0.2);
    const double rate = k == 0 ? 0.0 : a * (0.1 / kTick) * std::pow(1 - a, k - 1);
    EXPECT_NEAR(t[kLAnklePitch], plain[k][kLAnklePitch] + 0.01 * rate, kTol) << k;
    EXPECT_NEAR(t[kRAnklePitch], plain[k][kRAnklePitch] + 0.01 * rate, kTol) << k;
    EXPECT_EQ(t[kLHipPitch], plain[k][kLHipPitch]);
  }
  // A restart forgets the last pitch: no rate from the jump to the first pitch read after it.
  loop.StartSteady();
  SinusoidGait steady(Genes(), kTick);
  steady.StartSteady();
  EXPECT_EQ(loop.NextTargets(0.0, 0.0, -0.5)[kLAnklePitch],
            steady.NextTargets(0.0, 0.0, -0.5)[kLAnklePitch]);
  genes["Kd"] = std::nan("");
  EXPECT_THROW(SinusoidGait(genes, kTick), std::invalid_argument);
}

TEST(SinusoidGaitTest, RollRateGainAddsTheFilteredRateToBothAnkleRolls) {
  std::map<std::string, double> genes = Genes();
  genes["Kr"] = 0.01;
  SinusoidGait loop(genes, kTick);
  EXPECT_TRUE(loop.uses_feedback());  // Kr alone reads the roll
  SinusoidGait reference(Genes(), kTick);
  const auto plain = RunTicks(reference, 12);
  // The roll steps by 0.1 rad after the first tick, as the pitch does in the Kd test; the
  // pitch moves too, and Kr's correction must not take it in.
  const double a = kTick / (kTick + SinusoidGait::kPitchRateTau);
  for (int k = 0; k < 12; ++k) {
    const double roll = k == 0 ? 0.1 : 0.2;
    const auto t = loop.NextTargets(0.0, 0.0, roll, roll);
    const double rate = k == 0 ? 0.0 : a * (0.1 / kTick) * std::pow(1 - a, k - 1);
    EXPECT_NEAR(t[kLAnkleRoll], plain[k][kLAnkleRoll] + 0.01 * rate, kTol) << k;
    EXPECT_NEAR(t[kRAnkleRoll], plain[k][kRAnkleRoll] + 0.01 * rate, kTol) << k;
    EXPECT_EQ(t[kLAnklePitch], plain[k][kLAnklePitch]);
    EXPECT_EQ(t[kLHipRoll], plain[k][kLHipRoll]);
  }
  // A roll rate of 20 rad/s held for a second asks for 0.2 rad: clamped.
  SinusoidGait strong(genes, kTick);
  std::vector<double> t;
  for (int k = 0; k < 40; ++k) t = strong.NextTargets(0.0, 0.0, 0.0, 0.5 * k);
  SinusoidGait reference40(Genes(), kTick);
  const auto plain40 = RunTicks(reference40, 40);
  EXPECT_NEAR(t[kLAnkleRoll], plain40[39][kLAnkleRoll] + SinusoidGait::kMaxRollCorrection, kTol);
  EXPECT_NEAR(t[kRAnkleRoll], plain40[39][kRAnkleRoll] + SinusoidGait::kMaxRollCorrection, kTol);
  // A restart forgets the last roll.
  loop.StartSteady();
  SinusoidGait steady(Genes(), kTick);
  steady.StartSteady();
  EXPECT_EQ(loop.NextTargets(0.0, 0.0, 0.0, -0.5)[kLAnkleRoll],
            steady.NextTargets(0.0, 0.0, 0.0, -0.5)[kLAnkleRoll]);
  genes["Kr"] = std::nan("");
  EXPECT_THROW(SinusoidGait(genes, kTick), std::invalid_argument);
}

TEST(SinusoidGaitTest, HipRollMirroredOnTheRight) {
  SinusoidGait gait(Genes(), kTick);
  const auto t = RunTicks(gait, 50);
  EXPECT_NEAR(t[42][kLHipRoll], 0.02 + 0.1 * S(0.2), kTol);   // +E, first half
  EXPECT_NEAR(t[47][kLHipRoll], 0.02 + 0.03 * S(0.7), kTol);  // +Eb, second half
  EXPECT_NEAR(t[47][kRHipRoll], 0.02 - 0.1 * S(0.2), kTol);   // -E, phase 0.2 at tick 47
  EXPECT_NEAR(t[42][kRHipRoll], 0.02 - 0.03 * S(0.7), kTol);  // -Eb
  // Around Or the two legs roll to opposite sides.
  EXPECT_GT(t[42][kLHipRoll], 0.02);
  EXPECT_LT(t[47][kRHipRoll], 0.02);
}

TEST(SinusoidGaitTest, ShoulderUsesDpThenDnAroundOs) {
  SinusoidGait gait(Genes(), kTick);
  const auto t = RunTicks(gait, 50);
  EXPECT_NEAR(t[42][kLShoulder], 1.57 + 0.4 * S(0.2), kTol);
  EXPECT_NEAR(t[47][kLShoulder], 1.57 + 0.3 * S(0.7), kTol);
  EXPECT_NEAR(t[42][kRShoulder], 1.57 + 0.3 * S(0.7), kTol);
}

TEST(SinusoidGaitTest, ShoulderPhaseGeneShiftsTheArms) {
  auto genes = Genes();
  genes["ts"] = 0.5;
  SinusoidGait gait(genes, kTick);
  const auto t = RunTicks(gait, 50);
  // Left shoulder now starts at 0.5 (wraps at 5, 15, ...), right at 0 (wraps at 10, 20, ...).
  EXPECT_NEAR(t[42][kLShoulder], 1.57 + 0.3 * S(0.7), kTol);
  EXPECT_NEAR(t[42][kRShoulder], 1.57 + 0.4 * S(0.2), kTol);
}

TEST(SinusoidGaitTest, PeriodGeneIsInMilliseconds) {
  auto genes = Genes();
  genes["T"] = 500;  // 0.5 s: 0.05 cycles per 25 ms tick, first wrap at tick 20
  SinusoidGait gait(genes, kTick);
  const auto t = RunTicks(gait, 25);
  EXPECT_NEAR(t[19][kLHipPitch], -0.3, kTol);
  EXPECT_NEAR(t[20][kLHipPitch], -0.3, kTol);
  EXPECT_NEAR(t[23][kLHipPitch], -0.3 + 0.25 * -0.6 * S(0.15), kTol);
  EXPECT_NEAR(gait.time(), 25 * kTick, kTol);
}

TEST(SinusoidGaitTest, TimeCountsTicksAndResetRestarts) {
  SinusoidGait gait(Genes(), kTick);
  EXPECT_EQ(gait.time(), 0.0);
  const auto first = RunTicks(gait, 30);
  EXPECT_NEAR(gait.time(), 0.75, kTol);
  gait.Reset();
  EXPECT_EQ(gait.time(), 0.0);
  const auto again = RunTicks(gait, 30);
  EXPECT_EQ(first, again);
}

TEST(SinusoidGaitTest, PhasesOutsideUnitIntervalWrap) {
  auto shifted = Genes();
  shifted["tj"] = 1.25;
  auto negative = Genes();
  negative["tj"] = -0.75;
  SinusoidGait base(Genes(), kTick), a(shifted, kTick), b(negative, kTick);
  const auto t0 = RunTicks(base, 30), t1 = RunTicks(a, 30), t2 = RunTicks(b, 30);
  for (int i = 0; i < 30; ++i) {
    EXPECT_NEAR(t1[i][kLKnee], t0[i][kLKnee], kTol);
    EXPECT_NEAR(t2[i][kRKnee], t0[i][kRKnee], kTol);
  }
}

// A gait library switches to a gait with StartSteady at the old gait's cycle boundary: the new
// gait must then command exactly what it would at a boundary of its own steady walk. The taus
// lie before and after the hip's and T is not a whole number of ticks, where each joint's wrap
// to 0 moves it off its tau by part of a tick.
TEST(SinusoidGaitTest, StartSteadyCommandsWhatTheRunningGaitDoesAtACycleBoundary) {
  auto genes = Genes();
  genes["T"] = 238.9;
  genes["th"] = 0.0178;
  genes["tj"] = 0.0959;
  genes["ts"] = 0.6;
  genes["Oa"] = 0.05;
  genes["F"] = 0.1;
  genes["Fb"] = 0.07;
  genes["ta"] = 0.3;
  SinusoidGait running(genes, kTick);
  int boundaries = 0;
  while (boundaries < 6) {
    running.NextTargets();
    if (running.cycle_ended()) ++boundaries;
  }
  SinusoidGait started(genes, kTick);
  RunTicks(started, 7);  // mid-cycle: StartSteady must not depend on where it is called
  started.StartSteady();
  const auto expected = RunTicks(running, 25), got = RunTicks(started, 25);
  for (int i = 0; i < 25; ++i) {
    for (size_t j = 0; j < expected[i].size(); ++j) {
      EXPECT_NEAR(got[i][j], expected[i][j], kTol) << "tick " << i << ", joint " << j;
    }
  }
}

TEST(SinusoidGaitTest, StartSteadyReturnsForAnAbsurdlyLongPeriod) {
  auto genes = Genes();
  genes["T"] = 1e300;  // finite and positive, so accepted; no oscillator would ever wrap
  SinusoidGait gait(genes, kTick);
  gait.StartSteady();
  for (const double target : RunTicks(gait, 2)[1]) EXPECT_TRUE(std::isfinite(target));
}

TEST(SinusoidGaitTest, MissingGeneOrBadPeriodThrows) {
  auto genes = Genes();
  genes.erase("Cb");
  EXPECT_THROW(SinusoidGait(genes, kTick), std::invalid_argument);
  genes = Genes();
  genes["T"] = 0;
  EXPECT_THROW(SinusoidGait(genes, kTick), std::invalid_argument);
  EXPECT_THROW(SinusoidGait(Genes(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace walkopt
