#pragma once
// What the searches over partial visiting orders share (the length's, cetsp_bound.cpp, and the flight time's,
// flight_time_bound.cpp): the balls a tour must meet, the root, and the ball to insert next.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/model/kept_balls.hpp"

namespace survplan::detail {

// The balls of a search, index 0 the depot, `row` mapping each back to the instance: kept_balls
// (model/kept_balls.hpp), which also counts the locations left out.
using Balls = CetspBalls;

// The root of a search over partial orders: the depot, the ball farthest from it, and (where its out-and-back
// polygon misses a ball) the ball farthest from that polygon. Fixing the root's orientation counts every cyclic order
// once, not with its reverse; a trajectory reversed in time is within the same limits, so that holds for time too.
std::vector<std::uint32_t> search_root(const Balls& balls);

// The ball off `order` farthest from the closed polygon `points` (its distance less its radius, which is negative
// for a ball the polygon crosses), and that distance; balls.ball.size() when every ball is in the order.
std::pair<std::uint32_t, double> farthest_ball(const Balls& balls, const std::vector<std::uint32_t>& order,
                                               const std::vector<Vec3>& points);

}  // namespace survplan::detail
