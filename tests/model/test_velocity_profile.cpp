#include <gtest/gtest.h>

#include <numbers>

#include <cmath>

#include "random_cases.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/smooth_chain.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/model/velocity_profile.hpp"

namespace survplan {
namespace {

// Rest-to-rest time along a straight line of length l with speed limit v and acceleration limit a.
double line_time(double l, double v, double a) {
  return l >= v * v / a ? l / v + v / a : 2.0 * std::sqrt(l / a);
}

Path single(const Segment& s) { return Path{{s}}; }

TEST(VelocityProfile, StraightLineMatchesAccelerateCruiseBrake) {
  VelocityProfiler p({5, 2, 1, 1});
  for (const double l : {3.0, 12.5, 40.0, 100.0}) {
    const Vec3 a(1, 2, 5), b = a + Vec3(l, 0, 0);
    const double expect = line_time(l, 5, 2);
    EXPECT_NEAR(p.travel_time(single(LineSegment{a, b})), expect, 1e-3 * expect) << l;
    // The same line as Bézier curves, uniformly and very unevenly parameterised: the time is the path's, not the
    // parameterisation's.
    const Vec3 d = b - a;
    EXPECT_NEAR(p.travel_time(single(CubicBezier{{a, a + d / 3, a + 2 * d / 3, b}})), expect, 1e-3 * expect) << l;
    EXPECT_NEAR(p.travel_time(single(CubicBezier{{a, a + 0.05 * d, a + 0.1 * d, b}})), expect, 5e-3 * expect) << l;
  }
}

TEST(VelocityProfile, VerticalAndDiagonalLinesUseTheirOwnLimits) {
  VelocityProfiler p({5, 2, 1, 1});
  const Vec3 a(0, 0, 5);
  EXPECT_NEAR(p.travel_time(single(LineSegment{a, a + Vec3(0, 0, 10)})), line_time(10, 1, 1), 1e-3 * 11);
  // Along a line with horizontal share h and vertical share z of its length, the limits are min(vh/h, vv/z) and
  // min(ah/h, av/z).
  const Vec3 d(30, 0, 10);
  const double h = 30 / d.norm(), z = 10 / d.norm();
  const double expect = line_time(d.norm(), std::min(5 / h, 1 / z), std::min(2 / h, 1 / z));
  EXPECT_NEAR(p.travel_time(single(LineSegment{a, a + d})), expect, 1e-3 * expect);
}

TEST(VelocityProfile, CornersArePassedAtRest) {
  VelocityProfiler p({5, 2, 1, 1});
  Path square;
  const Vec3 c[] = {{0, 0, 0}, {20, 0, 0}, {20, 20, 0}, {0, 20, 0}};
  for (int i = 0; i < 4; ++i) square.segments.emplace_back(LineSegment{c[i], c[(i + 1) % 4]});
  EXPECT_NEAR(p.travel_time(square), 4 * line_time(20, 5, 2), 4e-3 * line_time(20, 5, 2));
}

// An independent estimate, the paper's procedure in arc length (Sec. II-A) on a dense polyline: curvature from
// turning angles, v limited by eq. 8, forward and backward passes with the tangent acceleration of eq. 9.
double dense_reference_2d(const Path& path, int per_curve, const VehicleLimits& lim) {
  std::vector<Vec3> pts;
  for (const auto& s : path.segments)
    for (int i = pts.empty() ? 0 : 1; i <= per_curve; ++i) pts.push_back(position(s, 1.0 * i / per_curve));
  const std::size_t n = pts.size();
  std::vector<double> ds(n - 1), kappa(n, 0.0), v2max(n), v2(n);
  for (std::size_t i = 0; i + 1 < n; ++i) ds[i] = (pts[i + 1] - pts[i]).norm();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec3 a = pts[i] - pts[i - 1], b = pts[i + 1] - pts[i];
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
    kappa[i] = std::abs(turn) / (0.5 * (ds[i - 1] + ds[i]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    v2max[i] = std::min(lim.v_horiz * lim.v_horiz, kappa[i] > 0 ? lim.a_horiz / kappa[i] : 1e300);
  }
  v2max.front() = v2max.back() = 0.0;
  auto tangential = [&](std::size_t i, double vv) {
    const double rad = vv * kappa[i];
    return std::sqrt(std::max(0.0, lim.a_horiz * lim.a_horiz - rad * rad));
  };
  v2 = v2max;
  for (std::size_t i = 0; i + 1 < n; ++i) v2[i + 1] = std::min(v2[i + 1], v2[i] + 2 * ds[i] * tangential(i, v2[i]));
  for (std::size_t i = n - 1; i > 0; --i) v2[i - 1] = std::min(v2[i - 1], v2[i] + 2 * ds[i - 1] * tangential(i, v2[i]));
  double t = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) t += 2 * ds[i] / (std::sqrt(v2[i]) + std::sqrt(v2[i + 1]));
  return t;
}

// The same procedure in 3D, written from the model's statement alone (docs/tte.md): along a dense polyline in arc
// length with unit tangent T and curvature vector k (finite differences), velocity v T and acceleration a T + v^2 k;
// the horizontal and vertical parts of both within their limits. For w = v^2 each sample has an interval of
// feasible tangential accelerations a; w is capped where it is empty, and the passes step w by 2 ds a.
struct Accelerations {
  double lo, hi;
};
double dense_reference_3d(const Path& path, int per_curve, const VehicleLimits& lim) {
  std::vector<Vec3> pts;
  for (const auto& s : path.segments)
    for (int i = pts.empty() ? 0 : 1; i <= per_curve; ++i) pts.push_back(position(s, 1.0 * i / per_curve));
  const std::size_t n = pts.size();
  std::vector<double> ds(n - 1);
  std::vector<Vec3> tangent(n), kappa(n, Vec3::Zero());
  for (std::size_t i = 0; i + 1 < n; ++i) ds[i] = (pts[i + 1] - pts[i]).norm();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
    tangent[i] = (pts[b] - pts[a]).normalized();
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec3 t0 = (pts[i] - pts[i - 1]).normalized(), t1 = (pts[i + 1] - pts[i]).normalized();
    kappa[i] = (t1 - t0) / (0.5 * (ds[i - 1] + ds[i]));
  }
  auto accelerations = [&](std::size_t i, double w) -> Accelerations {
    const Vec3& t = tangent[i];
    const Vec3& k = kappa[i];
    double lo = -1e300, hi = 1e300;
    // Horizontal: |a t_h + w k_h|^2 <= a_horiz^2, a quadratic in a.
    const double tt = t.x() * t.x() + t.y() * t.y(), tk = t.x() * k.x() + t.y() * k.y();
    const double kk = k.x() * k.x() + k.y() * k.y();
    const double ah2 = lim.a_horiz * lim.a_horiz;
    if (tt > 1e-18) {
      const double disc = w * w * tk * tk - tt * (w * w * kk - ah2);
      if (disc < 0.0) return {1.0, -1.0};
      lo = (-w * tk - std::sqrt(disc)) / tt, hi = (-w * tk + std::sqrt(disc)) / tt;
    } else if (w * w * kk > ah2) {
      return {1.0, -1.0};
    }
    // Vertical: |a t_z + w k_z| <= a_vert.
    if (std::abs(t.z()) > 1e-12) {
      double a = (-lim.a_vert - w * k.z()) / t.z(), b = (lim.a_vert - w * k.z()) / t.z();
      if (a > b) std::swap(a, b);
      lo = std::max(lo, a), hi = std::min(hi, b);
    } else if (std::abs(w * k.z()) > lim.a_vert) {
      return {1.0, -1.0};
    }
    return {lo, hi};
  };
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& t = tangent[i];
    const double th2 = t.x() * t.x() + t.y() * t.y(), tz2 = t.z() * t.z();
    double cap = std::min(th2 > 0 ? lim.v_horiz * lim.v_horiz / th2 : 1e300, tz2 > 0 ? lim.v_vert * lim.v_vert / tz2 : 1e300);
    if (accelerations(i, cap).lo > accelerations(i, cap).hi) {
      double a = 0.0, b = cap;  // the set of feasible w is an interval from 0
      for (int it = 0; it < 100; ++it) {
        const double m = 0.5 * (a + b);
        (accelerations(i, m).lo <= accelerations(i, m).hi ? a : b) = m;
      }
      cap = a;
    }
    w[i] = cap;
  }
  w.front() = w.back() = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) w[i + 1] = std::min(w[i + 1], w[i] + 2 * ds[i] * std::max(0.0, accelerations(i, w[i]).hi));
  for (std::size_t i = n - 1; i > 0; --i)
    w[i - 1] = std::min(w[i - 1], w[i] + 2 * ds[i - 1] * std::max(0.0, -accelerations(i, w[i]).lo));
  double time = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) time += 2 * ds[i] / (std::sqrt(w[i]) + std::sqrt(w[i + 1]));
  return time;
}

TEST(VelocityProfile, AgreesWithAnIndependentDenseEstimateIn3D) {
  std::mt19937_64 rng(12);
  const VehicleLimits lim{};
  VelocityProfiler p(lim);
  double worst = 0.0;
  for (int k = 0; k < 12; ++k) {
    const Path tour = test::random_tour(rng, 8 + k % 6, 10.0);
    const double ours = p.travel_time(tour), dense = dense_reference_3d(tour, 20000, lim);
    EXPECT_NEAR(ours, dense, 0.004 * dense) << "tour " << k;  // measured: at most 0.15 % apart
    worst = std::max(worst, std::abs(ours / dense - 1.0));
  }
  std::printf("largest relative difference to the dense 3D estimate: %.5f\n", worst);
}

TEST(VelocityProfile, AgreesWithAnIndependentDenseEstimateIn2D) {
  std::mt19937_64 rng(11);
  const VehicleLimits lim{};
  VelocityProfiler p(lim);
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    const Path tour = test::random_tour(rng, 8 + k % 10, 0.0);
    const double ours = p.travel_time(tour), dense = dense_reference_2d(tour, 20000, lim);
    ASSERT_NEAR(ours, dense, 0.01 * dense) << "tour " << k;
    EXPECT_NEAR(ours, dense, 0.002 * dense) << "tour " << k;
    worst = std::max(worst, std::abs(ours / dense - 1.0));
  }
  std::printf("largest relative difference to the dense estimate: %.5f\n", worst);
}

TEST(VelocityProfile, TwoHundredSamplesAreWithinOnePercentOfTwentyThousand) {
  std::mt19937_64 rng(12);
  VelocityProfiler coarse(VehicleLimits{}), fine(VehicleLimits{}, {20000});
  double worst = 0.0;
  for (int k = 0; k < 30; ++k) {
    const Path tour = test::random_tour(rng, 6 + k % 15, k % 2 ? 15.0 : 0.0);
    const double a = coarse.travel_time(tour), b = fine.travel_time(tour);
    ASSERT_NEAR(a, b, 0.01 * b) << "tour " << k;
    worst = std::max(worst, std::abs(a / b - 1.0));
  }
  std::printf("largest relative difference of 200 to 20000 samples: %.5f\n", worst);
}

// The analytic state of the exported trajectory, at times between and on the knots, keeps every limit.
TEST(VelocityProfile, TrajectoryNeverBreaksALimit) {
  std::mt19937_64 rng(13);
  const VehicleLimits lim{5, 2, 1, 1};
  VelocityProfiler p(lim);
  double worst[4] = {0, 0, 0, 0};
  std::string where[4];
  for (int k = 0; k < test::case_count(300); ++k) {
    const Path tour = test::random_tour(rng, 3 + k % 12, k % 3 == 0 ? 0.0 : 4.0 * (k % 5));
    const Trajectory tr = p.trajectory(tour);
    ASSERT_GT(tr.duration(), 0.0);
    EXPECT_EQ(tr.at_time(0).velocity.norm(), 0.0);
    EXPECT_LT(tr.at_time(tr.duration()).velocity.norm(), 1e-9);
    EXPECT_LT((tr.at_time(tr.duration()).position - tour.start()).norm(), 1e-9);
    for (const auto& s : tr.sample(0.003)) {
      const double r[4] = {std::hypot(s.velocity.x(), s.velocity.y()) / lim.v_horiz,
                           std::abs(s.velocity.z()) / lim.v_vert,
                           std::hypot(s.acceleration.x(), s.acceleration.y()) / lim.a_horiz,
                           std::abs(s.acceleration.z()) / lim.a_vert};
      for (int c = 0; c < 4; ++c) {
        if (r[c] > worst[c]) worst[c] = r[c], where[c] = fmt::format("tour {} t={:.3f}", k, s.t);
      }
    }
  }
  // Between knots the limits hold to second order in the sample spacing; measured worst over 2000 tours: see
  // docs/tte.md. The bounds here are the verifier's tolerances.
  EXPECT_LE(worst[0], 1.01) << where[0];
  EXPECT_LE(worst[1], 1.01) << where[1];
  EXPECT_LE(worst[2], 1.05) << where[2];
  EXPECT_LE(worst[3], 1.05) << where[3];
  RecordProperty("worst_ratios", fmt::format("{:.5f} {:.5f} {:.5f} {:.5f}", worst[0], worst[1], worst[2], worst[3]));
  std::printf("worst limit ratios: vh %.5f (%s) vv %.5f (%s) ah %.5f (%s) av %.5f (%s)\n", worst[0], where[0].c_str(),
              worst[1], where[1].c_str(), worst[2], where[2].c_str(), worst[3], where[3].c_str());
}

TEST(VelocityProfile, TrajectoryTimeMatchesTravelTimeAndIsContinuous) {
  std::mt19937_64 rng(14);
  VelocityProfiler p(VehicleLimits{});
  const Path tour = test::random_tour(rng, 10, 10.0);
  const Trajectory tr = p.trajectory(tour);
  EXPECT_NEAR(tr.duration(), p.travel_time(tour), 1e-9);
  const auto states = tr.sample(0.01);
  EXPECT_NEAR(states.back().t, tr.duration(), 1e-12);
  for (std::size_t i = 1; i < states.size(); ++i) {
    const double dt = states[i].t - states[i - 1].t;
    ASSERT_LE(dt, 0.01 + 1e-12);
    ASSERT_LT((states[i].position - states[i - 1].position).norm(), 5.2 * dt + 1e-9);
  }
}

TEST(VelocityProfile, SplittingACurveKeepsItsTime) {
  // A joint between curves of different parameter speed (G1, not C1) must carry the speed, not the rate.
  const CubicBezier c{{Vec3(0, 0, 0), Vec3(30, 0, 0), Vec3(30, 30, 0), Vec3(60, 30, 0)}};
  const auto [a, b] = c.split(0.3);
  VelocityProfiler p(VehicleLimits{}, {2000});
  const double whole = p.travel_time(single(c)), parts = p.travel_time(Path{{a, b}});
  EXPECT_NEAR(whole, parts, 1e-3 * whole);
}

TEST(VelocityProfile, WindowBoundarySpeeds) {
  std::mt19937_64 rng(15);
  const Path tour = test::random_tour(rng, 12, 0.0);
  std::vector<CubicBezier> curves;
  for (const auto& s : tour.segments) curves.push_back(std::get<CubicBezier>(s));
  VelocityProfiler p(VehicleLimits{});
  EXPECT_NEAR(p.travel_time(curves, {0.0, 0.0}), p.travel_time(tour), 1e-12);
  const std::span<const CubicBezier> window(curves.data() + 3, 3);
  const double rest = p.travel_time(window, {0, 0});
  const double slow = p.travel_time(window, {1.0, 1.0});
  const double free = p.travel_time(window, {BoundarySpeeds::kFreeSpeed, BoundarySpeeds::kFreeSpeed});
  EXPECT_GT(rest, slow);
  EXPECT_GT(slow, free);
  // Asking for more than the limits allow at the ends changes nothing.
  EXPECT_NEAR(p.travel_time(window, {50.0, 50.0}), free, 1e-12);
}

TEST(VelocityProfile, DegenerateSegmentsGiveFiniteTimes) {
  VelocityProfiler p(VehicleLimits{});
  const Vec3 a(1, 1, 1), b(10, 1, 1);
  // A curve whose first tangent vanishes (B0 = B1) and a zero-length curve inside a tour.
  const Path path{{CubicBezier{{a, a, Vec3(5, 4, 1), b}}, CubicBezier{{b, b, b, b}}, LineSegment{b, a}}};
  const double t = p.travel_time(path);
  EXPECT_TRUE(std::isfinite(t));
  EXPECT_GT(t, 0.0);
  EXPECT_THROW(VelocityProfiler(VehicleLimits{}, {1}), InputError);
  EXPECT_THROW(VelocityProfiler(VehicleLimits{0, 1, 1, 1}), InputError);
}

TEST(VelocityProfile, HelixMatchesAOneDimensionalReference) {
  // A helix has constant curvature and slope, so the limits reduce to bounds on the path speed and acceleration:
  // speed <= min(vh / ch, vv / cz, sqrt(ah R) / ch), and acceleration alpha with (alpha ch)^2 + (v^2 ch^2 / R)^2
  // <= ah^2 and |alpha cz| <= av, where ch, cz are the horizontal and vertical shares of the path length.
  const VehicleLimits lim{};
  const double radius = 10.0, climb = 20.0, sweep = 2 * std::numbers::pi;
  const double horizontal = radius * sweep, length = std::hypot(horizontal, climb);
  const double ch = horizontal / length, cz = climb / length;
  const double vmax = std::min({lim.v_horiz / ch, lim.v_vert / cz, std::sqrt(lim.a_horiz * radius) / ch});
  auto alpha = [&](double w) {
    const double radial = w * ch * ch / radius;
    return std::min(std::sqrt(std::max(0.0, lim.a_horiz * lim.a_horiz - radial * radial)) / ch, lim.a_vert / cz);
  };
  const int n = 200000;
  const double ds = length / n;
  std::vector<double> w(n + 1, vmax * vmax);
  w[0] = w[n] = 0.0;
  for (int i = 0; i < n; ++i) w[i + 1] = std::min(w[i + 1], w[i] + 2 * ds * alpha(w[i]));
  for (int i = n; i > 0; --i) w[i - 1] = std::min(w[i - 1], w[i] + 2 * ds * alpha(w[i]));
  double reference = 0;
  for (int i = 0; i < n; ++i) reference += 2 * ds / (std::sqrt(w[i]) + std::sqrt(w[i + 1]));

  VelocityProfiler p(lim);
  const Trajectory tr = p.trajectory(single(ArcSegment{Vec2(0, 0), radius, 0.0, sweep, 5.0, 5.0 + climb}));
  EXPECT_GE(tr.duration(), climb / lim.v_vert + lim.v_vert / lim.a_vert);  // the vertical limits alone
  EXPECT_NEAR(tr.duration(), reference, 2e-3 * reference);
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// The bundled example (a hand-made 2D Catmull-Rom chain on the paper's instance), as `survplan evaluate` reads it.
TEST(VelocityProfile, BundledExampleMatchesTheDenseEstimate) {
  const Solution s = read_solution(std::string(SURVPLAN_INSTANCES) + "/examples/paper22-2d-catmull-rom.json");
  const double ours = VelocityProfiler(s.limits).travel_time(s.path);
  const double dense = dense_reference_2d(s.path, 20000, s.limits);
  EXPECT_NEAR(ours, dense, 0.01 * dense);
  EXPECT_NEAR(ours, s.tte_s, 1e-6 * ours);
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// A closed loop whose hodograph passes (nearly) through the origin twice, from a SOM-Bézier tour through two
// coincident locations: both dips must be found and flown within the limits.
TEST(VelocityProfile, BothCuspsOfALoopAreFlownWithinTheLimits) {
  const CubicBezier loop{{Vec3(10, 0, 5), Vec3(10.0498, 0.0042, 5), Vec3(9.95, -0.0011, 5), Vec3(10, 0, 5)}};
  const CuspDips dips = find_dips(loop);
  ASSERT_EQ(dips.count, 2);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(dips.speed[i], loop.derivative(dips.tau[i]).norm(), 1e-12);
    for (const double du : {-1e-3, 1e-3}) EXPECT_GE(loop.derivative(dips.tau[i] + du).norm(), dips.speed[i]);
  }
  const Path path{{CubicBezier{{Vec3(0, 0, 5), Vec3(4, 0.5, 5), Vec3(9, 0.2, 5), Vec3(10, 0, 5)}}, loop,
                   CubicBezier{{Vec3(10, 0, 5), Vec3(14, -0.3, 5), Vec3(18, 0.4, 5), Vec3(20, 0, 5)}}}};
  const VehicleLimits lim{};
  const Trajectory tr = VelocityProfiler(lim).trajectory(path);
  double worst = 0.0;
  for (const auto& s : tr.sample(0.001)) {
    worst = std::max(worst, std::hypot(s.acceleration.x(), s.acceleration.y()) / lim.a_horiz);
  }
  EXPECT_LE(worst, 1.05);
}

TEST(VelocityProfile, DipsAreTheMinimaOfTheParameterSpeed) {
  const CubicBezier straight{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)}};
  EXPECT_EQ(find_dips(straight).count, 0);
  const CubicBezier s_curve{{Vec3(0, 0, 0), Vec3(10, 5, 0), Vec3(20, -5, 0), Vec3(30, 0, 0)}};
  // Hodograph (30, 90u^2 - 90u + 15): |dX/du| is smallest where its y vanishes, u = (3 -+ sqrt 3) / 6.
  const CuspDips d = find_dips(s_curve);
  ASSERT_EQ(d.count, 2);
  EXPECT_NEAR(d.tau[0], (3 - std::sqrt(3.0)) / 6, 1e-9);
  EXPECT_NEAR(d.tau[1], (3 + std::sqrt(3.0)) / 6, 1e-9);
  EXPECT_NEAR(d.speed[0], 30.0, 1e-6);
}

// The profiler reuses the samples of a curve it saw last at the same position. A shorter path with a refined
// curve writes over the samples of positions beyond it; a later path laid out as before must not reuse them
// (found by the batched engine's comparison: the stale samples made a window 1.6 % too fast).
TEST(VelocityProfile, ReusedSamplesAreNeverStale) {
  std::mt19937_64 rng(5);
  const Path tour = test::random_tour(rng, 8, 0.0);
  std::vector<CubicBezier> curves;
  for (const auto& s : tour.segments) curves.push_back(std::get<CubicBezier>(s));
  // A near-cusp curve: refined up to 4 times by the 25-sample profile.
  const CubicBezier hook{{Vec3(0, 0, 5), Vec3(10, 0.01, 5), Vec3(10.05, -0.01, 5), Vec3(0, 0.2, 5)}};
  const BoundarySpeeds free{BoundarySpeeds::kFreeSpeed, 0.0};
  VelocityProfiler reused(VehicleLimits{}, {25, 4});
  CubicBezier moved = curves[0];  // a new first curve, laid out as before
  moved.b[1].x() += 1e-6;
  const std::vector<CubicBezier> first{curves[0], curves[1], curves[2]}, hooked{hook}, again{moved, curves[1], curves[2]};
  reused.travel_time(first, free);
  reused.travel_time(hooked, free);
  const double t = reused.travel_time(again, free);
  EXPECT_EQ(t, VelocityProfiler(VehicleLimits{}, {25, 4}).travel_time(again, free));
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// The one-path profile runs its loops without a chain between iterations in SIMD registers of the widest
// instruction set (or SURVPLAN_SIMD's; ctest runs this test under each): the times must be the same bits on every
// one, and the same as the scalar code's that preceded the vector loops (the constants, from commit 183608e; the
// climbing ones from aef8439, the same bits).
TEST(VelocityProfile, OnePathTimesAreTheSameBitsOnEveryInstructionSet) {
  const Solution s = read_solution(std::string(SURVPLAN_INSTANCES) + "/examples/paper22-2d-catmull-rom.json");
  const auto& segments = s.path.segments;
  VelocityProfiler tour(s.limits), window(s.limits, {25, 4});
  double windows = 0.0;  // every pair of consecutive curves, free at both ends, as SOM-Bezier times them
  for (std::size_t i = 0; i + 1 < segments.size(); ++i) {
    const std::vector<CubicBezier> pair{std::get<CubicBezier>(segments[i]), std::get<CubicBezier>(segments[i + 1])};
    windows += window.travel_time(pair, {BoundarySpeeds::kFreeSpeed, BoundarySpeeds::kFreeSpeed});
  }
  // A near-cusp (refined samples, non-uniform weights) and a climbing curve (the 3D passes).
  const std::vector<CubicBezier> hook{{{Vec3(0, 0, 5), Vec3(20, 0.4, 5), Vec3(-10, 0.4, 5), Vec3(10, 0, 5)}}};
  const std::vector<CubicBezier> climb{{{Vec3(0, 0, 5), Vec3(10, 5, 8), Vec3(20, -5, 12), Vec3(30, 0, 10)}}};
  // A climbing tour, its draws in an explicit order (test::random_tour leaves the order of its arguments'
  // evaluation to the compiler: g++ and clang draw different tours from the same seed).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> xy(0.0, 60.0), z(5.0, 11.0), scale(0.3, 1.8);
  std::vector<Vec3> points;
  for (int i = 0; i < 12; ++i) {
    const double zi = z(rng), yi = xy(rng), xi = xy(rng);
    points.emplace_back(xi, yi, zi);
  }
  const Path climbing_tour = catmull_rom_tour(points, scale(rng));
  double climbing_windows = 0.0;
  for (std::size_t i = 0; i + 1 < climbing_tour.size(); ++i) {
    const std::vector<CubicBezier> pair{std::get<CubicBezier>(climbing_tour.segments[i]),
                                        std::get<CubicBezier>(climbing_tour.segments[i + 1])};
    climbing_windows += window.travel_time(pair, {BoundarySpeeds::kFreeSpeed, 0.5});
  }
  const double times[] = {tour.travel_time(s.path),         windows,
                          tour.travel_time(hook, {0.0, 2.0}), window.travel_time(hook, {1.0, 0.0}),
                          tour.travel_time(climb, {0.0, 0.0}), tour.travel_time(climbing_tour),
                          climbing_windows};
  const double expected[] = {0x1.37610ca7aecdep+6, 0x1.1b554afb3b4dp+7, 0x1.3b74537f9fa6ep+3, 0x1.9b2d07bac3fddp+3,
                             0x1.341f77bb9e303p+3, 0x1.0acc4c5e6d408p+7, 0x1.07c83658b18dbp+8};
  for (std::size_t i = 0; i < std::size(times); ++i) {
    EXPECT_EQ(times[i], expected[i]) << "time " << i << " on " << VelocityProfiler::instruction_set() << ": "
                                     << fmt::format("{:a}", times[i]);
  }
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// A tour of 2·10^5 straight legs (a stop-and-go tour of 10^5 locations): the lines share the profile's 2^20
// samples, down to kFewestStraight intervals each, instead of taking 201 each (4·10^7 samples, 7 GB; issue #35,
// finding 7), and the time stays the exact rest-to-rest time or above it (fewer samples only place the switch to
// cruising less finely).
TEST(VelocityProfile, ALongTourOfLinesSharesTheSamplesAndStaysPessimistic) {
  const VehicleLimits limits{};  // 5 m/s, 2 m/s^2 horizontally
  // Every joint of these tours is a corner, passed at rest, so each leg is flown rest to rest.
  const auto rest_to_rest = [&](const Path& path) {
    double sum = 0.0;
    for (const Segment& s : path.segments) {
      const double l = length(s), v = limits.v_horiz, a = limits.a_horiz;
      sum += l >= v * v / a ? l / v + v / a : 2.0 * std::sqrt(l / a);
    }
    return sum;
  };
  // A zig-zag of `legs` legs of 0.5-40 m, closed by a diagonal.
  const auto zig_zag = [](int legs) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> step(0.5, 40.0);
    Path path;
    Vec3 at(0, 0, 5);
    for (int k = 0; k < legs; ++k) {
      const double l = step(rng);
      const Vec3 next = at + (k % 2 == 0 ? Vec3(l, 0, 0) : Vec3(0, l, 0));
      path.segments.push_back(LineSegment{at, next});
      at = next;
    }
    path.segments.push_back(LineSegment{at, Vec3(0, 0, 5)});
    return path;
  };
  VelocityProfiler profiler(limits);
  const Path path = zig_zag(200000);
  const Trajectory t = profiler.trajectory(path);
  EXPECT_EQ(t.knots().size(), (kFewestStraight + 1) * path.size());  // 2^20 / 200 001 is below 8 a line
  EXPECT_GE(t.duration(), rest_to_rest(path) * (1.0 - 1e-9));
  EXPECT_LE(t.duration(), rest_to_rest(path) * 1.09);  // 8.0 % above it
  EXPECT_EQ(profiler.travel_time(path), t.duration());
  // 10^4 legs share the 2^20 samples, 103 intervals each, and lose less than 1 %.
  const Path mid = zig_zag(9999);
  const Trajectory m = profiler.trajectory(mid);
  const std::size_t each = (kMaxProfileSamples - mid.size()) / mid.size();
  EXPECT_EQ(m.knots().size(), (each + 1) * mid.size());
  EXPECT_GE(m.duration(), rest_to_rest(mid) * (1.0 - 1e-9));
  EXPECT_LE(m.duration(), rest_to_rest(mid) * 1.01);
  // A short one keeps 200 intervals a line (the paper's), so its times are those of the committed runs.
  EXPECT_EQ(profiler.trajectory(zig_zag(99)).knots().size(), 100u * 201u);
}

}  // namespace
}  // namespace survplan
