#ifndef WALKOPT_PROBLEMS_SINUSOID_GAIT_H_
#define WALKOPT_PROBLEMS_SINUSOID_GAIT_H_

#include <map>
#include <string>
#include <vector>

namespace walkopt {

// The paper's open-loop gait (implementation-facts.md, "Joint trajectories"): each joint keeps
// a phase in cycles that starts at its tau, grows by tick/T per control tick and wraps from 1
// to 0; angle = Theta0 + f * amp * sin(2 pi phase), amp = alpha in the first half-cycle and
// beta in the second; f = 0 during the joint's first cycle, +0.25 at each wrap, up to 1.
// Right joints are half a cycle behind; hip roll is +E left, -E right; ankle pitch =
// -(hip pitch + knee pitch) and ankle roll = -(hip roll) from the commanded angles.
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
  std::vector<double> NextTargets();
  double time() const;  // time of the next tick (s)

 private:
  struct Oscillator {
    double offset, alpha, beta, phase0;
    double phase;
    double ramp;
    double Angle() const;
    void Advance(double dphase);
  };
  std::vector<Oscillator> oscillators_;  // hip roll, hip pitch, knee, shoulder; L then R
  double period_s_;
  double tick_s_;
  int tick_ = 0;
};

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_SINUSOID_GAIT_H_
