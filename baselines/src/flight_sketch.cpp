#include "survplan/baselines/flight_sketch.hpp"

#include <fmt/format.h>

#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/model/smooth_chain.hpp"
#include "survplan/system/error.hpp"

namespace survplan {

std::optional<FlightSketch> flight_sketch(const Problem& problem, const std::vector<std::size_t>& order,
                                          std::vector<Vec3> polygon) {
  if (polygon.size() != order.size())
    throw InputError(fmt::format("a flight sketch of {} rows through {} points", order.size(), polygon.size()));
  for (std::size_t k = 0; k < order.size(); ++k) polygon[k] = problem.into_neighbourhood(order[k], polygon[k]);
  if (closed_polygon_length(polygon) <= 1e-9) return std::nullopt;
  FlightSketch s;
  s.path = catmull_rom_tour(polygon);
  s.waypoints = std::move(polygon);
  return s;
}

std::optional<FlightSketch> flight_sketch(const Problem& problem, const std::vector<std::size_t>& order) {
  std::vector<Ball> balls;
  for (const auto row : order) balls.push_back({problem.instance.locations[row].position, problem.radius(row)});
  return flight_sketch(problem, order, shortest_ordered_tour(balls).points);
}

std::optional<Solution> sketch_solution(const Problem& problem, const std::vector<std::size_t>& order,
                                        const std::string& solver) {
  auto sketch = flight_sketch(problem, order);
  if (!sketch) return std::nullopt;
  Solution s;
  s.solver = solver;
  s.limits = problem.limits;
  s.delta = problem.delta;
  s.sequence = order;
  s.waypoints = std::move(sketch->waypoints);
  s.path = std::move(sketch->path);
  return s;
}

}  // namespace survplan
