#include "survplan/bounds/tte_bound.hpp"

#include <algorithm>
#include <cmath>

namespace survplan {

double rest_to_rest_time(double d, double v, double a) {
  if (!(d > 0.0)) return 0.0;
  return d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);
}

TteBound tte_lower_bound(const Problem& problem, double horizontal_length_lb) {
  const VehicleLimits& l = problem.limits;
  TteBound b;
  b.horizontal_s = rest_to_rest_time(horizontal_length_lb, l.v_horiz, l.a_horiz);
  // Heights: the tour must climb to at least `top` (the lowest point of the highest ball) and come down to at
  // most `bottom`. At the highest and the lowest point of the flight the vertical speed is 0, which splits the
  // tour into rest-to-rest vertical moves: start -> top -> bottom -> start (or the mirror).
  const auto& locations = problem.instance.locations;
  const double z0 = locations[0].position.z(), r0 = problem.radius(0);
  double top = z0 - r0, bottom = z0 + r0;
  for (std::size_t i = 0; i < locations.size(); ++i) {
    top = std::max(top, locations[i].position.z() - problem.radius(i));
    bottom = std::min(bottom, locations[i].position.z() + problem.radius(i));
  }
  const auto t = [&](double d) { return rest_to_rest_time(d, l.v_vert, l.a_vert); };
  if (r0 == 0.0) {
    b.vertical_s = t(top - z0) + t(top - bottom) + t(z0 - bottom);
  } else {
    // The start may be anywhere in the depot's ball; rest_to_rest_time is subadditive, so the two legs through
    // the start take at least one move from top to bottom.
    b.vertical_s = 2.0 * t(top - bottom);
  }
  b.tte_s = std::max(b.horizontal_s, b.vertical_s);
  return b;
}

}  // namespace survplan
