#ifndef WALKOPT_ENV_BULLET_SETTINGS_H_
#define WALKOPT_ENV_BULLET_SETTINGS_H_

// env.bullet: the Bullet engine's world, as V-REP 3.4's "precise" preset set up Bullet 2.83
// (docs/engines.md, "Bullet, driven as V-REP drove it"). No Bullet header here: EnvConfig holds
// these numbers and only env/bullet/*.cc sees Bullet.

namespace walkopt {

class ConfigReader;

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
};

// Reads `bullet` (a child of env); throws ConfigError naming the key.
BulletSettings ParseBulletSettings(const ConfigReader& bullet);

}  // namespace walkopt

#endif  // WALKOPT_ENV_BULLET_SETTINGS_H_
