#ifndef WALKOPT_OPTIMIZERS_PARETO_H_
#define WALKOPT_OPTIMIZERS_PARETO_H_

#include <vector>

#include "optimizers/types.h"

namespace walkopt {

// a dominates b: no objective worse, one better (all minimised).
bool Dominates(const Vector& a, const Vector& b);

// The non-dominated set of the points offered so far, in the order they arrived. A point equal
// in every objective to a kept one is not kept (the first stays). A NaN objective counts as +inf.
class ParetoArchive {
 public:
  // True when `p` joins the set (it may push out points it dominates).
  bool Offer(ParetoPoint p);
  const std::vector<ParetoPoint>& points() const { return points_; }

 private:
  std::vector<ParetoPoint> points_;
};

std::vector<ParetoPoint> NonDominated(const std::vector<ParetoPoint>& points);

// The hypervolume the objective vectors dominate up to `reference` (pagmo's exact algorithms);
// points that do not dominate the reference add nothing. Throws std::invalid_argument when the
// dimensions disagree.
double Hypervolume(const std::vector<Vector>& objectives, const Vector& reference);

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_PARETO_H_
