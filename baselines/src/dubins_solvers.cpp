#include "survplan/baselines/dubins_solvers.hpp"

#include <chrono>
#include <cmath>

#include "survplan/baselines/dubins_tour.hpp"
#include "survplan/baselines/etsp.hpp"
#include "survplan/core/error.hpp"
#include "survplan/core/verification.hpp"

namespace survplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The exact ETSP order of the locations by horizontal distance, depot first.
std::vector<std::size_t> etsp_order(const Problem& problem) {
  std::vector<Vec3> flat;
  for (const auto& l : problem.instance.locations) flat.emplace_back(l.position.x(), l.position.y(), 0.0);
  return solve_tsp(euclidean_distances(flat)).order;
}

double heading_to(const Vec3& a, const Vec3& b) { return std::atan2(b.y() - a.y(), b.x() - a.x()); }

// AA (Savla, Frazzoli, Bullo): along the order, every other edge is flown straight, with both of its headings
// along it; the edges between are Dubins paths. With an odd count the closing edge is a Dubins path too, its
// start heading towards the depot.
DubinsTour alternating_tour(const Problem& problem, const std::vector<std::size_t>& order,
                            const std::vector<Vec3>& w) {
  const std::size_t n = order.size();
  DubinsTour t{order, std::vector<Pose2>(n), {}};
  for (std::size_t k = 0; k < n; ++k) t.altitude.push_back(w[k].z()), t.poses[k] = {w[k].x(), w[k].y(), 0.0};
  for (std::size_t k = 0; k + 1 < n || (k + 1 == n && n % 2 == 0); k += 2) {
    const double h = heading_to(w[k], w[(k + 1) % n]);
    t.poses[k].heading = h, t.poses[(k + 1) % n].heading = h;
  }
  if (n % 2 == 1) t.poses[n - 1].heading = heading_to(w[n - 1], w[0]);
  (void)problem;
  return t;
}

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
  const DubinsTour tour = alternating_tour(problem, order, shorten_in_neighbourhoods(problem, order));
  return finish(problem, g, tour, name(), params, options, cpu_start, wall_start, 1);
}

std::vector<ParameterSpec> LocalIterativeOptimization::parameters() const {
  return {{"rho", "5", "turning radius of the Dubins vehicle [m]"},
          {"heading_step", "0.5", "first step of a heading [rad]; doubles after a success, halves after a failure"},
          {"position_step", "0.5", "first step of a waypoint's angle on its disk [rad], likewise adaptive"},
          {"min_step", "1e-3", "a variable is done when its step falls below this (rad, or share of the radius)"},
          {"max_passes", "200", "the most passes over the waypoints"}};
}

// LIO (Vana, Faigl, IROS 2015), from the AA tour: hill climbing of every waypoint's heading and, in a
// neighbourhood, of its place on the disk's boundary (angle) and distance from the centre (share of the radius),
// one variable at a time with adaptive steps, each move judged by the two Dubins paths it touches; passes until
// one shortens the tour by less than 1e-9 of its length.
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
  DubinsTour tour = alternating_tour(problem, order, shorten_in_neighbourhoods(problem, order));
  const std::size_t n = tour.poses.size();
  // Polar place of each waypoint in its disk: angle and share of the radius.
  std::vector<double> angle(n, 0.0), share(n, 0.0), radius(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& c = problem.instance.locations[order[k]].position;
    radius[k] = problem.radius(order[k]) * (1.0 - 1e-9);
    const double dx = tour.poses[k].x - c.x(), dy = tour.poses[k].y - c.y();
    angle[k] = std::atan2(dy, dx);
    share[k] = radius[k] > 0.0 ? std::min(1.0, std::hypot(dx, dy) / radius[k]) : 0.0;
  }
  auto place = [&](std::size_t k) {
    const Vec3& c = problem.instance.locations[order[k]].position;
    tour.poses[k].x = c.x() + share[k] * radius[k] * std::cos(angle[k]);
    tour.poses[k].y = c.y() + share[k] * radius[k] * std::sin(angle[k]);
  };
  auto local = [&](std::size_t k) {
    return g.length(tour.poses[(k + n - 1) % n], tour.poses[k]) + g.length(tour.poses[k], tour.poses[(k + 1) % n]);
  };
  auto climb = [&](std::size_t k, double& value, double step, double lo, double hi, bool wraps) {
    double best = local(k), gain = 0.0;
    while (step >= min_step) {
      bool moved = false;
      for (const double dir : {1.0, -1.0}) {
        const double old = value;
        value = wraps ? std::remainder(old + dir * step, 2.0 * kPi) : std::clamp(old + dir * step, lo, hi);
        place(k);
        const double c = local(k);
        if (c < best - 1e-12) {
          gain += best - c, best = c, moved = true;
          break;
        }
        value = old;
        place(k);
      }
      step = moved ? std::min(step * 2.0, kPi) : step * 0.5;
    }
    return gain;
  };
  double length = tour_length(g, tour);
  int passes = 0;
  for (; passes < max_passes; ++passes) {
    double gain = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      gain += climb(k, tour.poses[k].heading, heading_step, 0.0, 0.0, true);
      if (radius[k] > 0.0) {
        gain += climb(k, angle[k], position_step, 0.0, 0.0, true);
        gain += climb(k, share[k], 0.25, 0.0, 1.0, false);
      }
    }
    length -= gain;
    if (gain < 1e-9 * length) break;
  }
  return finish(problem, g, tour, name(), params, options, cpu_start, wall_start, passes + 1);
}

}  // namespace survplan
