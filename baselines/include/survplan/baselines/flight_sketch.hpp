#pragma once
// An order's flight sketch: a polygon with one vertex in each ball of the order, its vertices the waypoints,
// smoothed into the Catmull-Rom chain through them. Order-search screens orders by the sketch through the order's
// shortest polygon (shortest_ordered_tour) and refine starts from it; a team estimates a vehicle's share by the
// sketch through a cheaper polygon of its own.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "survplan/model/instance.hpp"
#include "survplan/model/path.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

struct FlightSketch {
  std::vector<Vec3> waypoints;  ///< one per row of the order, inside its ball
  Path path;                    ///< the closed Catmull-Rom chain through the waypoints
};

/// The sketch through `polygon`, one vertex per row of `order` (instance rows, the depot first), each moved into
/// its ball where it lies outside; none when the polygon is a point (every ball holds the depot): nothing to fly.
std::optional<FlightSketch> flight_sketch(const Problem& problem, const std::vector<std::size_t>& order,
                                          std::vector<Vec3> polygon);
/// The sketch through the shortest polygon that meets the balls of `order` in that order.
std::optional<FlightSketch> flight_sketch(const Problem& problem, const std::vector<std::size_t>& order);
/// That sketch as `solver`'s solution of the problem (its limits and delta), untimed: a start for refine.
std::optional<Solution> sketch_solution(const Problem& problem, const std::vector<std::size_t>& order,
                                        const std::string& solver);

}  // namespace survplan
