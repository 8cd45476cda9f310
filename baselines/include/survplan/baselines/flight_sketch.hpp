#pragma once
// An order's flight sketch: the shortest polygon that meets the balls in that order (shortest_ordered_tour), its
// vertices the waypoints, smoothed into the Catmull-Rom chain through them. Order-search screens orders by its
// time and refine starts from it; a team estimates a vehicle's share by it.
#include <cstddef>
#include <optional>
#include <vector>

#include "survplan/model/instance.hpp"
#include "survplan/model/path.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

struct FlightSketch {
  std::vector<Vec3> waypoints;  ///< one per row of the order, inside its ball
  Path path;                    ///< the closed Catmull-Rom chain through the waypoints
};

/// The sketch of `order` (instance rows, the depot first); none when its polygon is a point (every ball holds the
/// depot), where there is nothing to fly.
std::optional<FlightSketch> flight_sketch(const Problem& problem, const std::vector<std::size_t>& order);

}  // namespace survplan
