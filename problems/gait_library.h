#ifndef WALKOPT_PROBLEMS_GAIT_LIBRARY_H_
#define WALKOPT_PROBLEMS_GAIT_LIBRARY_H_

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "problems/sinusoid_gait.h"

namespace walkopt {

// What the robot senses each control tick, as a gait library reads it.
struct GaitSenses {
  double torso_yaw = 0;       // rad
  double lateral_offset = 0;  // m, the torso's dy since the start
  double torso_pitch = 0;     // rad, > 0 leaning forward
  double torso_roll = 0;      // rad, > 0 leaning right
  // Pitch (rad, > 0 toes down) of the foot bearing the robot's weight, from the torso pitch
  // and that leg's hip, knee and ankle pitch angles; valid only when `stance`.
  double stance_foot_pitch = 0;
  bool stance = false;  // a foot carries most of the weight (its contact force)
};

// A set of sinusoid gaits, one per terrain (flat, up, down), and the rule that picks one from
// what the robot senses. Genes: the flat gait's under their own names, the others under
// "up." and "down." (each optional: a terrain without a gait keeps the flat one), and
//   Su, Sd: the sensed slope (rad) past which the up (> Su) or down (< -Sd) gait takes over;
//   Sf:     the slope magnitude under which a slope gait hands back to the flat one;
//   Sb:     the blend time (s) from the old gait's targets to the new one's;
//   Sc:     the cycles in a row a sensed terrain must persist before the switch (rounded);
//   Zf, Zu, Zd: what the flat, up and down gaits read on flat ground (rad; each gait's feet
//           roll through a step differently), subtracted from their readings;
//   St:     the slope ahead: the decision reads this cycle's slope plus St times its change
//           from the last cycle's (default 0), so a reading falling at a crest acts sooner;
//   Sl:     the cycles in a row to confirm leaving a slope gait (0, the default: Sc);
//   Ss:     the cycle ends not read after a blend (default 1);
//   Sw:     the crest trigger's window (ticks, rounded; 0, the default: no trigger): while the up
//           gait runs, the sensed slope averaged over the last Sw stance ticks is read every
//           tick, and once it falls under -Sk the library leaves the up gait at once, for the
//           flat gait (Sg < 0.5) or the down one (Sg >= 0.5), blended in over Sj (s).
// The sensed slope is the stance foot's pitch, negated (a foot flat on an uphill points its
// toes up), averaged over the active gait's last cycle. It is read, and a switch made, only
// when that gait ends a cycle; the new gait starts at its own cycle start at full amplitude and
// its targets are blended in over Sb while the old gait runs on. The cycle of a blend and the
// Ss after it are not read (the robot is between two gaits).
class GaitLibrary {
 public:
  enum Terrain { kFlat = 0, kUp = 1, kDown = 2 };

  GaitLibrary(const std::map<std::string, double>& genes, double control_tick_s);

  // Whether `genes` describe a library (any up. or down. gene).
  static bool IsLibrary(const std::map<std::string, double>& genes);
  // The switching genes with their defaults, in the order GenomeSpec lists them.
  static const std::vector<std::pair<std::string, double>>& SwitchDefaults();
  static const char* TerrainName(int terrain);

  std::vector<double> NextTargets(const GaitSenses& senses);

  int active() const { return active_; }
  // The sensed slope (rad) of the last completed cycle.
  double slope_estimate() const { return slope_estimate_; }
  struct Switch {
    double time;  // s
    int from, to;
    double slope;  // the sensed slope that made it
  };
  const std::vector<Switch>& switches() const { return switches_; }

 private:
  int Decide(double slope) const;
  void EndCycle();
  // The crest trigger: the up gait's per-tick reading window, and the switch it makes.
  void ReadCrest(const GaitSenses& senses);
  void SwitchTo(int terrain, double blend_s, double slope);

  std::unique_ptr<SinusoidGait> gaits_[3];  // null: that terrain uses the flat gait
  double up_threshold_, down_threshold_, flat_threshold_, blend_s_;
  int confirm_cycles_;
  double flat_reading_[3];
  double tick_s_;
  double trend_;
  int leave_cycles_, settle_cycles_;
  int crest_window_;
  double crest_level_, crest_blend_s_;
  int crest_target_;
  std::vector<double> crest_readings_;  // the last crest_window_ stance readings, a ring
  int crest_next_ = 0;
  bool crest_full_ = false;
  double blend_total_s_ = 0;  // the running blend's length
  int active_ = kFlat;
  int pending_ = -1;  // the terrain sensed at the last cycle end, if not the active one's
  int pending_count_ = 0;
  int settle_ = 0;         // cycle ends still to skip after a blend
  int previous_ = -1;      // the gait being blended out, or -1
  double blend_left_ = 0;  // s
  double slope_sum_ = 0;
  int slope_count_ = 0;
  double slope_estimate_ = 0;
  int tick_ = 0;
  int cycles_ = 0;  // cycles ended by the active gaits
  std::vector<Switch> switches_;
};

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_GAIT_LIBRARY_H_
