#include "optimizers/bound_repair.h"

#include <algorithm>
#include <cmath>

namespace walkopt {

double Reflect(double v, double lo, double hi) {
  if (v >= lo && v <= hi) return v;
  const double width = hi - lo;
  if (!(width > 0) || !std::isfinite(v)) return std::clamp(v, lo, hi);
  double t = std::fmod(v - lo, 2 * width);
  if (t < 0) t += 2 * width;
  const double r = t <= width ? lo + t : lo + 2 * width - t;
  return std::clamp(r, lo, hi);  // guards against rounding just past an end
}

Vector ReflectIntoBounds(Vector x, const Bounds& bounds) {
  for (size_t i = 0; i < x.size() && i < bounds.lower.size(); ++i) {
    x[i] = Reflect(x[i], bounds.lower[i], bounds.upper[i]);
  }
  return x;
}

}  // namespace walkopt
