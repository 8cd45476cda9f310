// refine's exact flight: each leg's duration freed by Ipopt (flight/src/exact_flight.cpp), against optima known
// without it.
#include <gtest/gtest.h>

#include "survplan/baselines/flight_sketch.hpp"
#include "survplan/flight/refine.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/model/instance_generator.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {
namespace {

Instance points(const std::vector<Vec3>& at) {
  Instance i;
  i.name = "points";
  for (const Vec3& p : at) i.locations.push_back({p, std::nullopt});
  return i;
}

RefineResult refined(const Problem& problem, RefineOptions options = {}, const char* from = "stop-and-go") {
  const SolverResult start = make_solver(from)->solve(problem, {});
  EXPECT_TRUE(start.stats.feasible) << start.stats.message;
  return refine(problem, start.solution, options);
}

RefineOptions equal_pieces() {
  RefineOptions o;
  o.exact = false;
  return o;
}

// 20 m out and back at 5 m/s and 2 m/s^2, passing a location 2 m out: two rest-to-rest legs of 2.5 s accelerating,
// 1.5 s at full speed and 2.5 s braking, 13 s in all. The location splits the first leg at 1.41 s, which no whole
// number of equal pieces hits. (From SOM-Bézier's curved tour: stop-and-go's polygon is already that optimum.)
TEST(ExactFlight, AStraightOutAndBackTakesItsAnalyticOptimum) {
  const Problem problem{points({{0, 0, 0}, {2, 0, 0}, {20, 0, 0}}), 0.0, {}};
  const RefineResult exact = refined(problem, {}, "som-bezier"), equal = refined(problem, equal_pieces(), "som-bezier");
  ASSERT_TRUE(exact.improved) << exact.message;
  EXPECT_TRUE(verify(problem, exact.solution).ok());
  EXPECT_NEAR(exact.solution.tte_s, 13.0, 13.0 * 2e-3);
  EXPECT_GE(exact.solution.tte_s, 13.0 * (1.0 - 1e-3)) << "faster than the optimum: the limits are broken";
  EXPECT_GT(exact.exact_iterations, 0);
  EXPECT_LE(exact.solution.tte_s, equal.solution.tte_s);
}

// Issue #37's order: `survplan generate -n 4 --area 60x40 --altitude 0,0 --seed 102`, delta 0, limits 5, 2. refine's
// equal pieces flew it in 27.3-27.5 s; a transcription of piecewise-constant accelerations with free durations,
// written outside the project, in 26.06 s.
TEST(ExactFlight, IssueThirtySevensOrderIsAsFastAsTheIndependentTranscription) {
  const Problem problem{points({{37.40228147, 39.96994832, 0}, {37.77640468, 7.675573692, 0},
                                {4.475935161, 24.09826927, 0}, {27.81643883, 35.12277024, 0}}),
                        0.0, {}};
  const RefineResult exact = refined(problem), equal = refined(problem, equal_pieces());
  ASSERT_TRUE(exact.improved) << exact.message;
  EXPECT_TRUE(verify(problem, exact.solution).ok());
  EXPECT_LE(exact.solution.tte_s, 26.06);
  EXPECT_GT(equal.solution.tte_s, 27.0) << "the equal pieces' flight was 27.3-27.5 s: the exact stage is what gains";
  EXPECT_EQ(exact.solution.sequence, equal.solution.sequence);
  // Finer pieces converge: four times as many gain little more.
  RefineOptions finer;
  finer.split = 4;
  const RefineResult fine = refined(problem, finer);
  EXPECT_LE(fine.solution.tte_s, exact.solution.tte_s + 1e-9);
  EXPECT_GT(fine.solution.tte_s, exact.solution.tte_s * (1.0 - 2e-3));
}

// In 3D, with the visits free in their balls, and from a depot with a radius of its own (its visit free too, the
// tour closed where it starts): verified and never slower than the equal pieces.
TEST(ExactFlight, BallsIn3DAndADepotOfItsOwnRadiusAreKept) {
  for (const bool depot_radius : {false, true}) {
    Instance instance = random_instance(6, 40.0, 30.0, 2.0, 12.0, 7);
    if (depot_radius) instance.locations[0].radius = 1.5;
    const Problem problem{instance, 2.0, {}};
    const RefineResult exact = refined(problem), equal = refined(problem, equal_pieces());
    ASSERT_TRUE(exact.improved) << exact.message;
    const VerificationReport report = verify(problem, exact.solution);
    EXPECT_TRUE(report.ok()) << (report.ok() ? "" : report.violations.front());
    EXPECT_LE(exact.solution.tte_s, equal.solution.tte_s) << depot_radius;
    EXPECT_LT(exact.solution.tte_s, equal.solution.tte_s * (1.0 - 1e-3)) << "6 free legs gain something";
  }
}

// The tiny set's tiny19 (`survplan generate -n 7 --area 60x40 --altitude 0,0 --seed 119`, delta 2 m), order
// 0-1-2-3-6-5-4 from its sketch: the cut program's flight is 12 times slower than the sketch (506 s against 42.2 s),
// its visits' timing off. From it, the exact stage settled at 40.51 s, 5.3 % above the 4x finer flight (38.47 s);
// it now cuts each piece in four first there and reaches that flight.
TEST(ExactFlight, FromACutFlightSlowerThanItsInputItStillReachesTheFinerFlight) {
  const Problem problem{random_instance(7, 60.0, 40.0, 0.0, 0.0, 119), 2.0, {}};
  const auto sketch = sketch_solution(problem, {0, 1, 2, 3, 6, 5, 4}, "sketch");
  ASSERT_TRUE(sketch);
  const RefineResult exact = refine(problem, *sketch);
  ASSERT_TRUE(exact.improved) << exact.message;
  EXPECT_TRUE(verify(problem, exact.solution).ok());
  EXPECT_LT(exact.solution.tte_s, 38.47 * (1.0 + 5e-3));
  EXPECT_GT(exact.solution.tte_s, 38.0);
}

TEST(ExactFlight, TheSplitIsChecked) {
  const Problem problem{points({{0, 0, 0}, {10, 0, 0}}), 0.0, {}};
  RefineOptions bad;
  bad.split = 0;
  EXPECT_THROW(refined(problem, bad), InputError);
  bad.split = kMaxRefineSplit + 1;
  EXPECT_THROW(refined(problem, bad), InputError);
}

}  // namespace
}  // namespace survplan
