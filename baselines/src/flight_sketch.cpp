#include "survplan/baselines/flight_sketch.hpp"

#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/model/smooth_chain.hpp"

namespace survplan {

std::optional<FlightSketch> flight_sketch(const Problem& problem, const std::vector<std::size_t>& order) {
  std::vector<Ball> balls;
  for (const auto row : order) balls.push_back({problem.instance.locations[row].position, problem.radius(row)});
  const OrderedTour t = shortest_ordered_tour(balls);
  if (t.length <= 1e-9) return std::nullopt;
  FlightSketch s;
  s.waypoints = t.points;
  for (std::size_t k = 0; k < order.size(); ++k) s.waypoints[k] = problem.into_neighbourhood(order[k], s.waypoints[k]);
  s.path = catmull_rom_tour(s.waypoints);
  return s;
}

}  // namespace survplan
