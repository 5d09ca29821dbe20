#ifndef WALKOPT_ENV_BULLET_SETTINGS_H_
#define WALKOPT_ENV_BULLET_SETTINGS_H_

// env.bullet: the Bullet engine's world, as V-REP 3.4's "precise" preset set up Bullet 2.83
// (docs/engines.md, "Bullet, driven as V-REP drove it"). No Bullet header here: EnvConfig holds
// these numbers and only env/bullet/*.cc sees Bullet.

#include "env/settings_table.h"

namespace walkopt {

struct BulletSettings {
  // s; 0: 0.005, one Bullet step per V-REP dynamics pass (the preset's 5 ms), when every servo
  // is V-REP's velocity loop, else 0.001 (the datasheet's PD servos are torques, explicit in
  // the step: at 5 ms they throw the light feet).
  double step = 0;
  int iterations = 100;  // sequential-impulse iterations (the "precise" preset)
  bool split_impulse = true;
  // Penetration (m, < 0) past which split impulse resolves a contact's depth: Bullet's -0.04
  // units at V-REP's x10 length scaling.
  double split_impulse_threshold = -0.004;
  // Contact ERP: Bullet 2.83 used m_erp (0.2) for shallow contacts and m_erp2 (0.8) for those
  // deeper than the split threshold; 3.24 uses m_erp2 for all. deep_contact_erp 0 gives 3.24's.
  double contact_erp = 0.2;
  double deep_contact_erp = 0.8;
  // Convex margin of the boxes (m): 0.04 units at x10 scaling, clamped by Bullet to a tenth of
  // a box's smallest half-extent (0.75 mm for the 15 mm sole boxes).
  double margin = 0.004;
  double joint_stop_erp = 0.2;     // V-REP's per-joint stop ERP (the limit rows)
  double floor_restitution = 0.5;  // the floor tiles'; the robot's is 0 (their product counts)
  bool self_collision = false;     // V-REP's NAO: links do not collide with each other

  // env.bullet, each value bounded here so a bad one is refused naming its key.
  template <class S, class V>
  static void Fields(S& b, V& v) {
    v.Number("step", b.step, Bound::In(1e-4, 0.025).OrZero().Unit("s").Note("(0: by servo law)"));
    v.Integer("iterations", b.iterations, 1, 10000);
    v.Flag("split_impulse", b.split_impulse);
    v.Number("split_impulse_threshold", b.split_impulse_threshold,
             Bound::In(-0.1, 0).Unit("m").Note("(a penetration)"));
    v.Number("contact_erp", b.contact_erp, Bound::In(0, 1));
    v.Number("deep_contact_erp", b.deep_contact_erp,
             Bound::In(0, 1).Note("(0: contact_erp at any depth)"));
    v.Number("margin", b.margin, Bound::AboveTo(0, 0.05).Unit("m"));
    v.Number("joint_stop_erp", b.joint_stop_erp, Bound::AboveTo(0, 1));
    v.Number("floor_restitution", b.floor_restitution, Bound::In(0, 1));
    v.Flag("self_collision", b.self_collision);
  }
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_BULLET_SETTINGS_H_
