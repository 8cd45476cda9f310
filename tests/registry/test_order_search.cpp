// registry/src/order_search.cpp: the planner `order-search`, orders searched for flight time and flown by refine.
#include <gtest/gtest.h>

#include <string>

#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/bounds/tte_bound.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {
namespace {

Problem paper(double delta) { return {read_instance(std::string(SURVPLAN_INSTANCES) + "/paper22-2d.txt"), delta, {}}; }

// Without starts and passes it is the shortest tour's order flown: that order, faster than stop-and-go flies it.
TEST(OrderSearch, AloneItFliesTheShortestToursOrder) {
  const Problem p = paper(5.0);
  SolverOptions options;
  options.params = {{"starts", "0"}, {"passes", "0"}, {"rounds", "3"}};
  const SolverResult r = require_solver("order-search", "test")->solve(p, options);
  const SolverResult base = require_solver("stop-and-go", "test")->solve(p, {});
  ASSERT_TRUE(r.stats.feasible) << r.stats.message;
  EXPECT_EQ(r.solution.sequence, base.solution.sequence);
  EXPECT_LT(r.solution.tte_s, 0.75 * base.solution.tte_s) << "the order flown, not stopped at every corner";
  EXPECT_TRUE(verify(p, r.solution).ok());
}

// Order-search on paper22 at delta 5 m with one start, one pass and `screen`, against SOM-Bezier's tour of the same
// seed: verified and faster (it flies SOM-Bezier's tours among its candidates and keeps the fastest). Returns it.
SolverResult verified_and_faster_than_som_bezier(const std::string& screen) {
  const Problem p = paper(5.0);
  SolverOptions options;
  options.seed = 3;
  options.params = {{"starts", "1"}, {"passes", "1"}, {"flown", "1"}, {"rounds", "3"}, {"screen", screen}};
  const SolverResult r = require_solver("order-search", "test")->solve(p, options);
  SolverOptions som_options;
  som_options.seed = 3;
  const SolverResult som = require_solver("som-bezier", "test")->solve(p, som_options);
  EXPECT_TRUE(r.stats.feasible) << r.stats.message;
  EXPECT_TRUE(verify(p, r.solution).ok());
  EXPECT_LT(r.solution.tte_s, som.solution.tte_s);
  return r;
}

// Screening by coarse refines (the default); the same seed gives the same tour.
TEST(OrderSearch, IsVerifiedAndFasterThanSomBezier) {
  const SolverResult r = verified_and_faster_than_som_bezier("coarse");
  EXPECT_EQ(verified_and_faster_than_som_bezier("coarse").solution.tte_s, r.solution.tte_s);
}

// Screening by the point-mass estimate (issue #37 part 2), its visit points free in their balls.
TEST(OrderSearch, ScreeningByThePointMassEstimateFindsAFasterFlight) { verified_and_faster_than_som_bezier("point-mass"); }

// Issue #35, finding 9: a location straight above the depot made order-search exit 1 ("not G1 ... tangents differ
// by 0 rad": its Catmull-Rom sketch of an out-and-back is no tour), and AA, LIO and the memetic algorithm exit 1
// with "every waypoint is at the depot" (a Dubins path between two poses at one point had no climb). Every solver
// flies it now, no faster than climbing and descending at rest to rest.
TEST(Solvers, EverySolverFliesALocationStraightAboveTheDepot) {
  Instance inst;
  inst.locations = {{Vec3(0, 0, 0), std::nullopt}, {Vec3(0, 0, 50), std::nullopt}};
  const Problem p{inst, 2.5, {}};
  for (const std::string& name : solver_names()) {
    if (name == "external") continue;  // it needs a program
    SolverOptions options;
    // The memetic algorithm uses what it is given (10 s by default). The others end by themselves: under a limit
    // a sanitized order-search spent it in refine's instrumented profile of its 320 pieces and, on a loaded
    // machine, returned too late to verify its tour (CI of stop 43).
    if (name == "memetic") options.time_limit_s = 2.0;
    const SolverResult r = require_solver(name, "test")->solve(p, options);
    ASSERT_TRUE(r.stats.feasible) << name << ": " << r.stats.message;
    EXPECT_TRUE(verify(p, r.solution).ok()) << name;
    EXPECT_GE(r.solution.tte_s, 2.0 * rest_to_rest_time(47.5, p.limits.v_vert, p.limits.a_vert) - 1e-6) << name;
  }
}

// Issue #35, finding 9: an instance the depot covers alone got "nothing to fly" from some solvers, a 7.7-s loop from
// SOM-Bezier. Every solver gives the same answer now, at once.
TEST(Solvers, AnInstanceTheDepotCoversGetsOneAnswerFromEverySolver) {
  Instance inst;
  inst.locations = {{Vec3(0, 0, 5), std::nullopt}, {Vec3(0.5, 0, 5), std::nullopt}, {Vec3(0, 1, 5), 3.0}};
  const Problem p{inst, 2.0, {}};
  for (const std::string& name : solver_names()) {
    if (name == "external") continue;  // it needs a program
    SolverOptions options;
    const SolverResult r = require_solver(name, "test")->solve(p, options);
    EXPECT_FALSE(r.stats.feasible) << name;
    EXPECT_EQ(r.stats.message, "every location is within its radius of the depot: there is no tour to fly") << name;
    EXPECT_LT(r.stats.wall_s, 0.5) << name;
  }
}

TEST(OrderSearch, ItsParametersAreTyped) {
  const auto search = require_solver("order-search", "test");
  EXPECT_THROW(search->read_parameters({{"flown", "0"}}), InputError);
  EXPECT_THROW(search->read_parameters({{"segment", "11"}}), InputError);
  EXPECT_THROW(search->read_parameters({{"sides", "3"}}), InputError);
  EXPECT_THROW(search->read_parameters({{"screen", "fast"}}), InputError);
  EXPECT_NO_THROW(search->read_parameters({{"starts", "0"}, {"passes", "10"}}));
}

}  // namespace
}  // namespace survplan
