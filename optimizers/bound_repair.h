#ifndef WALKOPT_OPTIMIZERS_BOUND_REPAIR_H_
#define WALKOPT_OPTIMIZERS_BOUND_REPAIR_H_

#include "optimizers/types.h"

namespace walkopt {

// Mirrors v at the interval ends until it lies in [lo, hi] (a periodic fold with period
// 2 (hi - lo)), so a point just outside lands just inside instead of piling up on the bound.
double Reflect(double v, double lo, double hi);
Vector ReflectIntoBounds(Vector x, const Bounds& bounds);

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_BOUND_REPAIR_H_
