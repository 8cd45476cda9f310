#include "survplan/baselines/som_dubins.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "survplan/baselines/dubins_tour.hpp"
#include "survplan/system/error.hpp"

namespace survplan {
namespace {

constexpr double kPi = std::numbers::pi;

struct RingNode {
  Vec3 position;
  int location = -1;  // the location it won this epoch
  Vec3 target = Vec3::Zero();
};


// One location presented to the ring: its winner is a new neuron at the closest point of the ring's polyline (or a
// free endpoint there), whose target is the point of the location's ball towards it; unless the winner is inside the
// ball already, its neighbours within a fifth of the ring move towards the target (eqs. 10 and 11).
void present(std::vector<RingNode>& ring, std::size_t loc, const Vec3& s, double r, double ratio, double mu,
             double sigma) {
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
  const double d = (p - s).norm();
  ring[w].location = static_cast<int>(loc);
  ring[w].target = d <= r ? p : (r > 0.0 ? Vec3(s + ratio * r * (p - s) / d) : s);
  if (d <= r) return;
  const std::size_t size = ring.size();
  for (std::size_t j = 0; j < size; ++j) {
    const std::size_t diff = j > w ? j - w : w - j;
    const double dist = static_cast<double>(std::min(diff, size - diff));
    if (dist >= 0.2 * static_cast<double>(size)) continue;
    ring[j].position += mu * std::exp(-dist * dist / (sigma * sigma)) * (ring[w].target - ring[j].position);
  }
}

}  // namespace

std::vector<ParameterSpec> SomDubins::parameters() const {
  using P = ParameterSpec;
  return {rho_spec(),
          P::integer("epochs", 100, 1, 100000, "the most learning epochs"),
          P::real("mu", 0.5, 0.0, 1.0, "learning rate", true),
          P::real("alpha", 0.1, 0.0, 0.99, "gain decrease per epoch"),
          P::real("gain_per_location", 12.41, 0.0, 1e6, "initial gain sigma = gain_per_location * n + gain_offset"),
          P::real("gain_offset", 0.6, -1e6, 1e6, "see gain_per_location; the initial gain must be positive"),
          P::real("target_ratio", 0.9, 0.0, 1.0, "the adaptation target lies at target_ratio * delta from the location", true)};
}

void SomDubins::check(const Parameters& p) const {
  if (!(p.real("gain_per_location") * 2.0 + p.real("gain_offset") > 0.0))
    throw InputError("som-dubins: the initial gain gain_per_location * n + gain_offset must be positive");
}

// The growing SOM for the TSP with neighbourhoods: the winner of a location is a new neuron at the closest point of
// the ring's polyline; the ring adapts towards the point of the location's ball on the way (eqs. 10 and 11 of the
// Bezier paper, the same schedule); non-winners are removed after each epoch. The winners, moved into their balls,
// are the waypoints in ring order; headings and points then follow LIO's local optimisation of the Dubins tour.
// At the deadline: the ring of the last complete epoch; none before the first ends.
Plan SomDubins::plan(const PlanContext& c) const {
  const Problem& problem = c.problem;
  const Parameters& params = c.params;
  const DubinsGeometry g(params.real("rho"));
  const int epochs = static_cast<int>(params.integer("epochs"));
  const double mu = params.real("mu"), alpha = params.real("alpha"), ratio = params.real("target_ratio");
  const auto& locs = problem.instance.locations;
  const std::size_t n = locs.size();
  std::mt19937_64 rng(c.seed);
  double mean = 0.0;
  for (const auto& l : locs) mean += (l.position - problem.instance.depot()).norm();
  mean /= static_cast<double>(n);
  std::vector<RingNode> ring;
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const double a = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(2 * n);
    ring.push_back({problem.instance.depot() + std::max(1e-3, 0.25 * mean) * Vec3(std::cos(a), std::sin(a), 0.0)});
  }
  double sigma = params.real("gain_per_location") * static_cast<double>(n) + params.real("gain_offset");
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  int epoch = 0, complete = 0;
  bool timed_out = false;
  std::vector<RingNode> last;  // the ring after the last complete epoch
  for (epoch = 1; epoch <= epochs; ++epoch) {
    for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[static_cast<std::size_t>(rng() % i)]);
    for (auto& nu : ring) nu.location = -1;
    for (const std::size_t loc : order) {
      if (c.deadline.expired()) break;
      present(ring, loc, locs[loc].position, problem.radius(loc), ratio, mu, sigma);
    }
    if (c.deadline.expired()) {
      timed_out = true;
      break;
    }
    std::erase_if(ring, [](const RingNode& nu) { return nu.location < 0; });
    last = ring;
    complete = epoch;
    sigma *= 1.0 - alpha;
    bool close = true;
    for (const auto& nu : ring) {
      const auto loc = static_cast<std::size_t>(nu.location);
      close = close && ((nu.position - nu.target).norm() < 1e-3 ||
                        (nu.position - locs[loc].position).norm() <= problem.radius(loc));
    }
    if (close) break;
  }
  if (last.empty()) {
    Plan none;
    none.timed_out = true;
    return none;
  }
  ring = std::move(last);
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
  local_optimise(problem, g, tour, {}, c.deadline);
  Plan plan = dubins_plan(g, tour, complete);
  plan.timed_out = timed_out || c.deadline.expired();
  return plan;
}

}  // namespace survplan
