#include "survplan/baselines/dubins_solvers.hpp"

#include <chrono>

#include "survplan/baselines/dubins_tour.hpp"
#include "survplan/core/error.hpp"

namespace survplan {

std::vector<ParameterSpec> AlternatingAlgorithm::parameters() const {
  return {{"rho", "5", "turning radius of the Dubins vehicle [m]"}};
}

SolverResult AlternatingAlgorithm::solve(const Problem& problem, const SolverOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  problem.validate();
  const Parameters params(name(), parameters(), options.params);
  const DubinsGeometry g(rho_parameter(params));
  const auto order = etsp_order(problem);
  const DubinsTour tour = alternating_tour(order, shorten_in_neighbourhoods(problem, order));
  return dubins_result(problem, g, tour, name(), params.json(), options.seed, cpu_start, wall_start, 1);
}

std::vector<ParameterSpec> LocalIterativeOptimization::parameters() const {
  return {{"rho", "5", "turning radius of the Dubins vehicle [m]"},
          {"heading_step", "0.5", "first step of a heading [rad]; doubles after a success, halves after a failure"},
          {"position_step", "0.5", "first step of a waypoint's angle on its disk [rad], likewise adaptive"},
          {"min_step", "1e-3", "a variable is done when its step falls below this (rad, or share of the radius)"},
          {"max_passes", "200", "the most passes over the waypoints"}};
}

// LIO (Vana, Faigl, IROS 2015) from the AA tour: local_optimise (dubins_tour.hpp).
SolverResult LocalIterativeOptimization::solve(const Problem& problem, const SolverOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  problem.validate();
  const Parameters params(name(), parameters(), options.params);
  const DubinsGeometry g(rho_parameter(params));
  const double heading_step = params.number("heading_step"), position_step = params.number("position_step");
  const double min_step = params.number("min_step");
  const int max_passes = params.integer("max_passes");
  if (!(heading_step > 0.0 && position_step > 0.0 && min_step > 0.0 && max_passes >= 0)) {
    throw InputError("lio: steps must be positive and max_passes non-negative");
  }
  const auto order = etsp_order(problem);
  DubinsTour tour = alternating_tour(order, shorten_in_neighbourhoods(problem, order));
  const int passes = local_optimise(problem, g, tour, {heading_step, position_step, min_step, max_passes});
  return dubins_result(problem, g, tour, name(), params.json(), options.seed, cpu_start, wall_start, passes);
}

}  // namespace survplan
