#include "survplan/baselines/som_dubins.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "survplan/baselines/dubins_tour.hpp"
#include "survplan/core/error.hpp"

namespace survplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct RingNode {
  Vec3 position;
  int location = -1;  // the location it won this epoch
  Vec3 target = Vec3::Zero();
};

}  // namespace

std::vector<ParameterSpec> SomDubins::parameters() const {
  return {{"rho", "5", "turning radius of the Dubins vehicle [m]"},
          {"epochs", "100", "the most learning epochs"},
          {"mu", "0.5", "learning rate"},
          {"alpha", "0.1", "gain decrease per epoch"},
          {"gain_per_location", "12.41", "initial gain sigma = gain_per_location * n + gain_offset"},
          {"gain_offset", "0.6", "see gain_per_location"},
          {"target_ratio", "0.9", "the adaptation target lies at target_ratio * delta from the location"}};
}

// The growing SOM for the TSP with neighbourhoods: the winner of a location is a new neuron at the closest point of
// the ring's polyline; the ring adapts towards the point of the location's ball on the way (eqs. 10 and 11 of the
// Bezier paper, the same schedule); non-winners are removed after each epoch. The winners, moved into their balls,
// are the waypoints in ring order; headings and points then follow LIO's local optimisation of the Dubins tour.
SolverResult SomDubins::solve(const Problem& problem, const SolverOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  problem.validate();
  const Parameters params(name(), parameters(), options.params);
  const DubinsGeometry g(rho_parameter(params));
  const int epochs = params.integer("epochs");
  const double mu = params.number("mu"), alpha = params.number("alpha"), ratio = params.number("target_ratio");
  if (epochs < 1 || !(mu > 0.0 && mu <= 1.0) || !(alpha >= 0.0 && alpha < 1.0) || !(ratio > 0.0 && ratio <= 1.0)) {
    throw InputError("som-dubins: epochs >= 1, mu in (0, 1], alpha in [0, 1), target_ratio in (0, 1]");
  }
  const auto& locs = problem.instance.locations;
  const std::size_t n = locs.size();
  std::mt19937_64 rng(options.seed);
  double mean = 0.0;
  for (const auto& l : locs) mean += (l.position - problem.instance.depot()).norm();
  mean /= static_cast<double>(n);
  std::vector<RingNode> ring;
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const double a = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(2 * n);
    ring.push_back({problem.instance.depot() + std::max(1e-3, 0.25 * mean) * Vec3(std::cos(a), std::sin(a), 0.0)});
  }
  double sigma = params.number("gain_per_location") * static_cast<double>(n) + params.number("gain_offset");
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  int epoch = 0;
  for (epoch = 1; epoch <= epochs; ++epoch) {
    for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[static_cast<std::size_t>(rng() % i)]);
    for (auto& nu : ring) nu.location = -1;
    for (const std::size_t loc : order) {
      const Vec3& s = locs[loc].position;
      const std::size_t m = ring.size();
      std::size_t best_k = 0;
      double best_u = 0.0, best_d = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < m; ++k) {
        const Vec3& a = ring[k].position;
        const Vec3 d = ring[(k + 1) % m].position - a;
        const double len2 = d.squaredNorm();
        const double u = len2 > 0.0 ? std::clamp((s - a).dot(d) / len2, 0.0, 1.0) : 0.0;
        const double dist = (a + u * d - s).norm();
        if (dist < best_d) best_d = dist, best_k = k, best_u = u;
      }
      std::size_t w;
      if (best_u <= 1e-9 && ring[best_k].location < 0) {
        w = best_k;
      } else if (best_u >= 1.0 - 1e-9 && ring[(best_k + 1) % m].location < 0) {
        w = (best_k + 1) % m;
      } else {
        const Vec3 p = ring[best_k].position + best_u * (ring[(best_k + 1) % m].position - ring[best_k].position);
        ring.insert(ring.begin() + static_cast<std::ptrdiff_t>(best_k) + 1, RingNode{p});
        w = best_k + 1;
      }
      const Vec3 p = ring[w].position;
      const double r = problem.radius(loc), d = (p - s).norm();
      ring[w].location = static_cast<int>(loc);
      ring[w].target = d <= r ? p : (r > 0.0 ? Vec3(s + ratio * r * (p - s) / d) : s);
      if (d <= r) continue;
      const std::size_t size = ring.size();
      for (std::size_t j = 0; j < size; ++j) {
        const std::size_t diff = j > w ? j - w : w - j;
        const double dist = static_cast<double>(std::min(diff, size - diff));
        if (dist >= 0.2 * static_cast<double>(size)) continue;
        ring[j].position += mu * std::exp(-dist * dist / (sigma * sigma)) * (ring[w].target - ring[j].position);
      }
    }
    std::erase_if(ring, [](const RingNode& nu) { return nu.location < 0; });
    sigma *= 1.0 - alpha;
    bool close = true;
    for (const auto& nu : ring) {
      const auto loc = static_cast<std::size_t>(nu.location);
      close = close && ((nu.position - nu.target).norm() < 1e-3 ||
                        (nu.position - locs[loc].position).norm() <= problem.radius(loc));
    }
    if (close) break;
  }
  // Waypoints: the winners moved into their balls, in ring order from the depot's winner.
  const std::size_t depot = static_cast<std::size_t>(
      std::find_if(ring.begin(), ring.end(), [](const RingNode& nu) { return nu.location == 0; }) - ring.begin());
  std::vector<std::size_t> visit;
  std::vector<Vec3> points;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const RingNode& nu = ring[(depot + k) % ring.size()];
    const auto loc = static_cast<std::size_t>(nu.location);
    const Vec3& s = locs[loc].position;
    visit.push_back(loc);
    // Inside its ball a winner keeps its place but flies at the location's altitude.
    points.push_back((nu.position - s).norm() > problem.inner_radius(loc)
                         ? problem.into_neighbourhood(loc, nu.position)
                         : Vec3(nu.position.x(), nu.position.y(), s.z()));
  }
  // Headings as AA sets them on this order, then LIO's local optimisation of headings and points.
  DubinsTour tour = alternating_tour(visit, points);
  local_optimise(problem, g, tour, {});
  return dubins_result(problem, g, tour, name(), params.json(), options.seed, cpu_start, wall_start, epoch);
}

}  // namespace survplan
