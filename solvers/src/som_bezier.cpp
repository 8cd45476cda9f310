// SOM-Bézier (paper Sec. III): a growing ring of neurons connected by cubic Bézier curves, adapted towards the
// sensing neighbourhoods, regenerated and locally optimised for travel time after every epoch.
#include "survplan/solvers/som_bezier.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>

#include <fmt/format.h>

#include "survplan/core/error.hpp"
#include "survplan/core/velocity_profile.hpp"
#include "survplan/core/verification.hpp"

namespace survplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Settings {
  int epochs, ring_factor, samples, lio_samples, lio_refinement, lio_passes, lio_window, lio_max_steps;
  double mu, alpha, gain_per_location, gain_offset, ring_radius, target_ratio, angle_step, tangent_min,
      tangent_max, length_step, convergence, lio_growth;
  bool final_polish;
};

Settings read_settings(const Parameters& p, const VehicleLimits& limits) {
  Settings s{};
  s.epochs = p.integer("epochs");
  s.ring_factor = p.integer("ring_factor");
  s.samples = p.integer("samples");
  s.lio_samples = p.integer("lio_samples");
  s.lio_refinement = p.integer("lio_refinement");
  s.lio_passes = p.integer("lio_passes");
  s.lio_window = p.integer("lio_window");
  s.lio_max_steps = p.integer("lio_max_steps");
  s.mu = p.number("mu");
  s.alpha = p.number("alpha");
  s.gain_per_location = p.number("gain_per_location");
  s.gain_offset = p.number("gain_offset");
  s.ring_radius = p.number("ring_radius");
  s.target_ratio = p.number("target_ratio");
  s.angle_step = p.number("angle_step") * kPi;
  s.tangent_min = p.number("tangent_min");
  s.tangent_max = p.number("tangent_max");
  if (s.tangent_max == 0.0) s.tangent_max = limits.v_horiz * limits.v_horiz / limits.a_horiz;
  s.length_step = p.number("length_step") * (s.tangent_max - s.tangent_min);
  s.convergence = p.number("convergence");
  s.lio_growth = p.number("lio_growth");
  s.final_polish = p.integer("final_polish") != 0;
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("som-bezier: " + what);
  };
  require(s.epochs >= 1, "epochs must be at least 1");
  require(s.ring_factor >= 1, "ring_factor must be at least 1");
  require(s.samples >= 2 && s.lio_samples >= 2, "samples and lio_samples must be at least 2");
  require(s.lio_refinement >= 1 && s.lio_refinement <= 4096, "lio_refinement must be in [1, 4096]");
  require(s.lio_passes >= 0 && s.lio_window >= 1 && s.lio_max_steps >= 0, "lio_passes, lio_window, lio_max_steps");
  require(s.mu > 0.0 && s.mu <= 1.0, "mu must be in (0, 1]");
  require(s.alpha >= 0.0 && s.alpha < 1.0, "alpha must be in [0, 1)");
  require(s.gain_per_location * 2.0 + s.gain_offset > 0.0, "the initial gain must be positive");
  require(s.ring_radius > 0.0, "ring_radius must be positive");
  require(s.lio_growth >= 1.0 && s.lio_growth <= 8.0, "lio_growth must be in [1, 8]");
  require(s.target_ratio > 0.0 && s.target_ratio <= 1.0, "target_ratio must be in (0, 1]");
  require(s.angle_step > 0.0 && s.length_step > 0.0, "angle_step and length_step must be positive");
  require(s.tangent_min > 0.0 && s.tangent_max > s.tangent_min, "need 0 < tangent_min < tangent_max");
  return s;
}

// A neuron of the ring with the location it won this epoch (-1: none) and its adaptation target s_p.
struct Node {
  Neuron neuron;
  int location = -1;
  Vec3 target = Vec3::Zero();
};

double heading_of(const Vec3& d) { return std::atan2(d.y(), d.x()); }
double climb_of(const Vec3& d) { return std::atan2(d.z(), std::hypot(d.x(), d.y())); }

// Local iterative optimisation (LIO) of theta, psi, l_a, l_b of every neuron: hill climbing of one variable at a
// time, each candidate scored by the travel time of the window of curves around the neuron.
class Lio {
public:
  Lio(const Settings& s, const VehicleLimits& limits, bool planar, std::int64_t& evaluations)
      : s_(s), planar_(planar), profiler_(limits, {s.lio_samples, s.lio_refinement}), evaluations_(evaluations) {}

  // Passes over the ring; stops early once `deadline` (if any) has passed.
  void run(std::vector<Node>& ring, std::size_t depot, int passes,
           std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt) {
    for (int pass = 0; pass < passes; ++pass) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        if (deadline && std::chrono::steady_clock::now() >= *deadline) return;
        optimise(ring, depot, i);
      }
    }
  }

private:
  // Travel time of the curves between neurons i - w and i + w; the vehicle is at rest at the depot, and the
  // window's other ends are left free (BoundarySpeeds::kFreeSpeed), as in the authors' code.
  double window_time(const std::vector<Node>& ring, std::size_t depot, std::size_t i) {
    const std::size_t m = ring.size();
    const std::size_t w = std::min<std::size_t>(static_cast<std::size_t>(s_.lio_window), std::max<std::size_t>(1, m / 2));
    const std::size_t first = (i + m * w - w) % m;
    constexpr double kFree = BoundarySpeeds::kFreeSpeed;
    double total = 0.0;
    curves_.clear();
    double entry = first == depot ? 0.0 : kFree;
    for (std::size_t k = 0; k < 2 * w; ++k) {
      const std::size_t a = (first + k) % m, b = (a + 1) % m;
      if (k > 0 && a == depot) {
        total += profiler_.travel_time(curves_, {entry, 0.0});
        ++evaluations_;
        curves_.clear();
        entry = 0.0;
      }
      curves_.push_back(curve_between(ring[a].neuron, ring[b].neuron));
    }
    const std::size_t last = (first + 2 * w) % m;
    total += profiler_.travel_time(curves_, {entry, last == depot ? 0.0 : kFree});
    ++evaluations_;
    return total;
  }

  // One hill-climbing round over the neuron's variables; true if any moved.
  bool optimise(std::vector<Node>& ring, std::size_t depot, std::size_t i) {
    Neuron& n = ring[i].neuron;
    double best = window_time(ring, depot, i);
    bool any = false;
    auto climb = [&](double& value, double step, double lo, double hi, bool wraps) {
      int steps = 0;
      for (const double direction : {1.0, -1.0}) {
        bool moved = false;
        double stride = step;  // grows by lio_growth after each success, back to `step` after a failure
        while (steps < s_.lio_max_steps) {
          const double old = value;
          double next = value + direction * stride;
          if (wraps) next = std::remainder(next, 2.0 * kPi);
          else next = std::clamp(next, lo, hi);
          if (next == old) break;
          value = next;
          const double t = window_time(ring, depot, i);
          if (t < best - 1e-12) {
            best = t, moved = any = true, ++steps;
            stride = std::min(stride * s_.lio_growth, step * 64.0);
          } else {
            value = old;
            if (stride == step) break;
            stride = step;
          }
        }
        if (moved) break;
      }
    };
    climb(n.theta, s_.angle_step, 0.0, 0.0, true);
    if (!planar_) climb(n.psi, s_.angle_step, -0.49 * kPi, 0.49 * kPi, false);
    climb(n.l_a, s_.length_step, s_.tangent_min, s_.tangent_max, false);
    climb(n.l_b, s_.length_step, s_.tangent_min, s_.tangent_max, false);
    return any;
  }

  const Settings& s_;
  bool planar_;
  VelocityProfiler profiler_;
  std::int64_t& evaluations_;
  std::vector<CubicBezier> curves_;
};

// The ring's Bézier chain from the depot's neuron round to it again.
Path chain_from(const std::vector<Node>& ring, std::size_t depot) {
  Path path;
  const std::size_t m = ring.size();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t a = (depot + k) % m;
    path.segments.emplace_back(curve_between(ring[a].neuron, ring[(a + 1) % m].neuron));
  }
  return path;
}

class Learner {
public:
  Learner(const Problem& problem, const Settings& settings, std::uint64_t seed, SolverStats& stats)
      : p_(problem),
        s_(settings),
        rng_(seed),
        planar_(problem.instance.planar()),
        stats_(stats),
        lio_(settings, problem.limits, planar_, stats.tte_evaluations),
        tour_profiler_(problem.limits, {settings.samples}) {}

  // Epochs until termination (paper Sec. III, steps 1-6); returns the best feasible ring seen, depot first.
  std::vector<Node> learn(std::optional<std::chrono::steady_clock::time_point> deadline) {
    init_ring();
    const std::size_t n = p_.instance.size();
    double sigma = s_.gain_per_location * static_cast<double>(n) + s_.gain_offset;
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    for (int epoch = 1; epoch <= s_.epochs; ++epoch) {
      shuffle(order);
      for (auto& node : ring_) node.location = -1;
      for (const std::size_t loc : order) present(loc, sigma);
      regenerate();
      lio_.run(ring_, depot_index(), s_.lio_passes, deadline);
      sigma *= 1.0 - s_.alpha;
      stats_.epochs = epoch;
      keep_if_best();
      if (converged()) break;
      if (deadline && std::chrono::steady_clock::now() >= *deadline) break;
    }
    return best_;
  }

  bool planar() const { return planar_; }

private:
  void shuffle(std::vector<std::size_t>& v) {
    for (std::size_t i = v.size(); i > 1; --i) {
      const std::size_t j = static_cast<std::size_t>(rng_() % i);
      std::swap(v[i - 1], v[j]);
    }
  }

  // Step 1: a circle of ring_factor * n neurons around the depot, tangents along it (the cubic approximation of
  // a circular arc: tangent length 4/3 tan(phi/4) r for an arc of angle phi).
  void init_ring() {
    const auto& locs = p_.instance.locations;
    const Vec3 depot = p_.instance.depot();
    double mean = 0.0;
    for (const auto& l : locs) mean += (l.position - depot).norm();
    mean /= static_cast<double>(locs.size());
    const double r = std::max(1e-3, s_.ring_radius * mean);
    const std::size_t m = static_cast<std::size_t>(s_.ring_factor) * locs.size();
    const double phi = 2.0 * kPi / static_cast<double>(m);
    const double l = 4.0 / 3.0 * std::tan(phi / 4.0) * r;
    ring_.clear();
    for (std::size_t k = 0; k < m; ++k) {
      const double a = phi * static_cast<double>(k);
      Node node;
      node.neuron = {depot + Vec3(r * std::cos(a), r * std::sin(a), 0.0), a + kPi / 2.0, 0.0, l, l};
      ring_.push_back(node);
    }
  }

  // Step 3a-b for one location: the winner is a new neuron at the closest point of the chain (Fig. 3), the ring
  // adapts towards s_p by eq. 10 with the neighbourhood of eq. 11.
  void present(std::size_t loc, double sigma) {
    const Vec3& s = p_.instance.locations[loc].position;
    const double radius = p_.radius(loc);
    const std::size_t m = ring_.size();
    std::size_t best_k = 0;
    ClosestPoint best;
    best.distance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < m; ++k) {
      const CubicBezier c = curve_between(ring_[k].neuron, ring_[(k + 1) % m].neuron);
      if (distance_lower_bound(c, s) >= best.distance) continue;
      const ClosestPoint cp = closest_point(c, s);
      if (cp.distance < best.distance) best = cp, best_k = k;
    }
    const std::size_t w = insert_winner(best_k, best.tau);
    const Vec3 p = ring_[w].neuron.position;
    const double d = (p - s).norm();
    Vec3 target = p;
    if (d > radius) target = radius > 0.0 ? s + s_.target_ratio * radius * (p - s) / d : s;
    ring_[w].location = static_cast<int>(loc);
    ring_[w].target = target;
    if (d <= radius) return;  // already inside the neighbourhood: no adaptation
    const std::size_t size = ring_.size();
    const double reach = 0.2 * static_cast<double>(size);
    for (std::size_t j = 0; j < size; ++j) {
      const std::size_t diff = j > w ? j - w : w - j;
      const double dist = static_cast<double>(std::min(diff, size - diff));
      if (dist >= reach) continue;
      const double f = std::exp(-dist * dist / (sigma * sigma));  // eq. 11
      Vec3& nu = ring_[j].neuron.position;
      nu += s_.mu * f * (target - nu);  // eq. 10
    }
  }

  // The winner neuron at parameter tau of curve k: an exact de Casteljau split, so the chain is unchanged; its
  // heading and climb follow the curve's tangent there. An endpoint neuron nobody has won yet is reused.
  std::size_t insert_winner(std::size_t k, double tau) {
    const std::size_t m = ring_.size(), next = (k + 1) % m;
    if (tau <= 1e-9 && ring_[k].location < 0) return k;
    if (tau >= 1.0 - 1e-9 && ring_[next].location < 0) return next;
    tau = std::clamp(tau, 1e-6, 1.0 - 1e-6);
    const CubicBezier c = curve_between(ring_[k].neuron, ring_[next].neuron);
    const auto [left, right] = c.split(tau);
    Node node;
    Vec3 tangent = right.b[1] - left.b[2];
    if (tangent.norm() <= 1e-12) tangent = c.derivative(tau);
    if (tangent.norm() <= 1e-12) tangent = c.end() - c.start();
    node.neuron.position = left.b[3];
    node.neuron.theta = heading_of(tangent);
    node.neuron.psi = planar_ ? 0.0 : climb_of(tangent);
    node.neuron.l_b = std::max((left.b[3] - left.b[2]).norm(), s_.tangent_min);
    node.neuron.l_a = std::max((right.b[1] - right.b[0]).norm(), s_.tangent_min);
    ring_[k].neuron.l_a = std::max((left.b[1] - left.b[0]).norm(), s_.tangent_min);
    ring_[next].neuron.l_b = std::max((right.b[3] - right.b[2]).norm(), s_.tangent_min);
    ring_.insert(ring_.begin() + static_cast<std::ptrdiff_t>(k) + 1, node);
    return k + 1;
  }

  // Step 4 (first half): only the winners stay; their tangents are reset to a third of the chord to each
  // neighbour (headings kept), the start of the local optimisation.
  void regenerate() {
    std::erase_if(ring_, [](const Node& n) { return n.location < 0; });
    const std::size_t m = ring_.size();
    for (std::size_t i = 0; i < m; ++i) {
      Neuron& n = ring_[i].neuron;
      const double next = (ring_[(i + 1) % m].neuron.position - n.position).norm();
      const double prev = (ring_[(i + m - 1) % m].neuron.position - n.position).norm();
      n.l_a = std::clamp(next / 3.0, s_.tangent_min, s_.tangent_max);
      n.l_b = std::clamp(prev / 3.0, s_.tangent_min, s_.tangent_max);
    }
  }

  std::size_t depot_index() const {
    for (std::size_t i = 0; i < ring_.size(); ++i)
      if (ring_[i].location == 0) return i;
    return 0;
  }

  // The feasible version of the current ring: every winner moved into its neighbourhood (the closest point of
  // the ball; the depot exactly), the ring rotated to start at the depot. Kept if its tour is the fastest yet.
  void keep_if_best() {
    std::vector<Node> candidate;
    const std::size_t m = ring_.size(), depot = depot_index();
    for (std::size_t k = 0; k < m; ++k) candidate.push_back(ring_[(depot + k) % m]);
    for (auto& node : candidate) {
      node.neuron.position = p_.into_neighbourhood(static_cast<std::size_t>(node.location), node.neuron.position);
    }
    const double tte = tour_profiler_.travel_time(chain_from(candidate, 0));
    ++stats_.tte_evaluations;
    if (best_.empty() || tte < best_tte_) best_ = std::move(candidate), best_tte_ = tte;
  }

  // Step 6: every winner negligibly close to its s_p, or inside its neighbourhood.
  bool converged() const {
    bool close = true, inside = true;
    for (const auto& node : ring_) {
      const auto loc = static_cast<std::size_t>(node.location);
      close = close && (node.neuron.position - node.target).norm() < s_.convergence;
      inside = inside && (node.neuron.position - p_.instance.locations[loc].position).norm() <= p_.radius(loc);
    }
    return close || inside;
  }

  const Problem& p_;
  const Settings& s_;
  std::mt19937_64 rng_;
  bool planar_;
  SolverStats& stats_;
  Lio lio_;
  VelocityProfiler tour_profiler_;
  std::vector<Node> ring_, best_;
  double best_tte_ = 0.0;
};

}  // namespace

std::vector<ParameterSpec> SomBezier::parameters() const {
  return {
      {"epochs", "100", "i_max, the most learning epochs (Sec. III, step 6)"},
      {"mu", "0.5", "learning rate of eq. 10"},
      {"alpha", "0.1", "gain decrease per epoch, sigma = (1 - alpha) sigma"},
      {"gain_per_location", "12.41", "initial learning gain sigma = gain_per_location * n + gain_offset"},
      {"gain_offset", "0.6", "see gain_per_location"},
      {"ring_factor", "10", "initial neurons per location (the authors' code: 10)"},
      {"ring_radius", "0.25", "initial ring radius as a share of the mean depot-to-location distance"},
      {"target_ratio", "0.9", "s_p lies at target_ratio * delta from the location, towards the winner"},
      {"samples", "200", "profile samples per curve for the tour's TTE"},
      {"lio_samples", "25", "profile samples per curve inside the local optimisation (docs/som-bezier.md)"},
      {"lio_refinement", "4", "most refinement of near-cusp curves inside the local optimisation (pessimistic)"},
      {"lio_passes", "3", "local optimisation passes over the ring after each epoch"},
      {"lio_window", "1", "curves on each side of a neuron in the window that scores its candidates"},
      {"lio_growth", "1", "step growth after each successful step (1: the paper's fixed steps)"},
      {"lio_max_steps", "200", "the most hill-climbing steps per neuron and pass"},
      {"angle_step", "0.01", "step of theta and psi, in units of pi"},
      {"length_step", "0.005", "step of l_a and l_b, a share of [tangent_min, tangent_max]"},
      {"tangent_min", "0.05", "shortest tangent length [m]"},
      {"tangent_max", "0", "longest tangent length [m]; 0 means v_horiz^2 / a_horiz"},
      {"convergence", "0.001", "winners this close to s_p [m] end the learning"},
      {"final_polish", "1", "1: run the local optimisation again on the returned feasible ring"},
  };
}

SolverResult SomBezier::solve(const Problem& problem, const SolverOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  problem.validate();
  const Parameters params(name(), parameters(), options.params);
  const Settings settings = read_settings(params, problem.limits);
  if (options.time_limit_s && !(*options.time_limit_s > 0.0)) {
    throw InputError(fmt::format("som-bezier: time limit must be positive, got {}", *options.time_limit_s));
  }
  SolverResult result;
  SolverStats& stats = result.stats;
  Learner learner(problem, settings, options.seed, stats);
  std::optional<std::chrono::steady_clock::time_point> deadline;
  if (options.time_limit_s) {
    deadline = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(*options.time_limit_s));
  }
  std::vector<Node> ring = learner.learn(deadline);
  if (settings.final_polish) {
    // The positions are final; only tangents and headings move. The waypoint stays inside its neighbourhood.
    Lio lio(settings, problem.limits, learner.planar(), stats.tte_evaluations);
    lio.run(ring, 0, settings.lio_passes, deadline);
  }

  Solution& s = result.solution;
  s.solver = name();
  s.parameters_json = params.json();
  s.limits = problem.limits;
  s.delta = problem.delta;
  s.seed = options.seed;
  for (const auto& node : ring) {
    s.sequence.push_back(static_cast<std::size_t>(node.location));
    s.waypoints.push_back(node.neuron.position);
  }
  s.path = chain_from(ring, 0);
  VelocityProfiler profiler(problem.limits, {settings.samples});
  s.tte_s = profiler.travel_time(s.path);
  s.length_m = s.path.length();
  ++stats.tte_evaluations;
  stats.cpu_s = thread_cpu_seconds() - cpu_start;
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  s.cpu_time_s = stats.cpu_s;
  const VerificationReport report = verify(problem, s);
  stats.feasible = report.ok();
  if (!report.ok()) stats.message = report.violations.front();
  return result;
}

}  // namespace survplan
