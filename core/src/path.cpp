#include "survplan/core/path.hpp"

#include <limits>

namespace survplan {

double Path::length() const {
  double sum = 0.0;
  for (const auto& s : segments) sum += survplan::length(s);
  return sum;
}

PathPoint Path::closest_point(const Vec3& q) const {
  PathPoint best;
  best.closest.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (const auto* c = std::get_if<CubicBezier>(&segments[i])) {
      if (distance_lower_bound(*c, q) >= best.closest.distance) continue;
    }
    const ClosestPoint cp = survplan::closest_point(segments[i], q);
    if (cp.distance < best.closest.distance) best = {i, cp};
  }
  return best;
}

}  // namespace survplan
