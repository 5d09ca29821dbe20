#ifndef WALKOPT_PROBLEMS_SINUSOID_GAIT_H_
#define WALKOPT_PROBLEMS_SINUSOID_GAIT_H_

#include <map>
#include <string>
#include <vector>

namespace walkopt {

// The paper's open-loop gait (docs/facts/implementation-facts.md, "Joint trajectories"): each joint
// keeps a phase in cycles that starts at its tau, grows by tick/T per control tick and wraps from 1
// to 0; angle = Theta0 + f * amp * sin(2 pi phase), amp = alpha in the first half-cycle and beta in
// the second; f = 0 during the joint's first cycle, +0.25 at each wrap, up to 1.
// Right joints are half a cycle behind; hip roll is +E left, -E right; ankle pitch =
// -(hip pitch + knee pitch) and ankle roll = -(hip roll) from the commanded angles.
// Beyond the paper, genes Oa, F, Fb, ta (default 0, absent = 0) add a fifth sinusoid to the
// ankle pitch, Oa + f * (F | Fb) * sin(2 pi phase) with phase starting at ta: a forward lean
// and an ankle push-off, which the paper's foot-parallel ankle cannot make.
// Beyond the paper, gene Ky (default 0, absent = 0) closes a heading loop: the hip pitch
// amplitudes become alpha (1 + Ky yaw) on the left and (1 - Ky yaw) on the right, so a robot
// turned left (yaw > 0) lengthens its left steps and turns back; the factor is kept in [0, 2].
// Gene Kl (default 0) adds the sideways offset: the loop steers on yaw + Kl dy, so a robot
// that has crabbed left of its start line (dy > 0) heads back to it.
// Beyond the paper, genes Kp and Pr (default 0) close a pitch loop: both ankle pitch targets
// get Kp (pitch - Pr), pitch the torso pitch (rad, > 0 leaning forward) low-pass filtered with
// a time constant of one gait cycle, so a robot tipping back as it meets a slope leans its
// feet against it; the correction is kept within +-kMaxPitchCorrection.
// Gene Kd (default 0) adds the pitch's rate to that correction, Kd x (rad/s), the rate taken
// tick to tick and low-passed over kPitchRateTau: the cycle-long filter of Kp answers a slope,
// too slowly for a push or the servo noise within a step.
// Gene Kr (default 0) is its sideways twin: both ankle roll targets get Kr x the torso roll's
// rate (rad/s, roll > 0 leaning right), taken and low-passed the same way, within
// +-kMaxRollCorrection.
// yaw is the torso yaw averaged over the last gait cycle, taken when the left hip's phase wraps
// (the torso sways in yaw within every step; feeding that back would shake the gait), so a
// factor changes only where both hips' sines are zero and the targets never jump.
class SinusoidGait {
 public:
  // `genes` holds every gene by name (see GenomeSpec::PaperDefault for names).
  SinusoidGait(const std::map<std::string, double>& genes, double control_tick_s);

  // The joints commanded, in output order: LHipRoll, LHipPitch, LKneePitch, LAnklePitch,
  // LAnkleRoll, RHipRoll, RHipPitch, RKneePitch, RAnklePitch, RAnkleRoll, LShoulderPitch,
  // RShoulderPitch.
  static const std::vector<std::string>& JointNames();

  void Reset();
  // Targets for the current tick (before any joint-limit clamp), then advances the phases.
  // `torso_yaw` (rad, about the vertical) and `lateral_offset` (m, the torso's dy since the
  // start) are only read when Ky != 0, `torso_pitch` (rad) only when Kp or Kd != 0,
  // `torso_roll` (rad) only when Kr != 0.
  std::vector<double> NextTargets(double torso_yaw = 0.0, double lateral_offset = 0.0,
                                  double torso_pitch = 0.0, double torso_roll = 0.0);
  bool uses_feedback() const {
    return heading_gain_ != 0.0 || pitch_gain_ != 0.0 || pitch_rate_gain_ != 0.0 ||
           roll_rate_gain_ != 0.0;
  }
  // Whether the last NextTargets ended a gait cycle (the left hip pitch's phase wrapped).
  bool cycle_ended() const { return cycle_ended_; }
  // Restarts the gait at the start of a cycle (left hip pitch at phase 0, every joint at its
  // phase relative to it) at full amplitude, with its loops' filters restarted: a gait
  // library switches to it at the previous gait's cycle boundary (problems/gait_library.h).
  void StartSteady();
  static constexpr double kMaxPitchCorrection = 0.3;  // rad
  static constexpr double kPitchRateTau = 0.025;      // s, also the roll rate's
  static constexpr double kMaxRollCorrection = 0.1;   // rad; the ankle roll's range is ~1.2
  double time() const;                                // time of the next tick (s)

 private:
  struct Oscillator {
    double offset, alpha, beta, phase0;
    double phase;
    double ramp;
    double Angle() const;
    bool Advance(double dphase);  // true when the phase wrapped
  };
  std::vector<Oscillator> oscillators_;  // hip roll, hip pitch, knee, shoulder, ankle; L, R
  double period_s_;
  double tick_s_;
  double heading_gain_ = 0.0;
  double lateral_gain_ = 0.0;
  double steer_ = 0.0;  // Ky x the last cycle's mean yaw
  double yaw_sum_ = 0.0;
  int yaw_count_ = 0;
  double pitch_gain_ = 0.0;
  double pitch_reference_ = 0.0;
  double pitch_filtered_ = 0.0;
  bool pitch_started_ = false;  // the filter starts at the first pitch read
  // An angle's rate (rad/s): its change per tick, low-passed over kPitchRateTau; 0 until the
  // second reading after a Restart.
  struct RateFilter {
    bool started = false;
    double last = 0.0;
    double rate = 0.0;
    double Update(double angle, double tick_s);
    void Restart() { *this = RateFilter(); }
  };
  double pitch_rate_gain_ = 0.0;
  RateFilter pitch_rate_;
  double roll_rate_gain_ = 0.0;
  RateFilter roll_rate_;
  // The loops' ankle corrections for this tick (0 when their gains are), their filters advanced.
  double PitchCorrection(double torso_pitch);
  double RollCorrection(double torso_roll);
  int tick_ = 0;
  bool cycle_ended_ = false;
};

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_SINUSOID_GAIT_H_
