#include "optimizers/pareto.h"

#include <cmath>
#include <limits>
#include <pagmo/utils/hypervolume.hpp>
#include <stdexcept>

namespace walkopt {
namespace {

double Clean(double v) { return std::isnan(v) ? std::numeric_limits<double>::infinity() : v; }

}  // namespace

bool Dominates(const Vector& a, const Vector& b) {
  bool better = false;
  for (size_t i = 0; i < a.size(); ++i) {
    const double ai = Clean(a[i]), bi = Clean(b[i]);
    if (ai > bi) return false;
    if (ai < bi) better = true;
  }
  return better;
}

bool ParetoArchive::Offer(ParetoPoint p) {
  for (double& v : p.f) v = Clean(v);
  for (const ParetoPoint& q : points_) {
    if (q.f == p.f || Dominates(q.f, p.f)) return false;
  }
  std::erase_if(points_, [&](const ParetoPoint& q) { return Dominates(p.f, q.f); });
  points_.push_back(std::move(p));
  return true;
}

std::vector<ParetoPoint> NonDominated(const std::vector<ParetoPoint>& points) {
  ParetoArchive archive;
  for (const ParetoPoint& p : points) archive.Offer(p);
  return archive.points();
}

double Hypervolume(const std::vector<Vector>& objectives, const Vector& reference) {
  std::vector<Vector> inside;
  for (const Vector& f : objectives) {
    if (f.size() != reference.size()) {
      throw std::invalid_argument("hypervolume: a point has " + std::to_string(f.size()) +
                                  " objectives, the reference point " +
                                  std::to_string(reference.size()));
    }
    bool dominates = true;
    for (size_t i = 0; i < f.size(); ++i) dominates = dominates && Clean(f[i]) < reference[i];
    if (dominates) inside.push_back(f);
  }
  if (inside.empty()) return 0;
  pagmo::hypervolume hv(inside, false);
  return hv.compute(reference);
}

}  // namespace walkopt
