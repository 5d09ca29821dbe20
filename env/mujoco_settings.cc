// env.mujoco: MuJoCo's contact parameters, checked here so a bad value is refused naming its
// key rather than silently clamped by MuJoCo.

#include <string>

#include "env/env_config.h"

namespace walkopt {
namespace {

std::vector<double> ReadSolref(const ConfigReader& k, double step) {
  const std::vector<double> v = k.GetDoubleList("solref", MujocoSettings().solref);
  if (v.size() != 2) {
    k.Fail("solref", "expected [timeconst, dampratio] or [-stiffness, -damping], got " +
                         std::to_string(v.size()) + " numbers");
  }
  if (v[0] > 0 && v[1] > 0) {
    // MuJoCo raises a time constant under two steps to two steps without a word.
    if (v[0] < 2 * step) {
      k.Fail("solref[0]", "time constant must be >= 2 steps (" + std::to_string(2 * step) + " s)");
    }
    return v;
  }
  if (v[0] < 0 && v[1] <= 0) return v;
  k.Fail("solref", "expected both > 0 ([timeconst, dampratio]) or stiffness < 0 and damping <= 0");
}

std::vector<double> ReadSolimp(const ConfigReader& k) {
  std::vector<double> v = k.GetDoubleList("solimp", MujocoSettings().solimp);
  if (v.size() != 3 && v.size() != 5) {
    k.Fail("solimp", "expected [dmin, dmax, width] or [dmin, dmax, width, midpoint, power]");
  }
  if (v.size() == 3) v.insert(v.end(), {0.5, 2.0});
  for (int i = 0; i < 2; ++i) {
    if (!(v[i] > 0 && v[i] < 1)) k.Fail("solimp[" + std::to_string(i) + "]", "must be in (0, 1)");
  }
  if (!(v[2] >= 0)) k.Fail("solimp[2]", "width must be >= 0 m");
  if (!(v[3] > 0 && v[3] < 1)) k.Fail("solimp[3]", "midpoint must be in (0, 1)");
  if (!(v[4] >= 1)) k.Fail("solimp[4]", "power must be >= 1");
  return v;
}

}  // namespace

MujocoSettings ParseMujocoSettings(const ConfigReader& k, double step) {
  MujocoSettings m;
  m.solref = ReadSolref(k, step);
  m.solimp = ReadSolimp(k);
  m.cone = k.GetString("cone", m.cone);
  if (m.cone != "pyramidal" && m.cone != "elliptic") {
    k.Fail("cone", "must be pyramidal or elliptic, got '" + m.cone + "'");
  }
  m.impratio = k.GetDouble("impratio", m.impratio);
  if (!(m.impratio >= 1 && m.impratio <= 1000)) k.Fail("impratio", "must be in [1, 1000]");
  const int64_t noslip = k.GetInt("noslip_iterations", m.noslip_iterations);
  if (noslip < 0 || noslip > 1000) k.Fail("noslip_iterations", "must be in [0, 1000]");
  m.noslip_iterations = static_cast<int>(noslip);
  k.CheckNoUnknownKeys();
  return m;
}

}  // namespace walkopt
