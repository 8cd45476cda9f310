#include "survplan/baselines/dubins_solvers.hpp"

#include <chrono>
#include <cmath>

#include "survplan/baselines/dubins_tour.hpp"
#include "survplan/baselines/etsp.hpp"
#include "survplan/core/error.hpp"
#include "survplan/core/verification.hpp"

namespace survplan {
namespace {


double rho_of(const Parameters& p) {
  const double rho = p.number("rho");
  if (!(rho > 0.0)) throw InputError("parameter rho (turning radius) must be positive");
  return rho;
}

SolverResult finish(const Problem& problem, const DubinsGeometry& g, const DubinsTour& tour, const std::string& name,
                    const Parameters& params, const SolverOptions& options, double cpu_start,
                    std::chrono::steady_clock::time_point wall_start, int iterations) {
  SolverResult r;
  r.solution = dubins_solution(problem, g, tour, name, params.json(), options.seed);
  r.stats.epochs = iterations;
  r.stats.cpu_s = thread_cpu_seconds() - cpu_start;
  r.stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.solution.cpu_time_s = r.stats.cpu_s;
  const VerificationReport report = verify(problem, r.solution);
  r.stats.feasible = report.ok();
  if (!report.ok()) r.stats.message = report.violations.front();
  return r;
}

}  // namespace

std::vector<ParameterSpec> AlternatingAlgorithm::parameters() const {
  return {{"rho", "5", "turning radius of the Dubins vehicle [m]"}};
}

SolverResult AlternatingAlgorithm::solve(const Problem& problem, const SolverOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  problem.validate();
  const Parameters params(name(), parameters(), options.params);
  const DubinsGeometry g(rho_of(params));
  const auto order = etsp_order(problem);
  const DubinsTour tour = alternating_tour(order, shorten_in_neighbourhoods(problem, order));
  return finish(problem, g, tour, name(), params, options, cpu_start, wall_start, 1);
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
  const DubinsGeometry g(rho_of(params));
  const double heading_step = params.number("heading_step"), position_step = params.number("position_step");
  const double min_step = params.number("min_step");
  const int max_passes = params.integer("max_passes");
  if (!(heading_step > 0.0 && position_step > 0.0 && min_step > 0.0 && max_passes >= 0)) {
    throw InputError("lio: steps must be positive and max_passes non-negative");
  }
  const auto order = etsp_order(problem);
  DubinsTour tour = alternating_tour(order, shorten_in_neighbourhoods(problem, order));
  const int passes = local_optimise(problem, g, tour, {heading_step, position_step, min_step, max_passes});
  return finish(problem, g, tour, name(), params, options, cpu_start, wall_start, passes);
}

}  // namespace survplan
