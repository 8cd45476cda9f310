#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include <cmath>

#include "random_cases.hpp"
#include "survplan/model/bezier.hpp"
#include "survplan/model/segment.hpp"

namespace survplan {
namespace {

TEST(Bezier, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> tau(0.01, 0.99);
  const double h = 1e-5;
  for (int k = 0; k < test::case_count(500); ++k) {
    const CubicBezier c = test::random_curve(rng, false);
    const double t = tau(rng);
    const Vec3 d1 = (c.position(t + h) - c.position(t - h)) / (2 * h);
    const Vec3 d2 = (c.derivative(t + h) - c.derivative(t - h)) / (2 * h);
    ASSERT_LT((d1 - c.derivative(t)).norm(), 1e-6 * (1 + d1.norm())) << test::describe(c) << " t=" << t;
    ASSERT_LT((d2 - c.derivative2(t)).norm(), 1e-6 * (1 + d2.norm())) << test::describe(c) << " t=" << t;
  }
}

TEST(Bezier, EndpointsAndTangentsAreTheControlPolygon) {
  const CubicBezier c{{Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(3, 2, 1), Vec3(4, 0, 1)}};
  EXPECT_EQ(c.position(0.0), c.b[0]);
  EXPECT_EQ(c.position(1.0), c.b[3]);
  EXPECT_LT((c.derivative(0.0) - 3.0 * (c.b[1] - c.b[0])).norm(), 1e-14);
  EXPECT_LT((c.derivative(1.0) - 3.0 * (c.b[3] - c.b[2])).norm(), 1e-14);
}

// kappa_h from the turning rate of the horizontal tangent, d(heading)/d(arc length), by finite differences.
TEST(Bezier, HorizontalCurvatureMatchesNumericTurningRate) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> tau(0.05, 0.95);
  const double h = 1e-6;
  int checked = 0;
  for (int k = 0; k < test::case_count(500); ++k) {
    const CubicBezier c = test::random_curve(rng, false);
    const double t = tau(rng);
    auto heading = [&](double u) {
      const Vec3 d = c.derivative(u);
      return std::atan2(d.y(), d.x());
    };
    const Vec3 d = c.derivative(t);
    const double speed = std::hypot(d.x(), d.y());
    if (speed < 1e-2) continue;
    double dh = heading(t + h) - heading(t - h);
    dh = std::remainder(dh, 2 * std::numbers::pi);
    const double numeric = std::abs(dh / (2 * h)) / speed;
    const double closed = c.horizontal_curvature(t);
    ASSERT_NEAR(closed, numeric, 1e-5 * (1 + numeric)) << test::describe(c) << " t=" << t;
    ++checked;
  }
  EXPECT_GT(checked, test::case_count(500) / 2);
}

TEST(Bezier, CurvatureOfACircleApproximation) {
  // The classic quarter circle of radius 10: its radius is within 0.03 % of 10, its curvature within 2.5 %.
  const double k = 4.0 / 3.0 * (std::sqrt(2.0) - 1.0), r = 10.0;
  const CubicBezier c{{Vec3(r, 0, 0), Vec3(r, k * r, 0), Vec3(k * r, r, 0), Vec3(0, r, 0)}};
  for (double t = 0; t <= 1.0; t += 0.05) EXPECT_NEAR(c.horizontal_curvature(t), 0.1, 0.1 * 0.025);
}

TEST(Bezier, SplitReproducesTheCurve) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> tau(0.0, 1.0);
  for (int k = 0; k < test::case_count(300); ++k) {
    const CubicBezier c = test::random_curve(rng, false);
    const double s = tau(rng);
    const auto [left, right] = c.split(s);
    for (double u = 0; u <= 1.0; u += 0.125) {
      ASSERT_LT((left.position(u) - c.position(s * u)).norm(), 1e-10) << test::describe(c) << " s=" << s;
      ASSERT_LT((right.position(u) - c.position(s + (1 - s) * u)).norm(), 1e-10) << test::describe(c);
    }
  }
}

TEST(Bezier, ClosestPointIsNeverFartherThanDenseSampling) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> q(-30.0, 30.0);
  for (int k = 0; k < test::case_count(300); ++k) {
    const CubicBezier c = test::random_curve(rng, k % 2 == 0);
    const Vec3 p(q(rng), q(rng), q(rng) / 3);
    const ClosestPoint cp = closest_point(c, p);
    ASSERT_NEAR(cp.distance, (c.position(cp.tau) - p).norm(), 1e-12);
    double dense = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 20000; ++i) dense = std::min(dense, (c.position(i / 20000.0) - p).norm());
    ASSERT_LE(cp.distance, dense + 1e-9) << test::describe(c) << " q=" << p.transpose();
    ASSERT_LE(distance_lower_bound(c, p), cp.distance + 1e-12);
  }
}

TEST(Bezier, ClosestPointOnAStraightCurveIsTheProjection) {
  const CubicBezier c{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)}};
  const ClosestPoint cp = closest_point(c, Vec3(1.7, 2.0, 0.0));
  EXPECT_NEAR(cp.point.x(), 1.7, 1e-12);
  EXPECT_NEAR(cp.distance, 2.0, 1e-12);
}

TEST(Bezier, LengthMatchesAFinePolyline) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 50; ++k) {
    const CubicBezier c = test::random_curve(rng, false);
    double poly = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) poly += (c.position((i + 1.0) / n) - c.position(1.0 * i / n)).norm();
    ASSERT_NEAR(c.length(), poly, 1e-7 * poly) << test::describe(c);
  }
}

TEST(Bezier, NeuronParameterisationIsG1) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-3.0, 3.0), l(0.5, 10.0);
  for (int k = 0; k < 100; ++k) {
    Neuron a{Vec3(u(rng), u(rng), u(rng)), u(rng), u(rng) / 3, l(rng), l(rng)};
    Neuron b{Vec3(10 + u(rng), u(rng), u(rng)), u(rng), u(rng) / 3, l(rng), l(rng)};
    Neuron c{Vec3(20 + u(rng), u(rng), u(rng)), u(rng), u(rng) / 3, l(rng), l(rng)};
    const CubicBezier ab = curve_between(a, b), bc = curve_between(b, c);
    ASSERT_EQ(ab.end(), bc.start());
    const Vec3 t1 = ab.derivative(1.0).normalized(), t2 = bc.derivative(0.0).normalized();
    ASSERT_LT((t1 - t2).norm(), 1e-12);
    ASSERT_LT((t1 - heading_direction(b.theta, b.psi)).norm(), 1e-12);
    ASSERT_NEAR((ab.b[3] - ab.b[2]).norm(), b.l_b, 1e-12);  // eq. 13
    ASSERT_NEAR((bc.b[1] - bc.b[0]).norm(), b.l_a, 1e-12);  // eq. 14
  }
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// The closed-form closest point of a level arc (issue #35, finding 7) against a brute force over 10^5 points of
// the arc: never farther than the finest sample, and the sample's parameter where the nearest point is unique.
TEST(ArcClosestPoint, LevelArcsAgreeWithABruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-20.0, 20.0), angle(-7.0, 7.0), sweep(-9.0, 9.0), radius(0.1, 10.0);
  for (int k = 0; k < test::case_count(400); ++k) {
    const ArcSegment arc{Vec2(coord(rng), coord(rng)), radius(rng), angle(rng), sweep(rng), 3.0, 3.0};
    const Vec3 q(coord(rng), coord(rng), coord(rng));
    const ClosestPoint c = closest_point(Segment(arc), q);
    constexpr int kFine = 100000;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kFine; ++i) best = std::min(best, (arc.position(double(i) / kFine) - q).norm());
    EXPECT_LE(c.distance, best + 1e-12) << k;
    EXPECT_GE(c.distance, best - arc.radius * std::abs(arc.sweep) / kFine) << k;
    EXPECT_NEAR((arc.position(c.tau) - q).norm(), c.distance, 1e-12) << k;
    EXPECT_TRUE(c.tau >= 0.0 && c.tau <= 1.0) << k;
  }
}

}  // namespace
}  // namespace survplan
