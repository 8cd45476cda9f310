#include <gtest/gtest.h>

#include <numbers>

#include <cmath>
#include <random>

#include "survplan/baselines/dubins.hpp"
#include "survplan/system/error.hpp"

namespace survplan {
namespace {

double pose_error(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) + std::abs(std::remainder(a.heading - b.heading, 2 * std::numbers::pi));
}

TEST(Dubins, StraightAheadIsALine) {
  const DubinsGeometry g(5.0);
  EXPECT_NEAR(g.length({0, 0, 0}, {10, 0, 0}), 10.0, 1e-9);
  const auto segs = g.segments({0, 0, 0}, {10, 0, 0}, 5.0, 5.0);
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<LineSegment>(segs[0]));
}

TEST(Dubins, UTurnIsAHalfCircle) {
  const DubinsGeometry g(2.0);
  EXPECT_NEAR(g.length({0, 0, 0}, {0, 4, std::numbers::pi}), 2.0 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(g.length({0, 0, 0}, {0, -4, std::numbers::pi}), 2.0 * std::numbers::pi, 1e-9);
}

// Goals on the turning circle, a rounding error away from a pure arc: OMPL 1.5.2 can add a full turn there.
TEST(Dubins, PureArcsNeverGainAFullTurn) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(0.01, 2 * std::numbers::pi - 0.01), heading(-std::numbers::pi, std::numbers::pi), tiny(-1e-8, 1e-8);
  for (int k = 0; k < 20000; ++k) {
    const double rho = 0.5 + k % 7, phi = angle(rng), h = heading(rng);
    const Pose2 a{1.0, -2.0, h};
    const double side = k % 2 ? 1.0 : -1.0;  // left or right turn
    const double cx = a.x - side * rho * std::sin(h), cy = a.y + side * rho * std::cos(h);
    const double h2 = h + side * phi;
    const Pose2 b{cx + side * rho * std::sin(h2) + tiny(rng), cy - side * rho * std::cos(h2) + tiny(rng), h2 + tiny(rng)};
    const DubinsGeometry g(rho);
    ASSERT_NEAR(g.length(a, b), rho * phi, 1e-6) << "k=" << k << " rho=" << rho << " phi=" << phi;
    // The same goal a rounding error off the straight ray.
    const Pose2 ahead{a.x + 7.0 * std::cos(h) + tiny(rng), a.y + 7.0 * std::sin(h) + tiny(rng), h + tiny(rng)};
    ASSERT_NEAR(g.length(a, ahead), 7.0, 1e-6) << "k=" << k;
  }
}

TEST(Dubins, SegmentsReachTheGoalContinuouslyAndSmoothly) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> xy(-30, 30), heading(-std::numbers::pi, std::numbers::pi);
  for (int k = 0; k < 500; ++k) {
    const double rho = 1.0 + k % 5;
    const DubinsGeometry g(rho);
    const Pose2 a{xy(rng), xy(rng), heading(rng)}, b{xy(rng), xy(rng), heading(rng)};
    const DubinsWord w = g.word(a, b);
    ASSERT_LT(pose_error(DubinsGeometry::end_pose(a, w, rho), b), 1e-6) << k;
    EXPECT_GE(w.length(), std::hypot(b.x - a.x, b.y - a.y) - 1e-9);
    const auto segs = g.segments(a, b, 5.0, 9.0);
    ASSERT_FALSE(segs.empty());
    double total = 0.0;  // 3D length: the 4 m climb spread linearly over the horizontal length
    for (std::size_t i = 0; i < segs.size(); ++i) {
      total += length(segs[i]);
      if (i + 1 < segs.size()) {
        ASSERT_LT((end_point(segs[i]) - start_point(segs[i + 1])).norm(), 1e-9) << k;
        const Vec3 t1 = derivative(segs[i], 1.0), t2 = derivative(segs[i + 1], 0.0);
        ASSERT_LT((t1.head<2>().normalized() - t2.head<2>().normalized()).norm(), 1e-9) << k;
      }
    }
    EXPECT_NEAR(start_point(segs.front()).x(), a.x, 1e-9);
    EXPECT_NEAR(end_point(segs.back()).x(), b.x, 1e-6);
    EXPECT_NEAR(end_point(segs.back()).y(), b.y, 1e-6);
    EXPECT_NEAR(start_point(segs.front()).z(), 5.0, 1e-12);
    EXPECT_NEAR(end_point(segs.back()).z(), 9.0, 1e-9);
    // Horizontal length is the Dubins length; the climb is spread linearly over it.
    double horizontal = 0.0;
    for (const auto& s : segs) {
      const Vec3 d = end_point(s) - start_point(s);
      horizontal += std::holds_alternative<LineSegment>(s) ? d.head<2>().norm()
                                                           : std::abs(std::get<ArcSegment>(s).sweep) * rho;
    }
    EXPECT_NEAR(horizontal, w.length(), 1e-6);
    EXPECT_NEAR(total, std::hypot(w.length(), 4.0), 1e-6) << k;
  }
}

TEST(Dubins, EveryWordEndsExactlyOnTheGoal) {
  // Large radii against short distances (the Fig. 5 sweep: rho 12.5 m among locations 5-10 m apart) give long
  // words; OMPL's lengths then miss the goal by up to a few 1e-5 m, more than the verifier's gap tolerance.
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> xy(-12, 12), heading(-std::numbers::pi, std::numbers::pi);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double rho = k % 2 ? 12.5 : 5.0;
    const DubinsGeometry g(rho);
    const Pose2 a{xy(rng), xy(rng), heading(rng)}, b{xy(rng), xy(rng), heading(rng)};
    const auto segs = g.segments(a, b, 5.0, 5.0);
    const Vec3 end = end_point(segs.back());
    worst = std::max(worst, std::hypot(end.x() - b.x, end.y() - b.y));
    for (std::size_t i = 0; i + 1 < segs.size(); ++i)
      ASSERT_LT((end_point(segs[i]) - start_point(segs[i + 1])).norm(), 1e-9) << k;
  }
  EXPECT_LT(worst, 1e-9);
  // Cases found by a search of millions of adversarial pairs at rho = 12.5 m (a 100-s memetic run of Fig. 5 met one
  // with 2.1e-5 m, which the verifier rejected as a gap): near-opposite headings (OMPL's word ends 7.4e-6 m off),
  // a goal 1.8e-6 m outside the turning circle (a pure arc 2.4e-5 m short), a final arc of 7.6e-6 m, and the leg
  // of that memetic tour.
  const DubinsGeometry g(12.5);
  const std::vector<std::pair<Pose2, Pose2>> cases{
      {{2.0395402369870332, 1.119158644745486, -2.028987455061614},
       {-5.2003820042601987, -13.560406387440851, 1.112605102910432}},
      {{10.411747375094567, 13.35557384106481, 2.8850952638503804},
       {18.507426620192089, 36.935725617944335, -0.40493445018740182}},
      {{-11.976342167543869, 7.6755719077014426, -3.1398163855462742},
       {-8.7690255758837701, 32.251159042970002, -6.5445079237430948}},
      // The memetic run's leg: a long left arc, then 1.9 m of right turn that ended 2.1e-5 m beside the goal.
      {{27.5, 47.0, -0.09862501576311844 + std::numbers::pi / 2}, {10.0, 36.5, 0.8677338877683214 - std::numbers::pi / 2}}};
  for (const auto& [from, to] : cases) {
    const Vec3 end = end_point(g.segments(from, to, 5.0, 5.0).back());
    EXPECT_LT(std::hypot(end.x() - to.x, end.y() - to.y), 1e-9);
  }
  const Pose2 a = cases[0].first, b = cases[0].second;
  EXPECT_GT(pose_error(DubinsGeometry::end_pose(a, g.word(a, b), 12.5), b), 1e-6) << "OMPL has been fixed?";
}

TEST(Dubins, RejectsABadRadius) {
  EXPECT_THROW(DubinsGeometry(0.0), InputError);
  EXPECT_THROW(DubinsGeometry(-1.0), InputError);
  EXPECT_THROW(DubinsGeometry(std::nan("")), InputError);
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// OMPL 1.5.2 aborts on an assertion for goals whose RSR word starts with a turn a hair short of a full circle
// (found on dtspn-20-01-025-1 at rho = 0.25); the wrapper must answer instead.
TEST(Dubins, NeverLetsOmplAbort) {
  const DubinsGeometry g(0.25);
  const Pose2 a{12.534695488484571, 8.5576994650095752, -2.7025229467601002};
  const Pose2 b{9.4489574655010919, 7.158205239209348, 2.9713331367866735};
  const DubinsWord w = g.word(a, b);
  EXPECT_GT(w.length(), std::hypot(b.x - a.x, b.y - a.y));
  EXPECT_LT(std::abs(w.start_heading - a.heading), 1e-5);
  const Pose2 end = DubinsGeometry::end_pose(a, w, 0.25);
  EXPECT_LT(std::hypot(end.x - b.x, end.y - b.y), 1e-9);
  EXPECT_LT(std::abs(std::remainder(end.heading - b.heading, 2 * std::numbers::pi)), 1e-5);
  // Many random long paths with nearly full first turns.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 20000; ++k) {
    const Pose2 p{20 * u(rng), 20 * u(rng), std::numbers::pi * u(rng)}, q{20 * u(rng), 20 * u(rng), std::numbers::pi * u(rng)};
    ASSERT_GT(g.length(p, q), 0.0);
  }
}

}  // namespace
}  // namespace survplan
