// env.bullet: each value checked here, so a bad one is refused naming its key.

#include "env/bullet_settings.h"

#include <cstdint>

#include "base/config_reader.h"

namespace walkopt {

BulletSettings ParseBulletSettings(const ConfigReader& k) {
  BulletSettings b;
  b.step = k.GetDouble("step", b.step);
  if (!(b.step == 0 || (b.step >= 1e-4 && b.step <= 0.025))) {
    k.Fail("step", "must be in [0.0001, 0.025] s (0: by servo law)");
  }
  const int64_t iterations = k.GetInt("iterations", b.iterations);
  if (iterations < 1 || iterations > 10000) k.Fail("iterations", "must be in [1, 10000]");
  b.iterations = static_cast<int>(iterations);
  b.split_impulse = k.GetBool("split_impulse", b.split_impulse);
  b.split_impulse_threshold = k.GetDouble("split_impulse_threshold", b.split_impulse_threshold);
  if (!(b.split_impulse_threshold <= 0 && b.split_impulse_threshold >= -0.1)) {
    k.Fail("split_impulse_threshold", "must be in [-0.1, 0] m (a penetration)");
  }
  b.contact_erp = k.GetDouble("contact_erp", b.contact_erp);
  if (!(b.contact_erp >= 0 && b.contact_erp <= 1)) k.Fail("contact_erp", "must be in [0, 1]");
  b.deep_contact_erp = k.GetDouble("deep_contact_erp", b.deep_contact_erp);
  if (!(b.deep_contact_erp >= 0 && b.deep_contact_erp <= 1)) {
    k.Fail("deep_contact_erp", "must be in [0, 1] (0: contact_erp at any depth)");
  }
  b.margin = k.GetDouble("margin", b.margin);
  if (!(b.margin > 0 && b.margin <= 0.05)) k.Fail("margin", "must be in (0, 0.05] m");
  b.joint_stop_erp = k.GetDouble("joint_stop_erp", b.joint_stop_erp);
  if (!(b.joint_stop_erp > 0 && b.joint_stop_erp <= 1)) {
    k.Fail("joint_stop_erp", "must be in (0, 1]");
  }
  b.floor_restitution = k.GetDouble("floor_restitution", b.floor_restitution);
  if (!(b.floor_restitution >= 0 && b.floor_restitution <= 1)) {
    k.Fail("floor_restitution", "must be in [0, 1]");
  }
  b.self_collision = k.GetBool("self_collision", b.self_collision);
  k.CheckNoUnknownKeys();
  return b;
}

}  // namespace walkopt
