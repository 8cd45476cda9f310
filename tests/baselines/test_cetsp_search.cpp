// baselines/src/cetsp_search.cpp: the close-enough TSP heuristic (issue #25, step 2).
#include <gtest/gtest.h>

#include <random>

#include "survplan/baselines/cetsp_search.hpp"
#include "survplan/bounds/cetsp_bound.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/instance_generator.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/formats/instance_file.hpp"

namespace survplan {
namespace {

std::string instances(const std::string& name) { return std::string(SURVPLAN_INSTANCES) + "/" + name; }

// The farthest any location is outside its ball from the closed polygon (negative: all inside).
double worst_miss(const Problem& problem, const NeighbourhoodPolygon& polygon) {
  double worst = -std::numeric_limits<double>::infinity();
  const std::size_t m = polygon.points.size();
  for (std::size_t i = 0; i < problem.instance.size(); ++i) {
    const Vec3& c = problem.instance.locations[i].position;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < m; ++k)
      nearest = std::min(nearest, closest_on_segment(c, polygon.points[k], polygon.points[(k + 1) % m]).distance);
    worst = std::max(worst, nearest - problem.radius(i));
  }
  return worst;
}

// The three smallest instances of Mennell's benchmark, whose optima are proven (Coutinho et al. 2016).
TEST(CetspSearch, ReachesTheProvenOptimaOfTheSmallBenchmark) {
  for (const auto& [name, optimum] : {std::pair{"cetsp/concentricCircles1.txt", 53.158},
                                      std::pair{"cetsp/rotatingDiamonds1.txt", 32.389},
                                      std::pair{"cetsp/bubbles1.txt", 349.135}}) {
    const Problem problem{read_instance(instances(name)), 0.0, {}};
    CetspSearchOptions o;
    o.iterations = 100;
    const CetspSearchResult r = cetsp_search(problem, o);
    EXPECT_NEAR(r.polygon.length, optimum, 1e-3) << name;
    EXPECT_LE(worst_miss(problem, r.polygon), 1e-6) << name;
    EXPECT_EQ(r.polygon.rows.front(), 0u);
    EXPECT_NEAR(r.polygon.length, closed_polygon_length(r.polygon.points), 1e-9 * optimum);
    EXPECT_LE(r.order_lower_bound, r.polygon.length + 1e-9);
    EXPECT_GE(r.order_lower_bound, r.polygon.length * (1.0 - 1e-6));
    ASSERT_FALSE(r.history.empty());
    for (std::size_t k = 1; k < r.history.size(); ++k) EXPECT_LT(r.history[k].second, r.history[k - 1].second);
  }
}

// On small random instances, planar and not, with overlapping balls: every ball met, never shorter than the
// certified optimum of the branch-and-bound, and equal to it (both within their tolerances).
TEST(CetspSearch, MeetsEveryBallAndFindsTheProvenOptimumOfSmallInstances) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 12; ++trial) {
    const bool planar = trial % 2 == 0;
    const Problem problem{random_instance(7, 40.0, 30.0, planar ? 5.0 : 0.0, planar ? 5.0 : 10.0, 100 + trial),
                          std::uniform_real_distribution<double>(1.0, 6.0)(rng), {}};
    CetspSearchOptions o;
    o.iterations = 60;
    o.seed = static_cast<std::uint64_t>(trial);
    const CetspSearchResult r = cetsp_search(problem, o);
    const CetspResult proven = solve_cetsp(problem);
    ASSERT_TRUE(proven.proven) << "trial " << trial;
    EXPECT_LE(worst_miss(problem, r.polygon), 1e-6) << "trial " << trial;
    EXPECT_GE(r.polygon.length, proven.lower_bound * (1.0 - 1e-6)) << "trial " << trial;
    EXPECT_NEAR(r.polygon.length, proven.upper_bound, 1e-5 * proven.upper_bound) << "trial " << trial;
  }
}

TEST(CetspSearch, OneSeedGivesOneTourAndBadOptionsAreRefused) {
  const Problem problem{read_instance(instances("paper22-2d.txt")), 2.5, {}};
  CetspSearchOptions o;
  o.iterations = 30;
  o.seed = 3;
  const CetspSearchResult a = cetsp_search(problem, o), b = cetsp_search(problem, o);
  EXPECT_EQ(a.polygon.rows, b.polygon.rows);
  EXPECT_EQ(a.polygon.length, b.polygon.length);
  o.ruin = 0.0;
  EXPECT_THROW(cetsp_search(problem, o), InputError);
  o.ruin = 0.2;
  o.threshold = 0.5;
  EXPECT_THROW(cetsp_search(problem, o), InputError);
  o.threshold = 0.001;
  o.bridge = 1.5;
  EXPECT_THROW(cetsp_search(problem, o), InputError);
  o.bridge = 0.25;
  // Restarts after every 5 perturbations without a better tour: counted, and every ball still met.
  o.threshold = 0.001;
  o.stall = 5;
  const CetspSearchResult restarted = cetsp_search(problem, o);
  EXPECT_GT(restarted.restarts, 0);
  EXPECT_LE(worst_miss(problem, restarted.polygon), 1e-6);
  // Everything within the depot's reach: the tour is the depot alone.
  const Problem around{read_instance(instances("paper22-2d.txt")), 1e4, {}};
  const CetspSearchResult none = cetsp_search(around, {});
  EXPECT_EQ(none.polygon.rows, std::vector<std::size_t>{0});
  EXPECT_EQ(none.polygon.length, 0.0);
}

// The solver: its tour flown stop-and-go is verified, and no longer than stop-and-go's length-only sequencing.
TEST(CetspSearch, TheSolverFliesItsTourVerified) {
  const Problem problem{read_instance(instances("paper22-2d.txt")), 2.5, {}};
  SolverOptions o;
  o.params = {{"iterations", "50"}};
  const SolverResult r = make_solver("cetsp")->solve(problem, o);
  ASSERT_TRUE(r.stats.feasible) << r.stats.message;
  EXPECT_TRUE(verify(problem, r.solution).ok());
  EXPECT_EQ(r.solution.sequence.size(), problem.instance.size());
  const SolverResult sequencing = make_solver("stop-and-go")->solve(problem, {});
  EXPECT_LE(r.solution.length_m, sequencing.solution.length_m + 1e-6);
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// A search that ends at its deadline returns a polygon no longer than the best tour it found (issue #38: the exact
// solve of the best order, cut short by the same deadline, gave bubbles5 2093 m where the search had 1040 m).
TEST(CetspSearch, EndingAtTheDeadlineKeepsItsBestTour) {
  const Problem problem{with_random_altitudes(read_instance(instances("cetsp/bubbles5.txt")), 0.0, 0.0, 1), 0.0, {}};
  CetspSearchOptions o;
  o.iterations = std::numeric_limits<long long>::max();
  o.deadline = Deadline::after(1.0);
  const CetspSearchResult r = cetsp_search(problem, o);
  ASSERT_FALSE(r.history.empty());
  EXPECT_LE(r.polygon.length, r.history.back().second * (1.0 + 1e-6));
  EXPECT_LE(worst_miss(problem, r.polygon), 1e-6);
  EXPECT_LT(r.polygon.length, 1.3 * 1035.32);  // the best known is 1035.32
}

// Only double bridges, nothing longer accepted and no restarts: on bubbles5 (best known 1035.32 m) 40 of them take
// seeds 1-2 from their first local optimum of 1103-1106 m to 1046-1050 m; a bridge that left the order as it was
// ends at 1089 and 1106 m, and single-ball ruins at 1098 and 1105 m.
TEST(CetspSearch, DoubleBridgesReachWhatRuinsAndRecreatesDoNot) {
  const Problem problem{with_random_altitudes(read_instance(instances("cetsp/bubbles5.txt")), 0.0, 0.0, 1), 0.0, {}};
  for (const std::uint64_t seed : {1, 2}) {
    CetspSearchOptions o;
    o.seed = seed, o.iterations = 40;
    o.bridge = 1.0, o.threshold = 0.0, o.stall = 0;
    const CetspSearchResult r = cetsp_search(problem, o);
    EXPECT_LT(r.polygon.length, 1.03 * 1035.32) << "seed " << seed;
    EXPECT_LE(worst_miss(problem, r.polygon), 1e-6) << "seed " << seed;
  }
}

// Stopped by its deadline only, the search's threshold does not depend on it: the same seed given twice the time
// makes every improvement the shorter run made, in order, and ends no longer (issue #38). (Before, the threshold
// fell with elapsed / budget, so a longer budget was another run.)
TEST(CetspSearch, TwiceTheTimeRepeatsTheShorterRunAndEndsNoLonger) {
  const Problem problem{with_random_altitudes(read_instance(instances("cetsp/bubbles5.txt")), 0.0, 0.0, 1), 0.0, {}};
  CetspSearchOptions o;
  o.iterations = std::numeric_limits<long long>::max();
  o.deadline = Deadline::after(0.75);
  const CetspSearchResult shorter = cetsp_search(problem, o);
  o.deadline = Deadline::after(1.5);
  const CetspSearchResult longer = cetsp_search(problem, o);
  ASSERT_GE(longer.history.size(), shorter.history.size());
  for (std::size_t k = 0; k < shorter.history.size(); ++k)
    EXPECT_EQ(longer.history[k].second, shorter.history[k].second) << "improvement " << k;
  EXPECT_LE(longer.polygon.length, shorter.polygon.length * (1.0 + 1e-9));
}

// Under a time limit the solver perturbs until the deadline unless the caller set `iterations` (issue #38: it
// stopped after 1000 perturbations, a fifth into a 60-s limit on the large instances), and its trace shows it.
TEST(CetspSolver, UsesTheTimeItIsGivenUnlessTheIterationsAreSet) {
  const Problem problem{read_instance(instances("cetsp/bubbles1.txt")), 0.0, {}};
  const auto cetsp = make_solver("cetsp");
  SolverOptions o;
  o.time_limit_s = 1.5;
  const SolverResult all = cetsp->solve(problem, o);
  ASSERT_TRUE(all.stats.feasible) << all.stats.message;
  EXPECT_GE(all.stats.wall_s, 1.0);  // 1000 perturbations of bubbles1 take about 0.5 s here
  o.params["iterations"] = "5";
  const SolverResult five = cetsp->solve(problem, o);
  ASSERT_TRUE(five.stats.feasible) << five.stats.message;
  EXPECT_LT(five.stats.wall_s, 1.0);
}

}  // namespace
}  // namespace survplan
