#pragma once
// The balls a close-enough tour must meet, and the reduction the length bounds' validity rests on (docs/bounds.md,
// section 4): a tour that meets a ball meets every ball that contains it, so those are left out. Used by the
// heuristic (baselines/cetsp_search) and by both bounds (bounds/cetsp_bound, bounds/flight_time_bound); apart from
// both, so that it can be audited alone.
#include <cstddef>
#include <vector>

#include "survplan/model/instance.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

struct Ball {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
};

/// The balls a close-enough tour must meet, index 0 the depot; `row` maps each back to the instance.
struct CetspBalls {
  std::vector<Ball> ball;
  std::vector<std::size_t> row;
  std::size_t implied = 0;  ///< balls left out: each contains a kept one
};

/// Every location's ball (problem.radius), less each ball that contains another: ball i is left out when some
/// ball k lies inside it, |c_i - c_k| + r_k <= r_i (1 - 1e-12), a margin for rounding; of two equal balls the lower
/// row stays. The same balls as looking at every pair, found through a grid of the centres in O(n) for spread
/// locations (issue #35, finding 7: the pairs were 10^10 at 10^5 locations).
CetspBalls kept_balls(const Problem& problem);

}  // namespace survplan
