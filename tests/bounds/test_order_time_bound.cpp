// bounds/src/order_time_bound.cpp: the certified flight time of a visiting order.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <optional>
#include <random>
#include <string>

#include "survplan/baselines/flight_sketch.hpp"
#include "survplan/bounds/order_time_bound.hpp"
#include "survplan/flight/refine.hpp"
#include "survplan/bounds/tte_bound.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/instance_generator.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {
namespace {

Instance points(std::vector<Vec3> xs) {
  Instance inst;
  for (const Vec3& x : xs) inst.locations.push_back({x, std::nullopt});
  return inst;
}

// Out to one location d away and back, at rest at the depot: accelerating half way and braking the other half each
// way (the speed limit never binds at d = 4 m), 4 sqrt(d / a) in all. The relaxation is exact here.
TEST(OrderTimeBound, OutAndBackToOneLocationIsTheRestToRestTime) {
  const Problem p{points({Vec3(0, 0, 5), Vec3(4, 0, 5)}), 0.0, {}};
  const double exact = 4.0 * std::sqrt(4.0 / p.limits.a_horiz);
  OrderTimeBoundOptions o;
  o.upper_s = 2.0 * exact;  // loose: the decomposition, not the upper bound, must find it
  o.samples = 4;
  const OrderTimeBound b = order_time_bound(p, {0, 1}, o);
  EXPECT_LE(b.lower_s, exact * (1.0 + 1e-9));
  EXPECT_GE(b.lower_s, 0.99 * exact) << b.lps << " LPs";
  // Climbing 0.8 m instead, on the vertical limits (a_vert = 1; the peak speed 0.89 m/s stays below v_vert).
  const Problem up{points({Vec3(0, 0, 5), Vec3(0, 0, 5.8)}), 0.0, {}};
  const double climb = 4.0 * std::sqrt(0.8 / up.limits.a_vert);
  o.upper_s = 2.0 * climb;
  const OrderTimeBound c = order_time_bound(up, {0, 1}, o);
  EXPECT_LE(c.lower_s, climb * (1.0 + 1e-9));
  EXPECT_GE(c.lower_s, 0.99 * climb) << c.lps << " LPs";
}

// The same at distances whose best durations fall between the certification's grid points: the relaxation is exact
// there, so a search over the durations that takes a range's bound from the wrong end (or stops at a grid value)
// lands above the truth somewhere (issue #35, finding 12: the mutation check's survivor).
TEST(OrderTimeBound, OutAndBackAtManyDistancesNeverPassesTheTruth) {
  OrderTimeBoundOptions o;
  o.samples = 4;
  for (const double d : {1.3, 4.9, 9.5}) {
    const Problem p{points({Vec3(0, 0, 5), Vec3(d, 0, 5)}), 0.0, {}};
    const double exact = 4.0 * std::sqrt(d / p.limits.a_horiz);  // the speed limit never binds below 12.5 m
    o.upper_s = 3.0 * exact;
    o.deadline = Deadline::after(5.0);
    const OrderTimeBound b = order_time_bound(p, {0, 1}, o);
    EXPECT_LE(b.lower_s, exact * (1.0 + 1e-9)) << "d = " << d;
    EXPECT_GE(b.lower_s, 0.95 * exact) << "d = " << d;
  }
}

// Where the speed limit binds, the truth is accelerate, cruise and brake each way. Vertically the order's length
// bound gives it exactly; horizontally the relaxation sees the speed limit at its samples only, so it lies below
// the truth, but above the time without the speed limit and above the length bound.
TEST(OrderTimeBound, OutAndBackAtTheSpeedLimit) {
  const VehicleLimits l{};
  OrderTimeBoundOptions o;
  o.upper_s = 40.0;
  const Problem far{points({Vec3(0, 0, 5), Vec3(30, 0, 5)}), 0.0, l};
  const double truth = 2.0 * rest_to_rest_time(30.0, l.v_horiz, l.a_horiz);
  const double b = order_time_bound(far, {0, 1}, o).lower_s;
  EXPECT_LE(b, truth);
  EXPECT_GE(b, 0.93 * truth);  // it sees the speed limit at every sample: 15.99 s with 8 a leg
  EXPECT_GT(b, 2.0 * std::sqrt(4.0 * 30.0 / l.a_horiz));  // the time without the speed limit, 15.49 s
  EXPECT_GT(b, 60.0 / l.v_horiz + l.v_horiz / l.a_horiz);  // section 2's bound of a 60 m closed tour
  const Problem high{points({Vec3(0, 0, 5), Vec3(0, 0, 9)}), 0.0, l};
  EXPECT_NEAR(order_time_bound(high, {0, 1}, o).lower_s, 2.0 * rest_to_rest_time(4.0, l.v_vert, l.a_vert), 1e-6);
}

// Never above a verified tour in its own order: every solver's, and refine's, on random 2D and 3D instances and
// other limits. The known flight time given to the bound is three times the tour's: the bound returns at most that
// value, so the tour's own TTE would make `bound <= TTE` hold by construction (issue #35, finding 12).
TEST(OrderTimeBound, NoVerifiedTourInItsOrderIsFaster) {
  int checked = 0;
  for (const std::uint64_t seed : {1u, 2u}) {
    for (const double climb : {0.0, 6.0}) {
      const Instance inst = random_instance(6, 40.0, 30.0, 5.0, 5.0 + climb, seed);
      for (const VehicleLimits& limits : {VehicleLimits{}, VehicleLimits{3.0, 1.0, 2.0, 0.5}}) {
        const Problem p{inst, 2.0, limits};
        for (const char* solver : {"som-bezier", "stop-and-go", "lio"}) {
          SolverOptions options;
          options.seed = seed;
          if (std::string(solver) == "lio") options.params.insert_or_assign("rho", std::string(1, '3'));
          const SolverResult r = make_solver(solver)->solve(p, options);
          if (!r.stats.feasible) continue;
          OrderTimeBoundOptions o;
          o.upper_s = 3.0 * r.solution.tte_s;
          o.max_rounds = 8;
          o.samples = 2;
          o.deadline = Deadline::after(0.5);  // the bound holds whenever it stops
          const OrderTimeBound b = order_time_bound(p, r.solution.sequence, o);
          EXPECT_LE(b.lower_s, r.solution.tte_s) << solver << " seed " << seed << " climb " << climb;
          EXPECT_GT(b.lower_s, 0.0);
          ++checked;
          if (std::string(solver) != "stop-and-go") continue;
          const RefineResult refined = refine(p, r.solution, {0.3, 1e-3, 2, {}});
          if (!refined.improved) continue;
          o.upper_s = std::nullopt;
          o.deadline = Deadline::after(0.5);  // a fresh one: the first has expired
          const OrderTimeBound again = order_time_bound(p, refined.solution.sequence, o);
          EXPECT_GT(again.lps, 0u);  // it ran: an expired deadline would certify nothing new
          EXPECT_LE(again.lower_s, refined.solution.tte_s) << seed;
        }
      }
    }
  }
  EXPECT_GT(checked, 15);
}

// A start from a neighbouring order: still a bound whatever it starts from, and the insertion keeps every leg's
// columns but the split one's.
TEST(OrderTimeBound, AWarmStartStaysABoundAndMapsItsLegs) {
  const Problem p{points({Vec3(0, 0, 5), Vec3(12, 0, 5), Vec3(12, 9, 5), Vec3(0, 9, 5)}), 1.0, {}};
  OrderTimeBoundOptions o;
  o.samples = 2;
  o.upper_s = 40.0;
#ifdef SURVPLAN_SANITIZED
  o.gap = 1e-2;  // 40 times slower there: the same code paths, fewer column-generation rounds
#endif
  const OrderTimeBound three = order_time_bound(p, {0, 1, 3}, o);
  ASSERT_EQ(three.warm.multipliers.size(), 4u);
  ASSERT_EQ(three.warm.columns.size(), 3u);
  for (const auto& leg : three.warm.columns) EXPECT_FALSE(leg.empty());
  const OrderTimeWarmStart start = warm_start_with_insertion(three.warm, 2);  // 0 1 [2] 3
  ASSERT_EQ(start.multipliers.size(), 5u);
  ASSERT_EQ(start.columns.size(), 4u);
  EXPECT_EQ(start.columns[0].size(), three.warm.columns[0].size());
  EXPECT_TRUE(start.columns[1].empty() && start.columns[2].empty());
  EXPECT_EQ(start.columns[3].size(), three.warm.columns[2].size());
  EXPECT_EQ(start.multipliers[3], three.warm.multipliers[2]);
  EXPECT_THROW(warm_start_with_insertion(three.warm, 0), InputError);
  EXPECT_THROW(warm_start_with_insertion(three.warm, 4), InputError);
  o.warm = &start;
  const OrderTimeBound warm = order_time_bound(p, {0, 1, 2, 3}, o);
  o.warm = nullptr;
  const OrderTimeBound cold = order_time_bound(p, {0, 1, 2, 3}, o);
  // Both are bounds of the same order: neither above the other's known flight, and close to each other.
  EXPECT_LE(warm.lower_s, 40.0);
  EXPECT_NEAR(warm.lower_s, cold.lower_s, 0.02 * cold.lower_s);
  EXPECT_GE(warm.lower_s, three.lower_s * (1.0 - o.gap));  // one more ball: no faster (within the gap)
}

// Past its hard deadline, or beyond the LPs memory holds, nothing is solved and the bound is the legs' shortest
// durations or the length bound, and says so (issue #35, finding 7: 2 000 legs took 8.7 GB and over 120 s).
TEST(OrderTimeBound, CutShortItIsTheZeroMultipliersBoundAndSaysWhy) {
  const Problem p{random_instance(8, 60.0, 40.0, 5.0, 5.0, 3), 1.0, {}};
  const SolverResult r = make_solver("stop-and-go")->solve(p, {});
  ASSERT_TRUE(r.stats.feasible);
  OrderTimeBoundOptions o;
  o.upper_s = r.solution.tte_s;
  o.samples = 2;
  const OrderTimeBound full = order_time_bound(p, r.solution.sequence, o);
  EXPECT_TRUE(full.cut_short.empty());
  o.hard_deadline = Deadline::after(0.0);
  const OrderTimeBound cut = order_time_bound(p, r.solution.sequence, o);
  EXPECT_NE(cut.cut_short.find("time limit"), std::string::npos) << cut.cut_short;
  EXPECT_EQ(cut.lps, 0u);
  EXPECT_FALSE(cut.converged);
  EXPECT_GT(cut.lower_s, 0.0);
  EXPECT_LE(cut.lower_s, full.lower_s + 1e-9);  // weaker, and still below the flight
  // 500 legs under a loose known time: more grid LPs than fit; refused at once, whatever the time allows.
  const Problem big{random_instance(500, 600.0, 600.0, 5.0, 5.0, 2), 1.0, {}};
  std::vector<std::size_t> order(big.instance.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  OrderTimeBoundOptions loose;
  loose.upper_s = 1e5;
  const OrderTimeBound refused = order_time_bound(big, order, loose);
  EXPECT_NE(refused.cut_short.find("LPs"), std::string::npos) << refused.cut_short;
  EXPECT_EQ(refused.lps, 0u);
  EXPECT_GT(refused.lower_s, 0.0);
}

// The tiny set's tiny6 (`survplan generate -n 6 --area 60x40 --altitude 2,12 --seed 106`, delta 0) in its fastest
// order: the pricing grid's durations are 30 % apart, and the multipliers the master settled on made the legs
// faster between them, so the certified value lost 1 s of the estimate (32.87 s, 3.8 % below the flight). The
// certification's fastest durations joining the grid bring it within 1 %.
TEST(OrderTimeBound, TheLegsAreNotFasterBetweenTheGridsDurationsThanTheBoundSays) {
  const Problem p{points({Vec3(38.30969524, 38.7402891, 2), Vec3(16.0059761, 32.57063326, 3.448770934),
                          Vec3(32.54678351, 14.20766924, 7.513144057), Vec3(0.6352100581, 9.456380138, 7.626788848),
                          Vec3(39.68668073, 34.8236308, 10.50521784), Vec3(25.54283598, 4.335791549, 4.439799878)}),
                  0.0, {}};
  const std::optional<Solution> sketch = sketch_solution(p, {0, 1, 3, 5, 2, 4}, "sketch");
  ASSERT_TRUE(sketch);
  const RefineResult flown = refine(p, *sketch, {});
  ASSERT_TRUE(flown.improved) << flown.message;
  const double flight = flown.solution.tte_s;
  EXPECT_LT(flight, 34.2);
  OrderTimeBoundOptions o;
  o.upper_s = flight;
  o.gap = 1e-4;
  o.samples = 8;
  const OrderTimeBound b = order_time_bound(p, flown.solution.sequence, o);
  EXPECT_LE(b.lower_s, flight);
  EXPECT_GE(b.lower_s, 0.99 * flight) << "estimate " << b.estimate_s;
}

TEST(OrderTimeBound, ABadSequenceIsRefused) {
  const Problem p{points({Vec3(0, 0, 5), Vec3(4, 0, 5), Vec3(4, 4, 5)}), 0.0, {}};
  EXPECT_THROW(order_time_bound(p, {1, 0, 2}), InputError);
  EXPECT_THROW(order_time_bound(p, {0, 1, 1}), InputError);
  EXPECT_THROW(order_time_bound(p, {0, 3}), InputError);
}

}  // namespace
}  // namespace survplan
