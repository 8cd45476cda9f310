// The per-sample limits of model/profile/sample_limits.hpp: the one definition, its branchy remainder, the planar
// specialisation and the coupled bound.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "profile/sample_limits.hpp"
#include "random_cases.hpp"

namespace survplan {
namespace {

using namespace profile;

const VehicleLimits kLimits{};

// The model's statement, checked directly: at w = cap every limit holds for some alpha, and just above the cap one
// fails (the cap is the largest such w). hp..zq describe the intervals of alpha (docs/tte.md, "Model").
void expect_cap_is_tight(const Vec3& d1, const Vec3& d2, const SampleLimits& s) {
  const Vec3 t = d1.normalized();
  const double b2 = t.x() * t.x() + t.y() * t.y(), tz2 = t.z() * t.z();
  const auto feasible = [&](double w) {
    if (w * b2 > kLimits.v_horiz * kLimits.v_horiz * (1 + 1e-12)) return false;
    if (w * tz2 > kLimits.v_vert * kLimits.v_vert * (1 + 1e-12)) return false;
    return interval_width(w, s.hp, s.hq, s.hr, s.zp, s.zq) >= -1e-9 * std::max(1.0, std::abs(s.zq));
  };
  EXPECT_TRUE(feasible(s.cap)) << "cap " << s.cap << " at d1 " << d1.transpose() << ", d2 " << d2.transpose();
  if (s.cap < kUnbounded && b2 > 1e-20) {
    // The horizontal acceleration at cap along the path, from the curvature: eq. 8 in 3D.
    const Vec3 kappa = (d2 - d2.dot(t) * t) / d1.squaredNorm();
    const double w = s.cap * (1 + 1e-6);
    const bool over_speed = w * b2 > kLimits.v_horiz * kLimits.v_horiz || w * tz2 > kLimits.v_vert * kLimits.v_vert;
    const bool empty = interval_width(w, s.hp, s.hq, s.hr, s.zp, s.zq) < 0.0;
    const bool turn = std::hypot(kappa.x(), kappa.y()) * w > kLimits.a_horiz * (1 + 1e-9);
    EXPECT_TRUE(over_speed || empty || turn || tz2 <= 1e-20) << "cap " << s.cap << " is not the largest w";
  }
}

TEST(SampleLimits, TheCapIsTheLargestFeasibleSquaredSpeed) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 4.0);
  for (int i = 0; i < test::case_count(2000); ++i) {
    const Vec3 d1(n(rng), n(rng), i % 3 == 0 ? 0.0 : n(rng)), d2(n(rng), n(rng), n(rng));
    expect_cap_is_tight(d1, d2, sample_limits(d1, d2, kLimits));
  }
}

// The vector loops keep what spatial_limits decides; sample_limits must give the same numbers there, and differ
// only where spatial_limits said it would (kAtRestOrVertical, kCoupled).
TEST(SampleLimits, TheBranchyFormKeepsWhatTheBranchFreeOneDecided) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 4.0);
  int coupled = 0;
  for (int i = 0; i < test::case_count(5000); ++i) {
    const Vec3 d1(n(rng), n(rng), 0.3 * n(rng)), d2(n(rng), n(rng), 3.0 * n(rng));
    const SpatialSample v = spatial_limits(d1.x(), d1.y(), d1.z(), d2.x(), d2.y(), d2.z(), 25.0, 2.0, 1.0, 1.0);
    const SampleLimits s = sample_limits(d1, d2, kLimits);
    EXPECT_EQ(s.speed, v.limits.speed);
    EXPECT_EQ(s.hr, v.limits.hr);
    if (v.kind == kDecided) {
      EXPECT_EQ(s.cap, v.limits.cap);
    }
    if (v.kind == kCoupled) {
      ++coupled;
      EXPECT_LT(s.cap, v.limits.cap);
      EXPECT_GE(interval_width(s.cap, s.hp, s.hq, s.hr, s.zp, s.zq), 0.0);
      const CoupledBound b = coupled_bound(v.limits.cap, s.hp, s.hq, s.hr, s.zp, s.zq);
      if (b.bisect == 0.0) {
        EXPECT_EQ(s.cap, b.bound);
      }
    }
  }
  EXPECT_GT(coupled, 50) << "the cases must reach the coupled bound";
}

TEST(SampleLimits, RestAndVerticalFlight) {
  const SampleLimits rest = sample_limits(Vec3::Zero(), Vec3(1, 0, 0), kLimits);
  EXPECT_EQ(rest.cap, 0.0);
  EXPECT_TRUE(std::isinf(rest.hq));
  // Straight up: only the vertical speed limit; bending sideways at the top adds w |kappa_xy| <= a_horiz.
  EXPECT_DOUBLE_EQ(sample_limits(Vec3(0, 0, 2), Vec3::Zero(), kLimits).cap, 1.0);
  const SampleLimits bend = sample_limits(Vec3(0, 0, 2), Vec3(0.8, 0, 0), kLimits);  // kappa_x = 0.8 / 4
  EXPECT_NEAR(bend.cap, 1.0, 1e-12);  // v_vert binds first: 0.2 w <= 2 allows w = 10
  const SampleLimits sharp = sample_limits(Vec3(0, 0, 2), Vec3(40, 0, 0), kLimits);  // kappa_x = 10
  EXPECT_NEAR(sharp.cap, 0.2, 1e-12);
}

// The planar kernel is the general definition at constant altitude (docs/tte.md, "The planar case"): a change of
// the model made in one and not the other fails here.
TEST(SampleLimits, ThePlanarKernelIsTheGeneralOneAtConstantAltitude) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < test::case_count(500); ++i) {
    const CubicBezier c = test::random_curve(rng, true);
    const Vec3 d0 = 3.0 * (c.b[1] - c.b[0]), d1 = 3.0 * (c.b[2] - c.b[1]), d2 = 3.0 * (c.b[3] - c.b[2]);
    const Vec3 e0 = 2.0 * (d1 - d0), e1 = 2.0 * (d2 - d1);
    for (const double t : {0.0, 0.13, 0.5, 0.87, 1.0}) {
      const double u = 1.0 - t;
      const PlanarSample p = planar_sample(t, u * u, 2 * u * t, t * t, d0.x(), d0.y(), d1.x(), d1.y(), d2.x(),
                                           d2.y(), e0.x(), e0.y(), e1.x(), e1.y(), 25.0, 2.0);
      const SampleLimits g = sample_limits(c.derivative(t), c.derivative2(t), kLimits);
      EXPECT_NEAR(p.speed, g.speed, 1e-12 * g.speed);
      EXPECT_NEAR(p.hr, g.hr, 1e-9 * g.hr + 1e-300);
      EXPECT_NEAR(p.cap, std::min(g.cap, 25.0), 1e-9 * g.cap) << test::describe(c) << " at " << t;
      EXPECT_NEAR(g.hq, 4.0, 1e-12);
      EXPECT_NEAR(g.hp, 0.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace survplan
