#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/bounds/cetsp_bound.hpp"
#include "survplan/model/instance_generator.hpp"
#include "survplan/flight/refine.hpp"
#include "survplan/system/error.hpp"
#include "survplan/bounds/tte_bound.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {
namespace {

std::string instances(const std::string& name) { return std::string(SURVPLAN_INSTANCES) + "/" + name; }

std::vector<Ball> random_balls(std::mt19937_64& rng, int n, bool three_d, bool depot_radius) {
  std::uniform_real_distribution<double> x(0.0, 50.0), r(0.0, 6.0);
  std::vector<Ball> balls;
  for (int i = 0; i < n; ++i)
    balls.push_back({Vec3(x(rng), x(rng), three_d ? x(rng) / 5.0 : 3.0), i == 0 && !depot_radius ? 0.0 : r(rng)});
  return balls;
}

Vec3 random_point_in(std::mt19937_64& rng, const Ball& b, bool three_d) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u;
  Vec3 d(g(rng), g(rng), three_d ? g(rng) : 0.0);
  return b.centre + b.radius * std::pow(u(rng), 1.0 / 3.0) * d / std::max(d.norm(), 1e-12);
}

TEST(OrderedTour, OutAndBackToOneDiskIsTwiceTheGap) {
  const OrderedTour t = shortest_ordered_tour({{Vec3(0, 0, 0), 0.0}, {Vec3(10, 0, 0), 2.0}});
  EXPECT_NEAR(t.length, 16.0, 1e-5);
  EXPECT_LE(t.lower_bound, 16.0);
  EXPECT_GE(t.lower_bound, 16.0 * (1 - 1e-6));
}

// The certificate must bound every tour in the order, however the solve went: random polygons in the balls and
// random multipliers never beat it, and the solved polygon is never longer than the best of many random ones.
TEST(OrderedTour, TheCertificateBoundsEveryTourInTheOrder) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const bool three_d = trial % 3 == 0, depot_radius = trial % 4 == 1;
    const auto balls = random_balls(rng, 2 + trial % 9, three_d, depot_radius);
    const OrderedTour t = shortest_ordered_tour(balls);
    ASSERT_EQ(t.points.size(), balls.size());
    for (std::size_t i = 0; i < balls.size(); ++i)
      EXPECT_LE((t.points[i] - balls[i].centre).norm(), balls[i].radius) << "trial " << trial << " ball " << i;
    EXPECT_NEAR(t.length, closed_polygon_length(t.points), 1e-9);
    EXPECT_LE(t.lower_bound, t.length);
    EXPECT_GE(t.lower_bound, t.length * (1 - 1e-6)) << "trial " << trial << ": the solve did not converge";
    for (int k = 0; k < 200; ++k) {
      std::vector<Vec3> p;
      for (const auto& b : balls) p.push_back(random_point_in(rng, b, three_d));
      EXPECT_LE(t.lower_bound, closed_polygon_length(p) + 1e-9) << "trial " << trial;
      std::vector<Vec3> u;
      std::normal_distribution<double> g;
      for (std::size_t i = 0; i < balls.size(); ++i) u.emplace_back(g(rng), g(rng), g(rng));
      EXPECT_LE(ordered_tour_dual_bound(balls, u), closed_polygon_length(p) + 1e-9) << "trial " << trial;
    }
  }
}

// Brute force over every visiting order (up to reversal) of small random instances.
TEST(CetspBound, AgreesWithEveryOrderTriedOnSmallInstances) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 3 + trial % 5;  // locations besides the depot
    const auto balls = random_balls(rng, n + 1, trial % 2 == 1, false);
    Problem problem;
    for (const auto& b : balls) problem.instance.locations.push_back(Location{b.centre, b.radius});
    problem.instance.locations[0].radius.reset();
    std::vector<std::size_t> rest(n);
    std::iota(rest.begin(), rest.end(), 1);
    double best = std::numeric_limits<double>::infinity();
    do {
      std::vector<Ball> in_order{balls[0]};
      for (const auto i : rest) in_order.push_back(balls[i]);
      best = std::min(best, shortest_ordered_tour(in_order).length);
    } while (std::next_permutation(rest.begin(), rest.end()));
    const CetspResult r = solve_cetsp(problem);
    EXPECT_TRUE(r.proven);
    EXPECT_LE(r.lower_bound, best * (1 + 1e-9)) << "trial " << trial;
    EXPECT_LE(r.upper_bound, best * (1 + 1.1e-6)) << "trial " << trial;
    EXPECT_GE(r.lower_bound, r.upper_bound * (1 - 1.1e-6));
    // The best tour meets every ball.
    Solution s;
    s.path = polygon_plan(problem, {r.order, r.points, r.upper_bound}).path;
    for (std::size_t i = 0; i < balls.size(); ++i)
      EXPECT_LE(s.path.closest_point(balls[i].centre).closest.distance, balls[i].radius + 1e-9) << "trial " << trial;
  }
}

TEST(CetspBound, ProvesThePublishedOptimaOfTheBenchmark) {
  for (const auto& [name, optimum] : {std::pair{"cetsp/concentricCircles1.txt", 53.158},
                                      std::pair{"cetsp/rotatingDiamonds1.txt", 32.389},
                                      std::pair{"cetsp/bubbles1.txt", 349.135}}) {
    Problem problem{read_instance(instances(name)), 0.0, {}};
    const CetspResult r = solve_cetsp(problem);
    EXPECT_TRUE(r.proven) << name;
    EXPECT_LE(r.lower_bound, optimum + 1e-3) << name;  // never above a published tour
    EXPECT_NEAR(r.upper_bound, optimum, 1e-3) << name;
  }
}

// The team and bonus files write their depot "//Depot: X, Y, Z" (issue #25); read in the plane, as the literature
// solves them, team1_100's best-known tour (Lei & Hao 2024) is proven optimal.
TEST(CetspBound, ReadsTheTeamFilesAndProvesTeam1InThePlane) {
  const Instance team = read_instance(instances("cetsp/team1_100.txt"));
  ASSERT_EQ(team.size(), 101u);
  EXPECT_EQ(team.depot(), Vec3(50, 10, 0));
  EXPECT_EQ(team.locations[1].radius, std::optional<double>(9.0));
  EXPECT_EQ(read_instance(instances("cetsp/bonus1000.txt")).size(), 1001u);
  Problem planar{with_random_altitudes(team, 0.0, 0.0, 1), 0.0, {}};
  const CetspResult r = solve_cetsp(planar);
  EXPECT_TRUE(r.proven);
  EXPECT_LE(r.lower_bound, 307.337 + 1e-3);
  EXPECT_NEAR(r.upper_bound, 307.337, 1e-3);
}

// The open instances, read in the plane, under a short limit: the bound never rises above a published tour, and
// the best tour (the heuristic's, then the search's) is never below the bound (issue #25).
TEST(CetspBound, NeverAboveTheBestKnownToursOfTheOpenInstances) {
  for (const auto& [name, best_known] : {std::pair{"cetsp/concentricCircles5.txt", 632.977},
                                         std::pair{"cetsp/team3_300.txt", 461.889},
                                         std::pair{"cetsp/bonus1000.txt", 375.664}}) {
    const Problem planar{with_random_altitudes(read_instance(instances(name)), 0.0, 0.0, 1), 0.0, {}};
    CetspOptions o;
    o.deadline = Deadline::after(1.0);
    const CetspResult r = solve_cetsp(planar, o);
    EXPECT_LE(r.lower_bound, best_known + 1e-3) << name;
    EXPECT_GE(r.upper_bound, best_known - 0.01) << name;  // bonus1000's best tour here is 375.656
    EXPECT_LE(r.lower_bound, r.upper_bound) << name;
    EXPECT_GT(r.lower_bound, 0.5 * best_known) << name;
  }
}

TEST(CetspBound, PointsAreTheExactEuclideanTsp) {
  Problem problem{read_instance(instances("paper22-2d.txt")), 0.0, {}};
  const CetspResult r = solve_cetsp(problem);
  EXPECT_TRUE(r.exact_tsp && r.proven);
  EXPECT_NEAR(r.lower_bound, 261.7056, 1e-3);
}

TEST(TteBound, RestToRestTimeIsTheBangBangProfile) {
  EXPECT_DOUBLE_EQ(rest_to_rest_time(100.0, 5.0, 2.0), 20.0 + 2.5);  // cruises: 12.5 m of speeding up and down
  EXPECT_DOUBLE_EQ(rest_to_rest_time(8.0, 5.0, 2.0), 4.0);           // never reaches 5 m/s: 2 sqrt(8 / 2)
  EXPECT_DOUBLE_EQ(rest_to_rest_time(12.5, 5.0, 2.0), 5.0);          // both formulas meet at v^2 / a
  EXPECT_EQ(rest_to_rest_time(0.0, 5.0, 2.0), 0.0);
}

TEST(TteBound, ClimbingToAHighLocationAndBackTakesTwoVerticalMoves) {
  Problem problem;
  problem.instance.locations = {Location{Vec3(0, 0, 0), std::nullopt}, Location{Vec3(1, 0, 10), std::nullopt}};
  problem.delta = 1.0;
  const TteBound b = tte_lower_bound(problem, 0.0);
  EXPECT_DOUBLE_EQ(b.vertical_s, 2.0 * (9.0 / 1.0 + 1.0));  // up 9 m and down again at 1 m/s, 1 m/s^2
  EXPECT_DOUBLE_EQ(b.tte_s, b.vertical_s);
}

// The sanitizer build checks a part of the heavier tests; the release suite runs them whole.
#ifdef SURVPLAN_SANITIZED
constexpr bool kWhole = false;
#else
constexpr bool kWhole = true;
#endif

// No solver's verified tour is faster than the bound, in 2D and 3D.
TEST(TteBound, NoSolverBeatsIt) {
  for (const char* name : {"paper22-2d.txt", "paper22-3d.txt"}) {
    for (double delta : {0.0, 2.5, 5.0}) {
      if (!kWhole && delta != 2.5) continue;
      Problem problem{read_instance(instances(name)), delta, {}};
      CetspOptions flat;
      flat.horizontal = true;
      const double bound = tte_lower_bound(problem, solve_cetsp(problem, flat).lower_bound).tte_s;
      for (const char* solver : {"som-bezier", "aa", "stop-and-go"}) {
        SolverOptions options;
        if (std::string(solver) == "aa") options.params.emplace("rho", std::string("2"));
        const SolverResult r = make_solver(solver)->solve(problem, options);
        ASSERT_TRUE(r.stats.feasible) << solver << " " << name << " " << r.stats.message;
        EXPECT_LE(bound, r.solution.tte_s) << solver << " on " << name << " at delta " << delta;
      }
    }
  }
}

TEST(StopAndGo, FliesTheNeighbourhoodPolygonAndPassesTheVerifier) {
  for (const char* name : {"paper22-2d.txt", "paper22-3d.txt", "cetsp/concentricCircles1.txt", "cetsp/bubbles1.txt"}) {
    Problem problem{read_instance(instances(name)), 2.5, {}};
    const SolverResult r = make_solver("stop-and-go")->solve(problem, {});
    EXPECT_TRUE(r.stats.feasible) << name << ": " << r.stats.message;
    const NeighbourhoodPolygon p = neighbourhood_polygon(problem);
    EXPECT_NEAR(r.solution.length_m, p.length, 1e-6) << name;
    EXPECT_EQ(r.solution.sequence.size(), problem.instance.size());
  }
}


// The time-optimal reference keeps the order, is verified, and is never slower than its input.
TEST(Refine, KeepsTheOrderAndIsFasterAndVerifiedIn2DAnd3D) {
  for (const char* name : {"paper22-2d.txt", "paper22-3d.txt"}) {
    if (!kWhole && std::string(name) == "paper22-3d.txt") continue;
    Problem problem{read_instance(instances(name)), 2.5, {}};
    SolverOptions options;
    options.seed = 2;
    const SolverResult som = make_solver("som-bezier")->solve(problem, options);
    ASSERT_TRUE(som.stats.feasible);
    RefineOptions fast;
    fast.rounds = 1;
    const RefineResult r = refine(problem, som.solution, fast);
    EXPECT_EQ(r.solution.sequence, som.solution.sequence) << name;
    EXPECT_LE(r.solution.tte_s, som.solution.tte_s) << name;
    EXPECT_TRUE(verify(problem, r.solution).ok()) << name;
    if (std::string(name) == "paper22-2d.txt") {
      EXPECT_TRUE(r.improved) << r.message;
      EXPECT_LT(r.solution.tte_s, 0.99 * som.solution.tte_s) << "a 2D SOM-Bezier tour has at least 1 % to gain";
    }
    // Refining the result again never makes it slower.
    EXPECT_LE(refine(problem, r.solution, fast).solution.tte_s, r.solution.tte_s) << name;
  }
}

TEST(Refine, AtItsDeadlineItReturnsTheInputUnchanged) {
  Problem problem{read_instance(instances("paper22-2d.txt")), 5.0, {}};
  const SolverResult som = make_solver("som-bezier")->solve(problem, {});
  RefineOptions none;
  none.deadline = Deadline::after(0.0);
  const RefineResult r = refine(problem, som.solution, none);
  EXPECT_FALSE(r.improved);
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.solution.tte_s, som.solution.tte_s);
  Solution no_sequence = som.solution;
  no_sequence.sequence.clear();
  EXPECT_THROW(refine(problem, no_sequence), InputError);
}

}  // namespace
}  // namespace survplan
