#pragma once
// What the searches over partial visiting orders share (the length's, cetsp_bound.cpp, and the flight time's,
// flight_time_bound.cpp): the balls a tour must meet, the root, and the ball to insert next.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/core/instance.hpp"

namespace survplan::detail {

// The balls of a search, index 0 the depot; `row` maps each back to the instance.
struct Balls {
  std::vector<Ball> ball;
  std::vector<std::size_t> row;
};

// Keeps the depot and the locations no other ball implies: a tour meeting ball i meets every ball that contains
// it, and one from a depot of radius 0 meets every ball around the depot. `implied` counts the others.
inline Balls kept_balls(const Problem& problem, std::size_t& implied) {
  const auto& locations = problem.instance.locations;
  std::vector<Ball> all;
  for (std::size_t i = 0; i < locations.size(); ++i) all.push_back(Ball{locations[i].position, problem.radius(i)});
  Balls kept;
  kept.ball.push_back(all[0]), kept.row.push_back(0);
  implied = 0;
  for (std::size_t j = 1; j < all.size(); ++j) {
    bool is_implied = false;
    for (std::size_t i = 0; i < all.size() && !is_implied; ++i) {
      if (i == j) continue;
      // Ball i inside ball j (with a margin for rounding); of two equal balls the lower row stays.
      const double d = (all[i].centre - all[j].centre).norm();
      const bool equal = d == 0.0 && all[i].radius == all[j].radius;
      is_implied = equal ? i < j : d + all[i].radius <= all[j].radius * (1.0 - 1e-12);
    }
    if (is_implied) ++implied;
    else kept.ball.push_back(all[j]), kept.row.push_back(j);
  }
  return kept;
}

// The root of a search over partial orders: the depot, the ball farthest from it, and (where its out-and-back
// polygon misses a ball) the ball farthest from that polygon. Fixing the root's orientation counts every cyclic order
// once, not with its reverse; a trajectory reversed in time is within the same limits, so that holds for time too.
std::vector<std::uint32_t> search_root(const Balls& balls);

// The ball off `order` farthest from the closed polygon `points` (its distance less its radius, which is negative
// for a ball the polygon crosses), and that distance; balls.ball.size() when every ball is in the order.
std::pair<std::uint32_t, double> farthest_ball(const Balls& balls, const std::vector<std::uint32_t>& order,
                                               const std::vector<Vec3>& points);

}  // namespace survplan::detail
