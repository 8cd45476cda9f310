#include "survplan/baselines/memetic.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "survplan/baselines/dubins_tour.hpp"
#include "survplan/baselines/etsp.hpp"

namespace survplan {
namespace {

// A genome: the visiting order (depot first) and, per location, its visiting point in polar form around the
// location (angle, share of the radius) and the heading there.
struct Genome {
  std::vector<std::size_t> order;
  std::vector<double> angle, share, heading;  // indexed by location
  double length = 0.0;
};

class Population {
public:
  Population(const Problem& p, const DubinsGeometry& g, std::uint64_t seed) : p_(p), g_(g), rng_(seed) {
    for (std::size_t i = 0; i < p.instance.size(); ++i) radius_.push_back(p.inner_radius(i));
  }

  DubinsTour tour_of(const Genome& x) const {
    DubinsTour t;
    t.order = x.order;
    for (const auto loc : x.order) {
      const Vec3& c = p_.instance.locations[loc].position;
      const double r = x.share[loc] * radius_[loc];
      t.poses.push_back({c.x() + r * std::cos(x.angle[loc]), c.y() + r * std::sin(x.angle[loc]), x.heading[loc]});
      t.altitude.push_back(c.z());
    }
    return t;
  }

  void evaluate(Genome& x) const { x.length = tour_length(g_, tour_of(x)); }

  Genome from_tour(const DubinsTour& t) const {
    const std::size_t n = p_.instance.size();
    Genome x{t.order, std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), 0.0};
    for (std::size_t k = 0; k < t.order.size(); ++k) {
      const auto loc = t.order[k];
      const Vec3& c = p_.instance.locations[loc].position;
      const double dx = t.poses[k].x - c.x(), dy = t.poses[k].y - c.y();
      x.angle[loc] = std::atan2(dy, dx);
      x.share[loc] = radius_[loc] > 0.0 ? std::min(1.0, std::hypot(dx, dy) / radius_[loc]) : 0.0;
      x.heading[loc] = t.poses[k].heading;
    }
    evaluate(x);
    return x;
  }

  // A random relative of `base`: its order with a few segments reversed; each location keeps its visiting point
  // and heading.
  Genome relative(const Genome& base, int reversals) {
    Genome x = base;
    for (int r = 0; r < reversals && x.order.size() > 3; ++r) reverse_segment(x.order);
    evaluate(x);
    return x;
  }

  // Order crossover (OX) of the sequences; each location's visiting point and heading from either parent.
  Genome crossover(const Genome& a, const Genome& b) {
    const std::size_t n = a.order.size();
    Genome c = a;
    if (n > 3) {
      std::uniform_int_distribution<std::size_t> pos(1, n - 1);
      std::size_t i = pos(rng_), j = pos(rng_);
      if (i > j) std::swap(i, j);
      std::vector<char> taken(n, 0);
      std::vector<std::size_t> order(n);
      order[0] = 0, taken[0] = 1;
      for (std::size_t k = i; k <= j; ++k) order[k] = a.order[k], taken[a.order[k]] = 1;
      std::size_t fill = 1;
      for (std::size_t k = 1; k < n; ++k) {
        const auto loc = b.order[k];
        if (taken[loc]) continue;
        while (fill >= i && fill <= j) ++fill;
        order[fill++] = loc;
      }
      c.order = order;
    }
    std::bernoulli_distribution coin(0.5);
    for (std::size_t loc = 0; loc < n; ++loc) {
      if (coin(rng_)) c.angle[loc] = b.angle[loc], c.share[loc] = b.share[loc], c.heading[loc] = b.heading[loc];
    }
    return c;
  }

  // Sequence mutation (a reversed segment or a moved location) and, per location with probability 1/n, a new
  // visiting point angle and heading nearby.
  void mutate(Genome& x, double rate) {
    const std::size_t n = x.order.size();
    std::bernoulli_distribution sequence(rate), which(0.5), one(1.0 / static_cast<double>(n));
    std::normal_distribution<double> nudge(0.0, 0.5);
    if (n > 3 && sequence(rng_)) {
      if (which(rng_)) {
        reverse_segment(x.order);
      } else {
        std::uniform_int_distribution<std::size_t> pos(1, n - 1);
        const std::size_t from = pos(rng_), to = pos(rng_);
        const auto loc = x.order[from];
        x.order.erase(x.order.begin() + static_cast<std::ptrdiff_t>(from));
        x.order.insert(x.order.begin() + static_cast<std::ptrdiff_t>(to), loc);
      }
    }
    for (std::size_t loc = 0; loc < n; ++loc) {
      if (one(rng_)) x.angle[loc] += nudge(rng_), x.heading[loc] += nudge(rng_);
    }
  }

  std::mt19937_64& rng() { return rng_; }

private:
  void reverse_segment(std::vector<std::size_t>& order) {
    std::uniform_int_distribution<std::size_t> pos(1, order.size() - 1);
    std::size_t i = pos(rng_), j = pos(rng_);
    if (i > j) std::swap(i, j);
    std::reverse(order.begin() + static_cast<std::ptrdiff_t>(i), order.begin() + static_cast<std::ptrdiff_t>(j) + 1);
  }

  const Problem& p_;
  const DubinsGeometry& g_;
  std::mt19937_64 rng_;
  std::vector<double> radius_;
};

}  // namespace

std::vector<ParameterSpec> Memetic::parameters() const {
  using P = ParameterSpec;
  return {rho_spec(),
          P::integer("population", 20, 1, 10000, "population size per location (the paper's 20 n)"),
          P::real("crossover", 0.9, 0.0, 1.0, "probability that a child is a crossover of two parents"),
          P::real("mutation", 0.3, 0.0, 1.0, "probability of a sequence mutation of a child"),
          P::real("local_search", 0.05, 0.0, 1.0, "probability of local optimisation of a child (always for a child within 2 % of the best)"),
          P::integer("local_passes", 2, 0, 10000, "passes of the local optimisation of a child"),
          P::boolean("gradient", false, "local optimisation of a child: false, LIO's hill climbing (measured stronger); true, the paper's approximate gradient on visiting points and headings"),
          P::integer("generations", 0, 0, 1000000000, "stop after this many children (0: only the time limit)"),
          P::real("default_time_limit", 10.0, 0.0, 1e7, "time limit [s] when --time-limit is not given", true)};
}

std::optional<double> Memetic::default_time_limit(const Parameters& params) const {
  return params.real("default_time_limit");
}

Plan Memetic::plan(const PlanContext& c) const {
  const Problem& problem = c.problem;
  const Parameters& params = c.params;
  const std::size_t pop_factor = static_cast<std::size_t>(params.integer("population"));
  const double pc = params.real("crossover"), pm = params.real("mutation"), pl = params.real("local_search");
  const int local_passes = static_cast<int>(params.integer("local_passes"));
  const long long generations = params.integer("generations");
  const bool gradient = params.boolean("gradient");
  const Deadline& deadline = c.deadline;
  const DubinsGeometry g(params.real("rho"));
  Population search(problem, g, c.seed);
  const std::size_t n = problem.instance.size();

  // The population: the tour `lio` returns (both directions of the ETSP(N) order, locally optimised, within a
  // third of the time), and its random relatives.
  LocalSteps lio_steps;
  lio_steps.scan = kLioScan;
  const DubinsTour seed_tour = lio_tour(problem, g, lio_steps, deadline.share(1.0 / 3.0));
  std::vector<Genome> pop{search.from_tour(seed_tour)};
  const std::size_t size = pop_factor * n;
  std::uniform_int_distribution<int> reversals(0, 3);
  while (pop.size() < size && !deadline.expired()) {
    pop.push_back(search.relative(pop.front(), 1 + reversals(search.rng())));
  }
  auto best_of = [&]() { return std::min_element(pop.begin(), pop.end(), [](auto& a, auto& b) { return a.length < b.length; }); };
  Genome best = *best_of();
  const auto offer = [&] {  // a traced solve records each shorter tour flown (docs/statistics.md, traces)
    if (!c.tracing()) return;
    const Plan p = dubins_plan(g, search.tour_of(best), 0);
    c.offer(p.sequence, p.waypoints, p.path);
  };
  offer();

  std::uniform_int_distribution<std::size_t> pick(0, pop.size() - 1);
  std::bernoulli_distribution cross(pc), polish(pl);
  int children = 0;
  while (!deadline.expired() && (generations == 0 || children < generations)) {
    ++children;
    auto tournament = [&]() -> const Genome& {
      const Genome& a = pop[pick(search.rng())];
      const Genome& b = pop[pick(search.rng())];
      return a.length < b.length ? a : b;
    };
    Genome child = cross(search.rng()) ? search.crossover(tournament(), tournament()) : tournament();
    search.mutate(child, pm);
    search.evaluate(child);
    if (polish(search.rng()) || child.length < 1.02 * best.length) {
      DubinsTour t = search.tour_of(child);
      if (gradient) {
        gradient_optimise(problem, g, t, {0.5, 1e-4, 1e-4, local_passes}, deadline);
      } else {
        local_optimise(problem, g, t, {0.5, 0.5, 1e-3, local_passes}, deadline);
      }
      child = search.from_tour(t);
    }
    auto worst = std::max_element(pop.begin(), pop.end(), [](auto& a, auto& b) { return a.length < b.length; });
    const bool duplicate = std::any_of(pop.begin(), pop.end(), [&](auto& x) { return std::abs(x.length - child.length) < 1e-9; });
    if (child.length < worst->length && !duplicate) *worst = child;
    if (child.length < best.length) best = child, offer();
  }
  return dubins_plan(g, search.tour_of(best), children);
}

}  // namespace survplan
