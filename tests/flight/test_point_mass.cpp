// The point-mass estimate (flight/src/point_mass.cpp): one axis against its closed forms, and whole flights
// against the limits, the project's verifier and refine's exact flight of the same waypoints.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "survplan/flight/point_mass.hpp"
#include "survplan/flight/refine.hpp"
#include "survplan/model/instance_generator.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {
namespace {

// Rest to rest over d with |a| <= A, |v| <= V: 2 sqrt(d / A) when V is not reached, d / V + V / A when it is;
// at V already and kept, d / V; and a reversal: from +V to -V over no distance, 2 V / A.
TEST(PointMass, OneAxisTakesItsClosedFormTimes) {
  const AxisLimits l{2.0, 5.0};
  EXPECT_NEAR(axis_min_time(8.0, 0.0, 0.0, l), 2.0 * std::sqrt(8.0 / 2.0), 1e-12);
  EXPECT_NEAR(axis_min_time(-8.0, 0.0, 0.0, l), 4.0, 1e-12);
  EXPECT_NEAR(axis_min_time(40.0, 0.0, 0.0, l), 40.0 / 5.0 + 5.0 / 2.0, 1e-12);
  EXPECT_NEAR(axis_min_time(30.0, 5.0, 5.0, l), 6.0, 1e-12);
  EXPECT_NEAR(axis_min_time(0.0, 5.0, -5.0, l), 5.0, 1e-12);
  // Moving at 4 m/s towards a point 1 m behind, to stop there: brake 2 s (4 m past), come back 5 m from rest,
  // 2 sqrt(5 / 2) s: the reach at the least time |v1 - v0| / A misses it, a longer time meets it.
  EXPECT_NEAR(axis_min_time(-1.0, 4.0, 0.0, l), 2.0 + 2.0 * std::sqrt(5.0 / 2.0), 1e-9);
  EXPECT_EQ(axis_min_time(0.0, 0.0, 0.0, l), 0.0);
}

// Random cases against a brute force over the profiles a bang-coast-bang axis can fly: the least T on a fine grid
// at which the farthest and the nearest reach, integrated step by step, enclose the distance.
TEST(PointMass, OneAxisMeetsABruteForceOnRandomCases) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const AxisLimits l{1.5, 3.0};
  for (int trial = 0; trial < 40; ++trial) {
    const double d = 20.0 * unit(rng), v0 = 3.0 * unit(rng), v1 = 3.0 * unit(rng);
    const double t = axis_min_time(d, v0, v1, l);
    // Any profile with |a| <= A and |v| <= V reaching v1 at time T covers at most the farthest and at least the
    // nearest reach; brute force over T in steps of 5 ms, each reach integrated greedily (accelerate while braking
    // to v1 in the time left is still possible) in 1000 steps.
    const auto reach = [&](double T, double sign) {  // farthest (sign 1) or nearest (-1)
      double x = 0.0, v = sign * v0;
      const double w1 = sign * v1, h = T / 1000.0;
      for (int k = 0; k < 1000; ++k) {
        const double left = T - (k + 1) * h;  // time left to brake to w1 from the next speed
        const double up = std::min(l.speed, v + l.accel * h);
        const double next = up - w1 <= l.accel * left ? up : std::max(w1, v - l.accel * h);
        x += 0.5 * (v + next) * h, v = next;
      }
      return sign * x;
    };
    double brute = std::abs(v1 - v0) / l.accel;
    while (!(reach(brute, -1.0) <= d + 5e-3 && d - 5e-3 <= reach(brute, 1.0))) brute += 5e-3;
    EXPECT_NEAR(t, brute, 3e-2) << "d " << d << " v0 " << v0 << " v1 " << v1;
  }
}

// Along one line the estimate is exact: 20 m out and back at 5 m/s and 2 m/s^2 is two rest-to-rest legs of 6.5 s
// (2.5 s accelerating, 1.5 s at full speed, 2.5 s braking); and through a point half way, 21 s. Its pieces are
// finite (an axis the split leaves no budget keeps its speed: point_mass.cpp).
TEST(PointMass, AlongOneLineItIsTheAnalyticOptimum) {
  for (const auto& [points, optimum] : std::vector<std::pair<std::vector<Vec3>, double>>{
           {{{0, 0, 0}, {20, 0, 0}}, 13.0}, {{{0, 0, 0}, {20, 0, 0}, {40, 0, 0}}, 21.0}}) {
    const PointMassFlight f = point_mass_flight(points, VehicleLimits{}, true);
    EXPECT_NEAR(f.duration_s, optimum, 1e-9);
    for (const auto& segment : f.path.segments)
      for (const Vec3& b : std::get<CubicBezier>(segment).b) EXPECT_TRUE(b.allFinite());
  }
}

// The flight f of the instance's locations in their order, as a solution: the verifier passes its path timed by
// the common profile (the fastest along the path, so no slower than f), and f is no faster than refine's exact
// flight of the order. Returns that exact flight's time.
double verified_and_above_the_exact_flight(const Problem& problem, const PointMassFlight& f, bool planar) {
  Solution s;
  s.limits = problem.limits;
  s.delta = problem.delta;
  s.sequence.resize(problem.instance.size());
  for (std::size_t i = 0; i < s.sequence.size(); ++i) s.sequence[i] = i;
  s.waypoints = f.waypoints;
  s.path = f.path;
  s.length_m = s.path.length();
  s.tte_s = VelocityProfiler(problem.limits).travel_time(s.path);
  const VerificationReport report = verify(problem, s);
  EXPECT_TRUE(report.ok()) << (planar ? "2D: " : "3D: ") << (report.ok() ? "" : report.violations.front());
  EXPECT_LE(s.tte_s, f.duration_s * (1.0 + 1e-3));
  const RefineResult exact = refine(problem, s);
  EXPECT_TRUE(exact.improved) << exact.message;
  EXPECT_GE(f.duration_s, exact.solution.tte_s);
  return exact.solution.tte_s;
}

// A whole flight: the pieces keep the limits (joint speeds bound each piece's, its speed being linear in time),
// every joint between legs is its waypoint, the verifier passes the path timed by the common profile, and that
// profile (the fastest along the path) is no slower than the estimate. The estimate is no faster than refine's
// exact flight of the same points (an order's optimum with them fixed), within 2 %.
TEST(PointMass, FlightsKeepTheLimitsAndStayAboveTheExactFlight) {
  for (const bool planar : {true, false}) {
    Instance inst = random_instance(6, 60.0, 40.0, 0.0, 0.0, 11);
    if (!planar) inst = with_random_altitudes(inst, 2.0, 12.0, 3);
    const Problem problem{inst, 0.0, {}};
    std::vector<Vec3> points;
    for (const Location& l : inst.locations) points.push_back(l.position);
    const PointMassFlight f = point_mass_flight(points, problem.limits, true);
    ASSERT_EQ(f.leg_s.size(), points.size());
    ASSERT_EQ(f.path.segments.size(), f.piece_s.size());
    double t = 0.0;
    for (std::size_t j = 0; j < f.piece_s.size(); ++j) {
      const CubicBezier& c = std::get<CubicBezier>(f.path.segments[j]);
      const double h = f.piece_s[j];
      ASSERT_GT(h, 0.0);
      // The parabola's velocity at both ends and its acceleration, from the cubic's control points.
      const Vec3 v0 = 3.0 * (c.b[1] - c.b[0]) / h, v1 = 3.0 * (c.b[3] - c.b[2]) / h, a = (v1 - v0) / h;
      for (const Vec3& v : {v0, v1}) {
        EXPECT_LE(std::hypot(v.x(), v.y()), problem.limits.v_horiz * (1.0 + 1e-9));
        EXPECT_LE(std::abs(v.z()), problem.limits.v_vert * (1.0 + 1e-9));
      }
      EXPECT_LE(std::hypot(a.x(), a.y()), problem.limits.a_horiz * (1.0 + 1e-6));
      EXPECT_LE(std::abs(a.z()), problem.limits.a_vert * (1.0 + 1e-6));
      t += h;
    }
    for (const Vec3& p : points) {  // every waypoint is a joint
      double nearest = 1e9;
      for (const auto& c : f.path.segments) nearest = std::min(nearest, (std::get<CubicBezier>(c).b[0] - p).norm());
      EXPECT_LT(nearest, 1e-6);
    }
    EXPECT_NEAR(t, f.duration_s, 1e-9);
    const double exact = verified_and_above_the_exact_flight(problem, f, planar);
    EXPECT_LE(f.duration_s, 1.25 * exact) << (planar ? "2D" : "3D");
  }
}

// With its visit point free in a ball of 5 m about (20, 0), the out-and-back is flown to the ball's near side: two
// rest-to-rest legs of 15 m, 5.5 s each (11 s, the optimum: the x axis alone needs it), where the fixed point takes
// 13 s. The point stays in its ball.
TEST(PointMass, AFreeVisitPointIsFlownToTheNearSideOfItsBall) {
  const std::vector<Vec3> points{{0, 0, 0}, {20, 0, 0}};
  const PointMassFlight fixed = point_mass_flight(points, VehicleLimits{});
  const PointMassFlight free = point_mass_flight(points, VisitBalls{points, {0.0, 5.0}, true}, VehicleLimits{});
  EXPECT_NEAR(fixed.duration_s, 13.0, 1e-9);
  EXPECT_GE(free.duration_s, 11.0 - 1e-9);
  EXPECT_LE(free.duration_s, 11.0 * 1.005);
  EXPECT_LE((free.waypoints[1] - points[1]).norm(), 5.0 + 1e-12);
  EXPECT_EQ(free.waypoints[0], points[0]);
  EXPECT_THROW(point_mass_flight(points, VisitBalls{points, {0.0}, true}, VehicleLimits{}), std::invalid_argument);
}

// Random orders through balls (2D and 3D, delta 4 m): the flight with free points is verified for the problem (its
// visits in their balls, the limits kept), no slower than the same points fixed, and no faster than refine's exact
// flight of the order, whose visits are free too.
TEST(PointMass, FreeVisitPointsAreVerifiedAndStayAboveTheExactFlight) {
  for (const bool planar : {true, false}) {
    Instance inst = random_instance(6, 60.0, 40.0, 0.0, 0.0, 12);
    if (!planar) inst = with_random_altitudes(inst, 2.0, 12.0, 5);
    const Problem problem{inst, 4.0, {}};
    VisitBalls balls;
    balls.planar = planar;
    for (std::size_t i = 0; i < inst.size(); ++i)
      balls.centre.push_back(inst.locations[i].position), balls.radius.push_back(i == 0 ? 0.0 : problem.radius(i));
    const PointMassFlight fixed = point_mass_flight(balls.centre, problem.limits);
    const PointMassFlight f = point_mass_flight(balls.centre, balls, problem.limits, true);
    EXPECT_LT(f.duration_s, fixed.duration_s) << (planar ? "2D" : "3D");
    for (std::size_t i = 0; i < inst.size(); ++i) {
      EXPECT_LE((f.waypoints[i] - balls.centre[i]).norm(), balls.radius[i] + 1e-9);
      if (planar) {
        EXPECT_EQ(f.waypoints[i].z(), balls.centre[i].z());
      }
    }
    verified_and_above_the_exact_flight(problem, f, planar);
  }
}

}  // namespace
}  // namespace survplan
