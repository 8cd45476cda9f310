// SOM-Bézier (paper Sec. III): a growing ring of neurons connected by cubic Bézier curves, adapted towards the
// sensing neighbourhoods, regenerated and locally optimised for travel time after every epoch.
#include "survplan/solvers/som_bezier.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include <fmt/format.h>

#include "survplan/system/error.hpp"
#include "survplan/model/team.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/solvers/parameter_table.hpp"

#include "chain_optimiser.hpp"

namespace survplan {
namespace {

using som::ChainOptimiser;
using som::Node;
using som::Settings;
using som::climb_of;
using som::heading_of;
using som::kPi;

// Every parameter of SOM-Bézier, once: the field it fills, its default, range and meaning.
const ParameterTable<Settings>& table() {
  using S = Settings;
  constexpr double kMaxLength = 1e4;  // [m]: tangent lengths beyond this model no multi-rotor tour
  static const ParameterTable<Settings> t = ParameterTable<Settings>()
      .integer("runs", &S::runs, 1, 1, 1000000,
               "learning runs from the seeds seed, seed + 1, ..., keeping the fastest tour; under a time limit, "
               "unless set, as many as the time allows")
      .integer("epochs", &S::epochs, 100, 1, 100000, "i_max, the most learning epochs (Sec. III, step 6)")
      .real("mu", &S::mu, 0.5, 0.0, 1.0, "learning rate of eq. 10", true)
      .real("alpha", &S::alpha, 0.1, 0.0, 0.99, "gain decrease per epoch, sigma = (1 - alpha) sigma")
      .real("gain_per_location", &S::gain_per_location, 12.41, 0.0, 1e6,
            "initial learning gain sigma = gain_per_location * n + gain_offset")
      .real("gain_offset", &S::gain_offset, 0.6, -1e6, 1e6, "see gain_per_location; the initial gain must be positive")
      .integer("ring_factor", &S::ring_factor, 10, 1, 1000, "initial neurons per location (the authors' code: 10)")
      .real("ring_radius", &S::ring_radius, 0.25, 0.0, 100.0,
            "initial ring radius as a share of the mean depot-to-location distance", true)
      .real("target_ratio", &S::target_ratio, 0.9, 0.0, 1.0,
            "s_p lies at target_ratio * delta from the location, towards the winner", true)
      .integer("samples", &S::samples, 200, 2, 100000, "profile samples per curve when the learner compares whole tours")
      .integer("refinement", &S::refinement, 4, 1, 4096,
               "most refinement of near-cusp curves when the learner compares one ring's tours (pessimistic; "
               "the returned tour and a team's rings are timed in full)")
      .integer("local_samples", &S::local_samples, 25, 2, 100000,
               "profile samples per curve inside the local optimisation (docs/som-bezier.md)")
      .integer("local_refinement", &S::local_refinement, 4, 1, 4096,
               "most refinement of near-cusp curves inside the local optimisation (pessimistic)")
      .integer("local_passes", &S::local_passes, 3, 0, 10000,
               "local optimisation passes over the ring after each epoch (step 4)")
      .real("local_sigma", &S::local_sigma, 8.0, 0.0, 1e12,
            "the local optimisation follows only the epochs whose gain sigma is at most this [neurons] (1e12: every "
            "epoch, the paper; docs/som-bezier.md)")
      .integer("local_window", &S::local_window, 1, 1, 10000,
               "curves on each side of a neuron in the window that scores its candidates")
      .real("local_growth", &S::local_growth, 1.0, 1.0, 8.0,
            "step growth after each successful step (1: the paper's fixed steps)")
      .integer("local_max_steps", &S::local_max_steps, 200, 0, 1000000, "the most hill-climbing steps per neuron and pass")
      .real("angle_step", &S::angle_step, 0.01, 0.0, 1.0, "step of theta and psi, in units of pi", true)
      .real("length_step", &S::length_step, 0.005, 0.0, 1.0, "step of l_a and l_b, a share of [tangent_min, tangent_max]",
            true)
      .real("tangent_min", &S::tangent_min, 0.05, 0.0, kMaxLength, "shortest tangent length [m]", true)
      .real("tangent_max", &S::tangent_max, 0.0, 0.0, kMaxLength,
            "longest tangent length [m]; 0 means v_horiz^2 / a_horiz")
      .real("convergence", &S::convergence, 0.001, 0.0, 1000.0, "winners this close to s_p [m] end the learning")
      .boolean("final_polish", &S::final_polish, true, "run the local optimisation again on the returned feasible ring")
      // Where we differ from the paper and the authors' code; the other choice of each is theirs (docs/som-bezier.md).
      .boolean("keep_best", &S::keep_best, true, "return the fastest feasible ring of all epochs (false: the last epoch's)")
      .choice("insertion", &S::split_insertion, {"split", "bisector"},
              "a new winner neuron: an exact split of its curve, or the authors' bisector heading and d/2.5 lengths")
      .choice("waypoints", &S::closest_waypoints, {"closest", "targets"},
              "feasible waypoints: the closest point of each ball, or the winners' s_p (paper step 7)")
      .choice("local_steps", &S::fixed_steps, {"fixed", "relative"},
              "hill-climbing steps: angle_step and length_step, or the authors' 0.005 of the value")
      .choice("regeneration", &S::chord_tangents, {"chord", "keep"},
              "after each epoch the winners' tangent lengths: a third of the chord to each neighbour, or kept");
  return t;
}

// The settings for a vehicle: the angle step in radians, tangent_max = 0 as v_horiz^2 / a_horiz, the length step
// as a share of the tangent range. Each value is in its declared range (Parameters); SomBezier::check holds the
// relations between them.
Settings read_settings(const Parameters& p, const VehicleLimits& limits) {
  Settings s = table().read(p);
  s.angle_step *= std::numbers::pi;
  if (s.tangent_max == 0.0) s.tangent_max = limits.v_horiz * limits.v_horiz / limits.a_horiz;
  s.length_step *= s.tangent_max - s.tangent_min;
  return s;
}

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

// One vehicle's ring: its neurons and the instance row of its depot, which only this ring wins.
struct Ring {
  std::vector<Node> nodes;
  std::size_t depot_row = 0;
  double tte = 0.0;  ///< of the ring's feasible version in the last epoch: what the winner selection balances
};

// How finely the learner times its rings: one ring's TTE only picks the best epoch, and a near-cusp ring refined
// less is only timed more pessimistically; several rings' TTEs steer the winner selection (the balance), so they
// are timed at the profile's full refinement.
int tour_refinement(const Settings& s, std::size_t rings) {
  return rings > 1 ? ProfileOptions{}.max_refinement : s.refinement;
}

// The learning of one ring (the paper) or of one ring per vehicle (docs/team.md): every location is presented to
// the ring whose chain is closest, less a balance that favours the rings with the shorter tours; a depot row only
// to the rings that start there.
class Learner {
public:
  Learner(const Problem& problem, const std::vector<std::size_t>& depot_rows, TeamObjective objective,
          double balance, const Settings& settings, std::uint64_t seed, std::int64_t& evaluations)
      : p_(problem),
        s_(settings),
        rng_(seed),
        planar_(problem.instance.planar()),
        objective_(objective),
        balance_(balance),
        evaluations_(evaluations),
        optimiser_(settings, problem.limits, planar_, evaluations),
        tour_profiler_(problem.limits, {settings.samples, tour_refinement(settings, depot_rows.size())}) {
    for (const auto row : depot_rows) rings_.push_back(Ring{{}, row, 0.0});
  }

  // Epochs until termination (paper Sec. III, steps 1-6); returns the best feasible rings seen, each depot first,
  // or none when the deadline came before the first epoch ended. An epoch cut short by the deadline while it
  // presents the locations is dropped (its rings lack winners); one cut short in the local optimisation counts.
  std::vector<std::vector<Node>> learn(const Deadline& deadline) {
    init_rings();
    const std::size_t n = p_.instance.size();
    double sigma = s_.gain_per_location * static_cast<double>(n) / static_cast<double>(rings_.size()) + s_.gain_offset;
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    for (int epoch = 1; epoch <= s_.epochs; ++epoch) {
      shuffle(order);
      for (auto& ring : rings_)
        for (auto& node : ring.nodes) node.location = -1;
      for (const std::size_t loc : order) {
        if (deadline.expired()) return stop();
        present(loc, sigma);
      }
      bool finished = true;
      for (auto& ring : rings_) {
        regenerate(ring.nodes);
        if (ring.nodes.size() >= 2 && finished && sigma <= s_.local_sigma)
          finished = optimiser_.run(ring.nodes, depot_index(ring), s_.local_passes, deadline);
      }
      sigma *= 1.0 - s_.alpha;
      epochs_ = epoch;
      // An epoch the deadline cut short is kept only when there is nothing else: timing it costs as much as a
      // whole tour's profile, time the deadline no longer has.
      if (finished || best_.empty()) keep_if_best();
      if (!finished) return stop();
      if (converged()) break;
    }
    return best_;
  }

  bool planar() const { return planar_; }
  int epochs() const { return epochs_; }
  /// Called with each ring that becomes the best (one vehicle only): what a traced solve records.
  void on_best(std::function<void(const std::vector<Node>&)> f) { on_best_ = std::move(f); }
  bool timed_out() const { return timed_out_; }

private:
  std::vector<std::vector<Node>> stop() {
    timed_out_ = true;
    return best_;
  }

  void shuffle(std::vector<std::size_t>& v) {
    for (std::size_t i = v.size(); i > 1; --i) {
      const std::size_t j = static_cast<std::size_t>(rng_() % i);
      std::swap(v[i - 1], v[j]);
    }
  }

  // Step 1: a circle of ring_factor * n neurons around the depot (n / m each for m rings; the rings sharing a depot
  // are shifted apart along the circle's radius), tangents along it (the cubic approximation of a circular arc:
  // tangent length 4/3 tan(phi/4) r for an arc of angle phi).
  void init_rings() {
    const auto& locs = p_.instance.locations;
    const std::size_t m_rings = rings_.size();
    for (std::size_t v = 0; v < m_rings; ++v) {
      Ring& ring = rings_[v];
      const Vec3 depot = locs[ring.depot_row].position;
      double mean = 0.0;
      for (const auto& l : locs) mean += (l.position - depot).norm();
      mean /= static_cast<double>(locs.size());
      const double r = std::max(1e-3, s_.ring_radius * mean);
      std::size_t sharing = 0, rank = 0;
      for (std::size_t u = 0; u < m_rings; ++u)
        if (rings_[u].depot_row == ring.depot_row) rank += u < v ? 1 : 0, ++sharing;
      const double shift_angle = 2.0 * kPi * static_cast<double>(rank) / static_cast<double>(sharing);
      const Vec3 centre = sharing == 1 ? depot : depot + Vec3(r * std::cos(shift_angle), r * std::sin(shift_angle), 0.0);
      const std::size_t per = (locs.size() + m_rings - 1) / m_rings;
      const std::size_t m = static_cast<std::size_t>(s_.ring_factor) * per;
      const double phi = 2.0 * kPi / static_cast<double>(m);
      const double l = 4.0 / 3.0 * std::tan(phi / 4.0) * r;
      ring.nodes.clear();
      for (std::size_t k = 0; k < m; ++k) {
        const double a = phi * static_cast<double>(k);
        Node node;
        node.neuron = {centre + Vec3(r * std::cos(a), r * std::sin(a), 0.0), a + kPi / 2.0, 0.0, l, l};
        node.heading = heading_direction(node.neuron.theta, node.neuron.psi);
        ring.nodes.push_back(node);
      }
    }
  }

  // The closest point of a ring's chain to s: the curve and its parameter.
  static std::pair<std::size_t, ClosestPoint> closest_on(const std::vector<Node>& ring, const Vec3& s) {
    const std::size_t m = ring.size();
    std::size_t best_k = 0;
    ClosestPoint best;
    best.distance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < m; ++k) {
      const Node &from = ring[k], &to = ring[(k + 1) % m];
      const CubicBezier c = curve_between(from.neuron, from.heading, to.neuron, to.heading);
      if (distance_lower_bound(c, s) >= best.distance) continue;
      const ClosestPoint cp = closest_point(c, s);
      if (cp.distance < best.distance) best = cp, best_k = k;
    }
    return {best_k, best};
  }

  // Step 3a-b for one location: the winner ring (the only one, or the closest less its balance), its winner neuron
  // a new one at the closest point of its chain (Fig. 3), the ring adapted towards s_p by eq. 10 with the
  // neighbourhood of eq. 11.
  void present(std::size_t loc, double sigma) {
    const Vec3& s = p_.instance.locations[loc].position;
    bool is_depot = false;
    for (const auto& ring : rings_) is_depot = is_depot || ring.depot_row == loc;
    if (is_depot) {
      for (auto& ring : rings_)
        if (ring.depot_row == loc) {
          const auto [k, cp] = closest_on(ring.nodes, s);
          adapt(ring.nodes, loc, k, cp.tau, sigma);
        }
      return;
    }
    double mean_tte = 0.0;
    for (const auto& ring : rings_) mean_tte += ring.tte / static_cast<double>(rings_.size());
    std::size_t winner = 0, winner_k = 0;
    ClosestPoint winner_cp;
    double best_score = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < rings_.size(); ++v) {
      const auto [k, cp] = closest_on(rings_[v].nodes, s);
      const double score = cp.distance + balance_ * p_.limits.v_horiz * (rings_[v].tte - mean_tte);
      if (score < best_score) best_score = score, winner = v, winner_k = k, winner_cp = cp;
    }
    adapt(rings_[winner].nodes, loc, winner_k, winner_cp.tau, sigma);
  }

  void adapt(std::vector<Node>& ring, std::size_t loc, std::size_t best_k, double tau, double sigma) {
    const Vec3& s = p_.instance.locations[loc].position;
    const double radius = p_.radius(loc);
    const std::size_t w = insert_winner(ring, best_k, tau);
    const Vec3 p = ring[w].neuron.position;
    const double d = (p - s).norm();
    Vec3 target = p;
    if (d > radius) target = radius > 0.0 ? s + s_.target_ratio * radius * (p - s) / d : s;
    ring[w].location = static_cast<int>(loc);
    ring[w].target = target;
    if (d <= radius) return;  // already inside the neighbourhood: no adaptation
    const std::size_t size = ring.size();
    const double reach = 0.2 * static_cast<double>(size);
    for (std::size_t j = 0; j < size; ++j) {
      const std::size_t diff = j > w ? j - w : w - j;
      const double dist = static_cast<double>(std::min(diff, size - diff));
      if (dist >= reach) continue;
      const double f = std::exp(-dist * dist / (sigma * sigma));  // eq. 11
      Vec3& nu = ring[j].neuron.position;
      nu += s_.mu * f * (target - nu);  // eq. 10
    }
  }

  // The winner neuron at parameter tau of curve k: an exact de Casteljau split, so the chain is unchanged; its
  // heading and climb follow the curve's tangent there. An endpoint neuron nobody has won yet is reused.
  std::size_t insert_winner(std::vector<Node>& ring, std::size_t k, double tau) {
    const std::size_t m = ring.size(), next = (k + 1) % m;
    if (tau <= 1e-9 && ring[k].location < 0) return k;
    if (tau >= 1.0 - 1e-9 && ring[next].location < 0) return next;
    tau = std::clamp(tau, 1e-6, 1.0 - 1e-6);
    const CubicBezier c = curve_between(ring[k].neuron, ring[next].neuron);
    if (!s_.split_insertion) return insert_by_bisector(ring, k, c.position(tau));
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
    ring[k].neuron.l_a = std::max((left.b[1] - left.b[0]).norm(), s_.tangent_min);
    ring[next].neuron.l_b = std::max((right.b[3] - right.b[2]).norm(), s_.tangent_min);
    node.heading = heading_direction(node.neuron.theta, node.neuron.psi);
    ring.insert(ring.begin() + static_cast<std::ptrdiff_t>(k) + 1, node);
    return k + 1;
  }

  // The authors' insertion (`insertion` = bisector): the new neuron at p heads along the chord-weighted bisector
  // of the directions to its neighbours (next - prev), tangent lengths min(v_h^2 / a_h, d / 2.5) from the
  // distances d to them; the neighbours keep theirs, so the chain changes.
  std::size_t insert_by_bisector(std::vector<Node>& ring, std::size_t k, const Vec3& p) {
    const std::size_t m = ring.size(), next = (k + 1) % m;
    const Vec3& before = ring[k].neuron.position;
    const Vec3& after = ring[next].neuron.position;
    Vec3 direction = after - before;
    if (direction.norm() <= 1e-12) direction = Vec3(std::cos(ring[k].neuron.theta), std::sin(ring[k].neuron.theta), 0.0);
    Node node;
    node.neuron.position = p;
    node.neuron.theta = heading_of(direction);
    node.neuron.psi = planar_ ? 0.0 : climb_of(direction);
    node.neuron.l_b = std::clamp((p - before).norm() / 2.5, s_.tangent_min, s_.tangent_max);
    node.neuron.l_a = std::clamp((after - p).norm() / 2.5, s_.tangent_min, s_.tangent_max);
    node.heading = heading_direction(node.neuron.theta, node.neuron.psi);
    ring.insert(ring.begin() + static_cast<std::ptrdiff_t>(k) + 1, node);
    return k + 1;
  }

  // Step 4 (first half): only the winners stay; their tangents are reset to a third of the chord to each
  // neighbour (headings kept), the start of the local optimisation.
  void regenerate(std::vector<Node>& ring) {
    std::erase_if(ring, [](const Node& n) { return n.location < 0; });
    if (!s_.chord_tangents) return;  // `regeneration` = keep: the winners keep the tangents they had
    const std::size_t m = ring.size();
    for (std::size_t i = 0; i < m; ++i) {
      Neuron& n = ring[i].neuron;
      const double next = (ring[(i + 1) % m].neuron.position - n.position).norm();
      const double prev = (ring[(i + m - 1) % m].neuron.position - n.position).norm();
      n.l_a = std::clamp(next / 3.0, s_.tangent_min, s_.tangent_max);
      n.l_b = std::clamp(prev / 3.0, s_.tangent_min, s_.tangent_max);
    }
  }

  static std::size_t depot_index(const Ring& ring) {
    for (std::size_t i = 0; i < ring.nodes.size(); ++i)
      if (ring.nodes[i].location == static_cast<int>(ring.depot_row)) return i;
    return 0;
  }

  // Step 7, the feasible version of the current rings: every winner moved into its neighbourhood (`waypoints` =
  // closest: the closest point of the ball; targets: its s_p, as the paper says; the depot exactly), each ring
  // rotated to start at its depot. Kept if its tours are the best yet by the objective (or always, without
  // `keep_best`); a ring of its depot alone stays there (TTE 0).
  void keep_if_best() {
    std::vector<std::vector<Node>> candidate;
    double longest = 0.0, total = 0.0;
    for (auto& ring : rings_) {
      std::vector<Node> c;
      const std::size_t m = ring.nodes.size(), depot = depot_index(ring);
      for (std::size_t k = 0; k < m; ++k) c.push_back(ring.nodes[(depot + k) % m]);
      for (auto& node : c) {
        const auto loc = static_cast<std::size_t>(node.location);
        node.neuron.position = p_.into_neighbourhood(loc, s_.closest_waypoints ? node.neuron.position : node.target);
      }
      ring.tte = 0.0;
      if (c.size() >= 2) {
        ring.tte = tour_profiler_.travel_time(chain_from(c, 0));
        ++evaluations_;
      }
      longest = std::max(longest, ring.tte);
      total += ring.tte;
      candidate.push_back(std::move(c));
    }
    const double cost = objective_ == TeamObjective::MinMax ? longest : total;
    if (best_.empty() || cost < best_cost_ || !s_.keep_best) {
      best_ = std::move(candidate), best_cost_ = cost;
      if (on_best_ && best_.size() == 1 && best_[0].size() >= 2) on_best_(best_[0]);
    }
  }

  // Step 6: every winner negligibly close to its s_p, or inside its neighbourhood.
  bool converged() const {
    bool close = true, inside = true;
    for (const auto& ring : rings_)
      for (const auto& node : ring.nodes) {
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
  TeamObjective objective_;
  double balance_;
  std::int64_t& evaluations_;
  ChainOptimiser optimiser_;
  VelocityProfiler tour_profiler_;
  std::vector<Ring> rings_;
  std::vector<std::vector<Node>> best_;
  double best_cost_ = 0.0;
  int epochs_ = 0;
  bool timed_out_ = false;
  std::function<void(const std::vector<Node>&)> on_best_;
};

// What the learner returns as plans: per ring its sequence (instance rows), waypoints and chain; a ring of its
// depot alone gets an empty path. The final polish runs on every ring of two or more neurons.
std::vector<Plan> plans_of(std::vector<std::vector<Node>> rings, const Learner& learner, const Settings& settings,
                           const VehicleLimits& limits, const Deadline& deadline, std::int64_t& evaluations) {
  std::vector<Plan> plans(rings.size());
  bool timed_out = learner.timed_out();
  for (std::size_t v = 0; v < rings.size(); ++v) {
    auto& ring = rings[v];
    Plan& plan = plans[v];
    plan.iterations = learner.epochs();
    if (ring.empty()) continue;
    if (settings.final_polish && !timed_out && ring.size() >= 2) {
      // The positions are final; only tangents and headings move. The waypoint stays inside its neighbourhood.
      ChainOptimiser optimiser(settings, limits, learner.planar(), evaluations);
      timed_out = !optimiser.run(ring, 0, settings.local_passes, deadline);
    }
    for (const auto& node : ring) {
      plan.sequence.push_back(static_cast<std::size_t>(node.location));
      plan.waypoints.push_back(node.neuron.position);
    }
    if (ring.size() >= 2) plan.path = chain_from(ring, 0);
  }
  for (auto& plan : plans) plan.timed_out = timed_out;
  return plans;
}

}  // namespace

std::vector<ParameterSpec> SomBezier::parameters() const { return table().specs(); }

void SomBezier::check(const Parameters& p) const {
  if (!(p.real("gain_per_location") * 2.0 + p.real("gain_offset") > 0.0))
    throw InputError("som-bezier: the initial gain gain_per_location * n + gain_offset must be positive");
  const double t_max = p.real("tangent_max");
  if (t_max != 0.0 && !(t_max > p.real("tangent_min")))
    throw InputError(fmt::format("som-bezier: tangent_max={} must exceed tangent_min={} (or be 0)", t_max,
                                 p.real("tangent_min")));
}

namespace {

// One learning run from `seed`: the paper's SOM-Bézier (Sec. III).
Plan learning_run(const PlanContext& c, const Settings& settings, std::uint64_t seed) {
  Learner learner(c.problem, {0}, TeamObjective::MinMax, 0.0, settings, seed, c.tte_evaluations);
  if (c.tracing())
    learner.on_best([&](const std::vector<Node>& ring) {
      std::vector<std::size_t> sequence;
      std::vector<Vec3> waypoints;
      for (const auto& node : ring) sequence.push_back(static_cast<std::size_t>(node.location)), waypoints.push_back(node.neuron.position);
      c.offer(sequence, waypoints, chain_from(ring, 0));
    });
  auto rings = learner.learn(c.deadline);
  Plan plan;
  plan.iterations = learner.epochs();
  plan.timed_out = learner.timed_out();
  if (rings.empty()) return plan;  // the deadline came before the first epoch ended
  return plans_of(std::move(rings), learner, settings, c.problem.limits, c.deadline, c.tte_evaluations).front();
}

}  // namespace

Plan SomBezier::plan(const PlanContext& c) const {
  const Settings settings = read_settings(c.params, c.problem.limits);
  // Under a time limit, unless `runs` is set, runs from the next seeds until the deadline (issue #38: every method
  // uses the time it is given). The first run is the untimed solve's; a later one is kept only when it flies faster.
  const long long runs = c.deadline.limited() && !c.params.given("runs") ? std::numeric_limits<long long>::max()
                                                                         : settings.runs;
  Plan best;
  double best_tte = std::numeric_limits<double>::infinity();
  int epochs = 0;
  // The later runs end at 0.9 of the time the first leaves, and one starts only while what is left holds a run as
  // long as the longest so far: the solve flow must still time and verify the tour by the limit (on a loaded
  // machine, under the sanitizers, a last run past the deadline cost the whole answer).
  Deadline later = c.deadline;
  double longest_s = 0.0;
  bool out_of_time = false;  // the runs ended for the time, not their number
  for (long long k = 0; k < runs; ++k) {
    if (k > 0 && (later.expired() || (later.limited() && later.remaining_s() < longest_s))) {
      out_of_time = true;
      break;
    }
    const auto begun = std::chrono::steady_clock::now();
    const PlanContext run{c.problem, c.params, c.seed, k == 0 ? c.deadline : later, c.tte_evaluations, c.incumbents};
    Plan plan = learning_run(run, settings, c.seed + static_cast<std::uint64_t>(k));
    longest_s = std::max(longest_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count());
    if (k == 0 && c.deadline.limited()) later = c.deadline.share(0.9);
    epochs += plan.iterations;
    double tte = best_tte;
    if (!plan.path.empty() && runs > 1) {  // one run needs no timing here: the solve flow times it
      tte = VelocityProfiler(c.problem.limits).travel_time(plan.path);
      ++c.tte_evaluations;
    }
    if (k == 0 || tte < best_tte) best = std::move(plan), best_tte = tte;
  }
  best.iterations = epochs;
  best.timed_out = best.timed_out || out_of_time || (runs > 1 && c.deadline.expired());
  return best;
}

std::vector<Plan> SomBezier::plan_team(const TeamPlanContext& c) const {
  const TeamProblem& team = c.problem;
  const Deadline& deadline = c.deadline;
  // Every row's radius written out, so that Problem::radius gives the team's (0 at every depot row, not only row 0).
  Problem problem{team.instance, team.delta, team.limits};
  for (std::size_t i = 0; i < problem.instance.size(); ++i) problem.instance.locations[i].radius = team.radius(i);
  const Settings settings = read_settings(c.params, team.limits);
  Learner learner(problem, team.depots, team.objective, c.balance, settings, c.seed, c.tte_evaluations);
  auto rings = learner.learn(deadline);
  if (rings.empty()) return std::vector<Plan>(team.depots.size());
  return plans_of(std::move(rings), learner, settings, team.limits, deadline, c.tte_evaluations);
}

}  // namespace survplan
