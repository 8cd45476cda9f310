// bounds/src/flight_time_bound.cpp: the certified flight time over all visiting orders.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/bounds/flight_time_bound.hpp"
#include "survplan/bounds/problem_bounds.hpp"
#include "survplan/flight/refine.hpp"
#include "survplan/bounds/tte_bound.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/instance_generator.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {
namespace {

Instance points(std::vector<Vec3> xs) {
  Instance inst;
  for (const Vec3& x : xs) inst.locations.push_back({x, std::nullopt});
  return inst;
}

// The fastest verified flight over every order of the locations (the depot first): each order's shortest polygon
// flown stop-and-go, then refined.
double fastest_over_every_order(const Problem& p) {
  std::vector<std::size_t> rest(p.instance.size() - 1);
  std::iota(rest.begin(), rest.end(), 1);
  VelocityProfiler profiler(p.limits);
  double best = std::numeric_limits<double>::infinity();
  do {
    std::vector<std::size_t> rows{0};
    rows.insert(rows.end(), rest.begin(), rest.end());
    std::vector<Ball> balls;
    for (const auto r : rows) balls.push_back({p.instance.locations[r].position, p.radius(r)});
    const OrderedTour t = shortest_ordered_tour(balls);
    std::vector<Vec3> at = t.points;
    for (std::size_t k = 0; k < at.size(); ++k) at[k] = p.into_neighbourhood(rows[k], at[k]);
    const Plan plan = polygon_plan(p, NeighbourhoodPolygon{rows, at, t.length});
    Solution s;
    s.limits = p.limits, s.delta = p.delta;
    s.sequence = plan.sequence, s.waypoints = plan.waypoints, s.path = plan.path;
    s.tte_s = profiler.travel_time(s.path), s.length_m = s.path.length();
    const RefineResult r = refine(p, s, {0.3, 1e-3, 3, {}});
    EXPECT_TRUE(verify(p, r.solution).ok());
    best = std::min(best, r.solution.tte_s);
  } while (std::next_permutation(rest.begin(), rest.end()));
  return best;
}

// One location d away: the whole search is the out-and-back, 4 sqrt(d / a) at rest at both ends.
TEST(FlightTimeBound, OneLocationIsTheOutAndBackTime) {
  const Problem p{points({Vec3(0, 0, 5), Vec3(4, 0, 5)}), 0.0, {}};
  const double exact = 4.0 * std::sqrt(4.0 / p.limits.a_horiz);
  FlightTimeBoundOptions o;
  o.upper_s = 2.0 * exact;  // loose: the search, not the known tour, must find it
  o.samples = 4, o.node_gap = 1e-3;
  const FlightTimeBoundResult r = flight_time_bound(p, o);
  EXPECT_LE(r.lower_s, exact * (1.0 + 1e-9));
  EXPECT_GE(r.lower_s, 0.99 * exact);
  EXPECT_LE(r.nodes, 4);  // the one full order, again with more effort until it converges
}

// The corners of a square: no order beats the brute force's fastest flight, and the bound charges the turns,
// which the length bound (40 m at rest to rest, 10.5 s) cannot.
TEST(FlightTimeBound, ChargesTurnsAndNeverBeatsTheFastestFlightOfAnyOrder) {
  const Problem p{points({Vec3(0, 0, 5), Vec3(10, 0, 5), Vec3(10, 10, 5), Vec3(0, 10, 5)}), 0.0, {}};
  const double fastest = fastest_over_every_order(p);
  FlightTimeBoundOptions o;
  o.node_seconds = 0.3;
  o.deadline = Deadline::after(5.0);
  const FlightTimeBoundResult r = flight_time_bound(p, o);  // no known tour: nothing is pruned
  const double by_length = tte_lower_bound(p, 40.0).tte_s;
  EXPECT_LE(r.lower_s, fastest) << r.nodes << " nodes";
  EXPECT_GT(r.lower_s, 1.05 * by_length) << r.nodes << " nodes";
  EXPECT_GE(r.depth, 3u);  // every order was bounded in full
  // With a known tour half as slow again as the fastest flight, the search prunes with it and still stays below the
  // fastest (the known tour itself would hold by construction: the bound returns at most it); a fresh deadline.
  o.upper_s = 1.5 * fastest;
  o.deadline = Deadline::after(5.0);
  const FlightTimeBoundResult pruned = flight_time_bound(p, o);
  EXPECT_GT(pruned.nodes, 0);
  EXPECT_LE(pruned.lower_s, fastest);
  // A known tour just above the fastest flight prunes partial orders whose bound passes it; their bounds must not
  // lift the result above the fastest flight (the mutation check's survivor kept the largest of them).
  o.upper_s = 1.02 * fastest;
  o.deadline = Deadline::after(5.0);
  const FlightTimeBoundResult tight = flight_time_bound(p, o);
  EXPECT_GT(tight.nodes, 0);
  EXPECT_LE(tight.lower_s, fastest);
}

// Random 2D and 3D instances, two sets of limits, balls of 2 m: never above the brute force over every order, nor
// above any solver's verified tour, and at least the length bound's TTE it is given as its floor.
TEST(FlightTimeBound, NeverAboveAVerifiedTourOfAnyOrder) {
  int checked = 0;
  for (const std::uint64_t seed : {3u}) {
    for (const double climb : {0.0, 6.0}) {
      const Instance inst = random_instance(4, 40.0, 30.0, 5.0, 5.0 + climb, seed);
      for (const VehicleLimits& limits : {VehicleLimits{}, VehicleLimits{3.0, 1.0, 2.0, 0.5}}) {
        const Problem p{inst, 2.0, limits};
        const double fastest = fastest_over_every_order(p);
        FlightTimeBoundOptions o;
        o.floor_s = problem_bounds(p, 5.0, 1e-6).tte.tte_s;
        o.samples = 2;
        o.node_seconds = 0.2;
        o.deadline = Deadline::after(1.0);  // the bound holds whenever it stops
        const FlightTimeBoundResult r = flight_time_bound(p, o);
        EXPECT_LE(r.lower_s, fastest) << "seed " << seed << " climb " << climb;
        EXPECT_GE(r.lower_s, o.floor_s);
        for (const char* solver : {"som-bezier", "stop-and-go"}) {
          SolverOptions options;
          options.seed = seed;
          const SolverResult s = make_solver(solver)->solve(p, options);
          if (!s.stats.feasible) continue;
          EXPECT_LE(r.lower_s, s.solution.tte_s) << solver << " seed " << seed << " climb " << climb;
          ++checked;
        }
      }
    }
  }
  EXPECT_GE(checked, 4);
}

// A known time a few per cent above the optimum, and no gap: the orders slower than it are pruned after others have
// closed, and the bound stays at the closed ones' least value, never the pruned ones' (the mutant of the closed
// nodes' minimum that bench/mutation_check.sh left alive: issue #35, finding 12).
TEST(FlightTimeBound, AKnownTimeAboveTheOptimumIsNeverTheAnswer) {
  int checked = 0;
  for (const std::uint64_t seed : {4u}) {  // seed 4 at 1.03: 21.54 s against 20.91 s with the mutant
    const Problem p{random_instance(4, 40.0, 30.0, 5.0, 5.0, seed), 2.0, {}};
    const double fastest = fastest_over_every_order(p);
    for (const double above : {1.03, 1.3}) {
      FlightTimeBoundOptions o;
      o.upper_s = above * fastest;
      o.gap = 0.0;
      o.samples = 2;
      o.node_seconds = 0.2;
      o.deadline = Deadline::after(20.0);
      const FlightTimeBoundResult r = flight_time_bound(p, o);
      EXPECT_LE(r.lower_s, fastest) << "seed " << seed << " known " << above << " x the fastest";
      EXPECT_GT(r.children, 0);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
}

TEST(FlightTimeBound, ReportsItsProgressAndRefusesBadOptions) {
  const Problem p{random_instance(6, 40.0, 30.0, 5.0, 5.0, 1), 2.0, {}};
  FlightTimeBoundOptions o;
  o.samples = 2;
  o.node_seconds = 0.2;
  o.deadline = Deadline::after(1.5);
  int calls = 0;
  o.progress = [&](const FlightTimeProgress& q) {
    ++calls;
    EXPECT_GE(q.elapsed_s, 0.0);
  };
  const FlightTimeBoundResult r = flight_time_bound(p, o);
  EXPECT_GE(calls, r.nodes);
  ASSERT_FALSE(r.history.empty());
  for (std::size_t k = 1; k < r.history.size(); ++k) {
    EXPECT_GE(r.history[k].lower_s, r.history[k - 1].lower_s);  // best-first: the bound never falls
    EXPECT_GE(r.history[k].elapsed_s, r.history[k - 1].elapsed_s);
  }
  EXPECT_DOUBLE_EQ(r.history.back().lower_s, r.lower_s);
  using Change = void (*)(FlightTimeBoundOptions&);
  for (const Change bad : {Change{[](FlightTimeBoundOptions& b) { b.samples = 0; }},
                           Change{[](FlightTimeBoundOptions& b) { b.node_seconds = 0.0; }},
                           Change{[](FlightTimeBoundOptions& b) { b.gap = 1.0; }},
                           Change{[](FlightTimeBoundOptions& b) { b.node_gap = -0.1; }},
                           Change{[](FlightTimeBoundOptions& b) { b.upper_s = -1.0; }}}) {
    FlightTimeBoundOptions b;
    bad(b);
    EXPECT_THROW(flight_time_bound(p, b), InputError);
  }
}

// Issue #37's 4-location instance (`survplan generate -n 4 --area 60x40 --altitude 0,0 --seed 102`, delta 0): the
// bound over all orders proves the fastest flight within 1 %. Before the tightened drift rows and the warm starts
// kept to their own sample count it stayed at the length bound, 23.70 s, 9 % below.
TEST(FlightTimeBound, IssueThirtySevensFourLocationsAreProvenWithinOnePercent) {
  const Problem p{points({Vec3(37.40228147, 39.96994832, 0), Vec3(37.77640468, 7.675573692, 0),
                          Vec3(4.475935161, 24.09826927, 0), Vec3(27.81643883, 35.12277024, 0)}),
                  0.0, {}};
  const double fastest = fastest_over_every_order(p);
  EXPECT_LT(fastest, 26.1);
  FlightTimeBoundOptions o;
  o.upper_s = fastest;
  o.deadline = Deadline::after(60.0);
  const FlightTimeBoundResult r = flight_time_bound(p, o);
  EXPECT_LE(r.lower_s, fastest);
  EXPECT_GE(r.lower_s, 0.99 * fastest) << r.stopped_by;
}

}  // namespace
}  // namespace survplan
