#include "survplan/baselines/dubins_solvers.hpp"

#include <chrono>
#include <string>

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
          {"max_passes", "200", "the most passes over the waypoints"},
          {"scan", std::to_string(kLioScan),
           "headings and disk angles tried evenly around the circle before the first pass's climbs (0: none)"}};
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
  const int max_passes = params.integer("max_passes"), scan = params.integer("scan");
  if (!(heading_step > 0.0 && position_step > 0.0 && min_step > 0.0 && max_passes >= 0 && scan >= 0)) {
    throw InputError("lio: steps must be positive, max_passes and scan non-negative");
  }
  int passes = 0;
  const DubinsTour best = lio_tour(problem, g, {heading_step, position_step, min_step, max_passes, scan}, &passes);
  return dubins_result(problem, g, best, name(), params.json(), options.seed, cpu_start, wall_start, passes);
}

}  // namespace survplan
