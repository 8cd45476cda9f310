#include "survplan/registry/order_search.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "survplan/baselines/flight_sketch.hpp"
#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/flight/point_mass.hpp"
#include "survplan/flight/refine.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {

std::vector<ParameterSpec> OrderSearch::parameters() const {
  using P = ParameterSpec;
  return {P::integer("starts", 2, 0, 100,
                     "SOM-Bézier tours (seeds drawn from the trial's) flown besides the shortest tour's order"),
          P::integer("passes", 2, 0, 1000, "passes of the local search, each from the best flight so far; a pass that finds nothing faster ends it; under a time limit, unless set, as many as find faster flights"),
          P::integer("screened", 12, 1, 1000, "the moves of a pass flown coarsely: those the estimate ranks first"),
          P::integer("flown", 2, 1, 100, "the screened moves flown in full: the fastest coarse flights"),
          P::choice("screen", "coarse", {"coarse", "point-mass"},
                    "how the screened moves are flown: refine with coarse pieces, or the point-mass estimate "
                    "from the sketch's visit points, moved in their balls (a few milliseconds)"),
          P::integer("segment", 3, 1, 10, "longest run of locations a move shifts or reverses"),
          P::integer("reach", 24, 1, 100000, "farthest a move shifts a run, in places of the order"),
          P::integer("rounds", 10, 1, 100, "refine's re-timings of the visits for every order flown")};
}

namespace {

using Order = std::vector<std::size_t>;

// The estimate of an order's flight time, and refine's first flight in it: its flight sketch (flight_sketch.hpp)
// timed by the common profile. None when there is nothing to fly.
std::optional<Solution> sketch(const Problem& problem, const Order& order, VelocityProfiler& profiler) {
  auto s = sketch_solution(problem, order, "order-search");
  if (!s) return std::nullopt;
  s->tte_s = profiler.travel_time(s->path);
  s->length_m = s->path.length();
  return s;
}

// Calls `visit` with every order that moves a run of 1..longest locations of `order` at most `reach` places away,
// as it is or reversed (reversed in its own place too); the depot stays first. Stops when `visit` returns false.
template <class Visit>
void moves(const Order& order, int longest, std::size_t reach, Visit&& visit) {
  const std::size_t n = order.size();
  for (std::size_t len = 1; len <= static_cast<std::size_t>(longest) && len < n; ++len) {
    for (std::size_t i = 1; i + len <= n; ++i) {
      Order rest(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(i));
      rest.insert(rest.end(), order.begin() + static_cast<std::ptrdiff_t>(i + len), order.end());
      const Order run(order.begin() + static_cast<std::ptrdiff_t>(i),
                      order.begin() + static_cast<std::ptrdiff_t>(i + len));
      const std::size_t from = i > reach ? i - reach : 1, to = std::min(rest.size(), i + reach);
      for (std::size_t at = from; at <= to; ++at) {
        for (const bool reversed : {false, true}) {
          if ((reversed && len == 1) || (!reversed && at == i)) continue;
          Order o(rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(at));
          if (reversed) o.insert(o.end(), run.rbegin(), run.rend());
          else o.insert(o.end(), run.begin(), run.end());
          o.insert(o.end(), rest.begin() + static_cast<std::ptrdiff_t>(at), rest.end());
          if (!visit(std::move(o))) return;
        }
      }
    }
  }
}

// The search's state: the best verified flight, the orders flown so far, and what flying costs.
class OrderWalk {
public:
  OrderWalk(const PlanContext& c, int rounds) : c_(c), profiler_(c.problem.limits) {
    options_.rounds = rounds;
    options_.deadline = c.deadline;
  }

  // Flies `start` by refine and keeps it if it is the fastest yet: refine's flight (verified), or where refine kept
  // the input, the input only if the verifier passes it (a Catmull-Rom sketch may not: issue #35, finding 9).
  void fly(const Solution& start) {
    if (!flown_.insert(start.sequence).second || c_.deadline.expired()) return;
    const RefineResult r = refine(c_.problem, start, options_);
    if (!r.improved && (c_.deadline.expired() || !verify(c_.problem, start).ok())) return;  // no verify past the deadline
    const Solution& s = r.improved ? r.solution : start;
    if (!best_ || s.tte_s < best_->tte_s) keep(s);
  }
  void fly(const Order& order) {
    if (c_.deadline.expired()) return;
    if (auto s = sketch(c_.problem, order, profiler_)) fly(*s);
  }

  // One pass: the moves of the best order not flown yet, ranked by their estimate; the first `screen` of them
  // flown coarsely (pieces of 0.9 s, 2 rounds, 1 % excess; or with `point_mass`, the point-mass estimate through
  // the sketch's visit points) and ranked again, the first `count` of those flown in full. Returns whether the best
  // flight improved.
  bool pass(int segment, int reach, int screen, int count, bool point_mass) {
    if (!best_ || c_.deadline.expired()) return false;
    const double before = best_->tte_s;
    std::vector<std::pair<double, Order>> ranked;
    moves(best_->sequence, segment, static_cast<std::size_t>(reach), [&](Order o) {
      if (c_.deadline.expired()) return false;
      if (flown_.count(o)) return true;
      if (auto s = sketch(c_.problem, o, profiler_)) ranked.emplace_back(s->tte_s, std::move(o));
      ++c_.tte_evaluations;
      return true;
    });
    if (c_.deadline.expired()) return false;
    std::sort(ranked.begin(), ranked.end());
    ranked.erase(std::unique(ranked.begin(), ranked.end()), ranked.end());
    // Each screened order with its coarse flight time and its sketch, which the full flight starts from.
    std::vector<std::pair<double, Solution>> screened;
    RefineOptions quick{0.9, 1e-2, 2, c_.deadline, false};
    for (std::size_t k = 0; k < ranked.size() && k < static_cast<std::size_t>(screen) && !c_.deadline.expired(); ++k) {
      Solution s = *sketch(c_.problem, ranked[k].second, profiler_);
      const double coarse = point_mass ? point_mass_flight(s.waypoints, balls(s.sequence), c_.problem.limits).duration_s
                                       : refine(c_.problem, s, quick).solution.tte_s;
      screened.emplace_back(coarse, std::move(s));
    }
    std::sort(screened.begin(), screened.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : a.second.sequence < b.second.sequence;
    });
    for (std::size_t k = 0; k < screened.size() && k < static_cast<std::size_t>(count); ++k) fly(screened[k].second);
    return best_->tte_s < before;
  }

  const std::optional<Solution>& best() const { return best_; }
  // Keeps a flight the verifier passes (its profile `flown`) if it is the fastest yet.
  void consider(const Solution& s, const Trajectory& flown) {
    if ((!best_ || s.tte_s < best_->tte_s) && verify(c_.problem, s, flown).ok()) keep(s);
  }

private:
  // The balls of `sequence`'s visits, in which the point-mass estimate moves its visit points.
  VisitBalls balls(const Order& sequence) const {
    VisitBalls b;
    b.planar = c_.problem.instance.planar();
    for (const std::size_t row : sequence) {
      b.centre.push_back(c_.problem.instance.locations[row].position);
      b.radius.push_back(b.radius.empty() ? 0.0 : c_.problem.radius(row));
    }
    return b;
  }
  void keep(const Solution& s) {
    best_ = s;
    c_.offer(s.sequence, s.waypoints, s.path);
  }

  const PlanContext& c_;
  VelocityProfiler profiler_;
  RefineOptions options_;
  std::set<Order> flown_;
  std::optional<Solution> best_;
};

}  // namespace

Plan OrderSearch::plan(const PlanContext& c) const {
  OrderWalk search(c, static_cast<int>(c.params.integer("rounds")));
  // The length search's order, then SOM-Bézier's tours, each flown.
  const Plan shortest = polygon_plan(c.problem, neighbourhood_polygon(c.problem, c.deadline));
  Plan plan;
  if (shortest.path.empty()) {
    plan.message = "every location is at the depot: there is nothing to fly";
    return plan;
  }
  // Out of time already (10^4 locations and more): the shortest polygon flown stop-and-go, which the solve verifies.
  if (c.deadline.expired()) {
    Plan stop_and_go = shortest;
    stop_and_go.timed_out = true;
    return stop_and_go;
  }
  search.fly(shortest.sequence);
  // The shortest polygon flown stop-and-go: always flyable (straight legs, at rest at every turn), so that an
  // instance whose sketch is no tour (all locations straight above the depot) still gets a verified flight.
  Solution stopping;
  stopping.limits = c.problem.limits, stopping.delta = c.problem.delta;
  stopping.sequence = shortest.sequence, stopping.waypoints = shortest.waypoints, stopping.path = shortest.path;
  const Trajectory stopping_flight = VelocityProfiler(c.problem.limits).trajectory(stopping.path);
  stopping.tte_s = stopping_flight.duration();
  stopping.length_m = stopping.path.length();
  search.consider(stopping, stopping_flight);
  const auto som = make_solver("som-bezier");
  for (long long k = 0; k < c.params.integer("starts") && !c.deadline.expired(); ++k) {
    SolverOptions options;
    options.seed = c.seed * 1000003ULL + static_cast<std::uint64_t>(k);
    if (c.deadline.limited()) options.time_limit_s = std::max(0.25 * c.deadline.remaining_s(), 1e-3);
    options.params.emplace("runs", "1");  // one learning run each: the time is the order walk's
    const SolverResult r = som->solve(c.problem, options);
    c.tte_evaluations += r.stats.tte_evaluations;
    if (r.stats.feasible) search.fly(r.solution);
  }
  int passes = 0;
  const auto integer = [&](const char* key) { return static_cast<int>(c.params.integer(key)); };
  // Under a time limit the passes go on while they find faster flights, unless the caller set their number: a pass
  // that finds nothing faster ends the search either way (issue #38: every method uses the time it is given).
  const int most_passes = c.deadline.limited() && !c.params.given("passes") ? 1000 : integer("passes");
  const bool point_mass = c.params.choice("screen") == "point-mass";
  while (passes < most_passes && search.pass(integer("segment"), integer("reach"), integer("screened"),
                                             integer("flown"), point_mass))
    ++passes;
  if (!search.best()) {
    if (!c.deadline.limited()) plan.message = "no order could be flown";
    return plan;
  }
  const Solution& best = *search.best();
  plan.sequence = best.sequence;
  plan.waypoints = best.waypoints;
  plan.path = best.path;
  plan.iterations = passes;
  plan.timed_out = c.deadline.expired();
  return plan;
}

Solution order_search_tour(const Problem& problem, std::optional<double> bound_time_limit_s) {
  SolverOptions options;
  if (bound_time_limit_s) options.time_limit_s = 0.2 * *bound_time_limit_s;
  const SolverResult r = OrderSearch().solve(problem, options);
  if (!r.stats.feasible) throw InputError("order-search found no feasible tour to prune with: " + r.stats.message);
  return r.solution;
}

}  // namespace survplan
