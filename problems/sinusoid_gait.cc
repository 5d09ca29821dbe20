#include "problems/sinusoid_gait.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace walkopt {
namespace {

// Phase accumulated from repeated tick/T additions lands a few ulps short of 1 when T is a
// whole number of ticks (10 x 0.1 = 0.9999999999999999); without a tolerance that cycle would
// last one tick longer than the equations say.
constexpr double kWrapTolerance = 1e-9;

// Oscillator slots: left joints then right joints.
enum Slot { kHipRoll = 0, kHipPitch = 1, kKnee = 2, kShoulder = 3, kAnkle = 4, kPerSide = 5 };

double Gene(const std::map<std::string, double>& genes, const std::string& name) {
  auto it = genes.find(name);
  if (it == genes.end()) throw std::invalid_argument("sinusoid gait: missing gene '" + name + "'");
  return it->second;
}

double WrapUnit(double phase) { return phase - std::floor(phase); }

}  // namespace

double SinusoidGait::Oscillator::Angle() const {
  const double amplitude = phase < 0.5 ? alpha : beta;
  return offset + ramp * amplitude * std::sin(2.0 * std::numbers::pi * phase);
}

bool SinusoidGait::Oscillator::Advance(double dphase) {
  phase += dphase;
  if (phase + kWrapTolerance >= 1.0) {
    // The authors' rule, taken literally: the phase restarts at 0 rather than at phase - 1, so
    // every cycle after the first rounds up to a whole number of ticks.
    phase = 0.0;
    ramp = std::min(1.0, ramp + 0.25);  // equation 4: n/4 for the first 4 cycles
    return true;
  }
  return false;
}

SinusoidGait::SinusoidGait(const std::map<std::string, double>& genes, double control_tick_s)
    : period_s_(Gene(genes, "T") / 1000.0), tick_s_(control_tick_s) {
  // Individual files written before Ky existed have no Ky: they are open-loop gaits.
  if (auto it = genes.find("Ky"); it != genes.end()) heading_gain_ = it->second;
  if (auto it = genes.find("Kl"); it != genes.end()) lateral_gain_ = it->second;
  if (auto it = genes.find("Kp"); it != genes.end()) pitch_gain_ = it->second;
  if (auto it = genes.find("Pr"); it != genes.end()) pitch_reference_ = it->second;
  if (auto it = genes.find("Kd"); it != genes.end()) pitch_rate_gain_ = it->second;
  if (auto it = genes.find("Kr"); it != genes.end()) roll_rate_gain_ = it->second;
  if (!std::isfinite(heading_gain_) || !std::isfinite(lateral_gain_) ||
      !std::isfinite(pitch_gain_) || !std::isfinite(pitch_reference_) ||
      !std::isfinite(pitch_rate_gain_) || !std::isfinite(roll_rate_gain_)) {
    throw std::invalid_argument("sinusoid gait: genes Ky, Kl, Kp, Pr, Kd and Kr must be finite");
  }
  if (!(period_s_ > 0) || !std::isfinite(period_s_)) {
    throw std::invalid_argument("sinusoid gait: gene T must be a positive period in ms");
  }
  if (!(tick_s_ > 0) || !std::isfinite(tick_s_)) {
    throw std::invalid_argument("sinusoid gait: control tick must be positive");
  }
  struct Joint {
    double offset, alpha, beta, tau;
  };
  Joint left[kPerSide];
  left[kHipRoll] = {Gene(genes, "Or"), Gene(genes, "E"), Gene(genes, "Eb"), 0.0};
  left[kHipPitch] = {Gene(genes, "Oc"), Gene(genes, "A"), Gene(genes, "B"), Gene(genes, "th")};
  left[kKnee] = {Gene(genes, "Oj"), Gene(genes, "C"), Gene(genes, "Cb"), Gene(genes, "tj")};
  left[kShoulder] = {Gene(genes, "Os"), Gene(genes, "Dp"), Gene(genes, "Dn"), Gene(genes, "ts")};
  // Individual files written before the ankle genes existed keep the paper's ankle.
  auto later = [&genes](const char* name) {
    auto it = genes.find(name);
    return it == genes.end() ? 0.0 : it->second;
  };
  left[kAnkle] = {later("Oa"), later("F"), later("Fb"), later("ta")};
  for (const Joint& j : left) {
    if (!std::isfinite(j.offset) || !std::isfinite(j.alpha) || !std::isfinite(j.beta) ||
        !std::isfinite(j.tau)) {
      throw std::invalid_argument("sinusoid gait: every gene must be finite");
    }
  }
  for (int side = 0; side < 2; ++side) {
    for (int j = 0; j < kPerSide; ++j) {
      Joint joint = left[j];
      // Right joints run half a cycle behind; the right hip roll mirrors the left one.
      if (side == 1 && j == kHipRoll) {
        joint.alpha = -joint.alpha;
        joint.beta = -joint.beta;
      }
      const double phase0 = WrapUnit(joint.tau + 0.5 * side);
      oscillators_.push_back({joint.offset, joint.alpha, joint.beta, phase0, phase0, 0.0});
    }
  }
}

const std::vector<std::string>& SinusoidGait::JointNames() {
  static const std::vector<std::string> names = {
      "LHipRoll",  "LHipPitch",  "LKneePitch",  "LAnklePitch", "LAnkleRoll",     "RHipRoll",
      "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",  "LShoulderPitch", "RShoulderPitch"};
  return names;
}

void SinusoidGait::Reset() {
  for (auto& o : oscillators_) {
    o.phase = o.phase0;
    o.ramp = 0.0;
  }
  tick_ = 0;
  steer_ = yaw_sum_ = 0.0;
  yaw_count_ = 0;
  pitch_filtered_ = 0.0;
  pitch_started_ = false;
  pitch_rate_.Restart();
  roll_rate_.Restart();
}

void SinusoidGait::StartSteady() {
  Reset();
  // A running gait's joints do not keep their tau offsets from the hip: each wraps to 0 rather
  // than to phase - 1, so at a cycle boundary their offsets are whole ticks. Running the
  // oscillators to the hip's second wrap (every joint has wrapped once by then) gives exactly
  // the phases the gait has at any later boundary; starting from the taus instead put some
  // joints a tick out of step with the others, enough to make the robot fall.
  const double dphase = tick_s_ / period_s_;
  // A period of over a million ticks (T past hours) would take that many steps, or never wrap
  // once dphase is below the phase's rounding: such a gait keeps its start phases.
  int hip_wraps = dphase < 1e-6 ? 2 : 0;
  while (hip_wraps < 2) {
    for (size_t i = 0; i < oscillators_.size(); ++i) {
      if (oscillators_[i].Advance(dphase) && i == kHipPitch) ++hip_wraps;
    }
  }
  for (auto& o : oscillators_) o.ramp = 1.0;
}

double SinusoidGait::RateFilter::Update(double angle, double tick_s) {
  if (started) rate += tick_s / (tick_s + kPitchRateTau) * ((angle - last) / tick_s - rate);
  started = true;
  last = angle;
  return rate;
}

double SinusoidGait::PitchCorrection(double torso_pitch) {
  if (pitch_gain_ == 0.0 && pitch_rate_gain_ == 0.0) return 0.0;
  if (!pitch_started_) {
    pitch_filtered_ = torso_pitch;
    pitch_started_ = true;
  } else {
    pitch_filtered_ += std::min(1.0, tick_s_ / period_s_) * (torso_pitch - pitch_filtered_);
  }
  const double rate = pitch_rate_.Update(torso_pitch, tick_s_);
  return std::clamp(pitch_gain_ * (pitch_filtered_ - pitch_reference_) + pitch_rate_gain_ * rate,
                    -kMaxPitchCorrection, kMaxPitchCorrection);
}

double SinusoidGait::RollCorrection(double torso_roll) {
  if (roll_rate_gain_ == 0.0) return 0.0;
  return std::clamp(roll_rate_gain_ * roll_rate_.Update(torso_roll, tick_s_), -kMaxRollCorrection,
                    kMaxRollCorrection);
}

std::vector<double> SinusoidGait::NextTargets(double torso_yaw, double lateral_offset,
                                              double torso_pitch, double torso_roll) {
  std::vector<double> targets;
  targets.reserve(JointNames().size());
  const double steer = steer_;
  const double ankle_correction = PitchCorrection(torso_pitch);
  const double roll_correction = RollCorrection(torso_roll);
  for (int side = 0; side < 2; ++side) {
    const Oscillator* o = &oscillators_[side * kPerSide];
    const double hip_roll = o[kHipRoll].Angle();
    double hip_pitch = o[kHipPitch].Angle();
    if (steer != 0.0) {
      const double factor = std::clamp(side == 0 ? 1.0 + steer : 1.0 - steer, 0.0, 2.0);
      hip_pitch = o[kHipPitch].offset + factor * (hip_pitch - o[kHipPitch].offset);
    }
    const double knee = o[kKnee].Angle();
    targets.push_back(hip_roll);
    targets.push_back(hip_pitch);
    targets.push_back(knee);
    // Ankles compensate the commanded hip and knee so the foot stays parallel to the torso;
    // beyond the paper, genes Oa, F, Fb, ta add an ankle pitch sinusoid (a push-off).
    targets.push_back(-(hip_pitch + knee) + o[kAnkle].Angle() + ankle_correction);
    targets.push_back(-hip_roll + roll_correction);
  }
  targets.push_back(oscillators_[kShoulder].Angle());
  targets.push_back(oscillators_[kPerSide + kShoulder].Angle());

  const double dphase = tick_s_ / period_s_;
  bool left_hip_wrapped = false;
  for (size_t i = 0; i < oscillators_.size(); ++i) {
    const bool wrapped = oscillators_[i].Advance(dphase);
    if (i == kHipPitch) left_hip_wrapped = wrapped;
  }
  cycle_ended_ = left_hip_wrapped;
  if (heading_gain_ != 0.0) {
    yaw_sum_ += torso_yaw + lateral_gain_ * lateral_offset;
    ++yaw_count_;
    if (left_hip_wrapped) {
      steer_ = heading_gain_ * yaw_sum_ / yaw_count_;
      yaw_sum_ = 0.0;
      yaw_count_ = 0;
    }
  }
  ++tick_;
  return targets;
}

double SinusoidGait::time() const { return tick_ * tick_s_; }

}  // namespace walkopt
