#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "random_cases.hpp"
#include "survplan/model/smooth_chain.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"

namespace survplan {
namespace {

struct Case {
  Problem problem;
  Solution solution;
};

// A Catmull-Rom tour through a few locations at delta = 0, with its TTE.
Case good_case(bool climb) {
  Case c;
  const double z = climb ? 9.0 : 5.0;
  c.problem.instance.locations = {{Vec3(0, 0, 5), {}}, {Vec3(30, 5, z), {}}, {Vec3(40, 30, 5), {}},
                                  {Vec3(10, 35, z), {}}};
  c.solution.limits = c.problem.limits;
  c.solution.sequence = {0, 1, 2, 3};
  for (const auto i : c.solution.sequence) c.solution.waypoints.push_back(c.problem.instance.locations[i].position);
  c.solution.path = catmull_rom_tour(c.solution.waypoints);
  c.solution.tte_s = VelocityProfiler(c.problem.limits).travel_time(c.solution.path);
  return c;
}

bool mentions(const VerificationReport& r, const std::string& text) {
  for (const auto& v : r.violations)
    if (v.find(text) != std::string::npos) return true;
  return false;
}

TEST(Verification, AcceptsAProfiledTour) {
  for (const bool climb : {false, true}) {
    const Case c = good_case(climb);
    const VerificationReport r = verify(c.problem, c.solution);
    EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations.front());
    EXPECT_LE(r.max_speed_horiz, 5.0 * 1.001);
    EXPECT_GT(r.max_speed_horiz, 4.0);
  }
}

TEST(Verification, RejectsATrajectoryThatIsTooFast) {
  const Case c = good_case(true);
  auto states = VelocityProfiler(c.problem.limits).trajectory(c.solution.path).sample(0.01);
  for (auto& s : states) s.t *= 0.9;  // the same path 10 % faster
  VerificationReport r;
  verify_trajectory(c.problem, c.solution, states, r);
  EXPECT_TRUE(mentions(r, "horizontal speed exceeds 5 m/s")) << r.violations.size();
  EXPECT_TRUE(mentions(r, "horizontal acceleration exceeds"));
  EXPECT_TRUE(mentions(r, "tte_s"));
}

TEST(Verification, RejectsAMissedLocation) {
  Case c = good_case(false);
  c.problem.instance.locations.push_back({Vec3(100, 100, 5), {}});
  c.problem.delta = 2.0;
  const VerificationReport r = verify(c.problem, c.solution);
  EXPECT_TRUE(mentions(r, "location 4 at (100.000, 100.000, 5.000)"));
  EXPECT_TRUE(mentions(r, "sequence is not a permutation"));
  // Within its radius it is seen.
  c.problem.instance.locations.back() = {Vec3(30, 6.9, 5), {}};
  c.solution.sequence.clear();
  EXPECT_TRUE(verify(c.problem, c.solution).ok());
}

TEST(Verification, RejectsAGapAndAnOpenTour) {
  Case c = good_case(false);
  auto& curve = std::get<CubicBezier>(c.solution.path.segments[1]);
  curve.b[0] += Vec3(0.5, 0, 0);
  curve.b[1] += Vec3(0.5, 0, 0);
  const VerificationReport r = verify(c.problem, c.solution);
  EXPECT_TRUE(mentions(r, "gap of 0.5 m between path[0] and path[1]"));
  c = good_case(false);
  std::get<CubicBezier>(c.solution.path.segments.back()).b[3] += Vec3(0, 1, 0);
  EXPECT_TRUE(mentions(verify(c.problem, c.solution), "path ends at"));
}

TEST(Verification, RejectsAKinkBetweenBezierCurves) {
  Case c = good_case(false);
  auto& curve = std::get<CubicBezier>(c.solution.path.segments[2]);
  curve.b[1] += Vec3(0, 3, 0);
  EXPECT_TRUE(mentions(verify(c.problem, c.solution), "not G1 between path[1] and path[2]"));
}

TEST(Verification, RejectsATrajectoryNotAtRestOrAwayFromTheDepot) {
  const Case c = good_case(false);
  auto states = VelocityProfiler(c.problem.limits).trajectory(c.solution.path).sample(0.01);
  states.front().velocity = Vec3(1, 0, 0);
  states.back().position += Vec3(0, 0, 1);
  VerificationReport r;
  verify_trajectory(c.problem, c.solution, states, r);
  EXPECT_TRUE(mentions(r, "first row (t = 0.000 s) is not at rest"));
  EXPECT_TRUE(mentions(r, "last row"));
}

TEST(Verification, ADepotWithItsOwnRadiusRelaxesWhereTheTourStarts) {
  Case c = good_case(false);
  const Vec3 shift(0.3, 0.0, 0.0);
  for (auto& seg : c.solution.path.segments) {
    auto& curve = std::get<CubicBezier>(seg);
    for (auto& p : curve.b) p += shift;
  }
  c.solution.sequence.clear();
  c.problem.delta = 0.5;
  EXPECT_TRUE(mentions(verify(c.problem, c.solution), "path starts at"));
  c.problem.instance.locations[0].radius = 0.4;  // the depot's own radius, as in the DTSPN instances
  const VerificationReport r = verify(c.problem, c.solution);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.violations.front());
}

TEST(Verification, WaypointsMustBeOnThePathAndInsideTheirRadius) {
  Case c = good_case(false);
  c.solution.waypoints[2] += Vec3(0, 0, 0.5);
  const VerificationReport r = verify(c.problem, c.solution);
  EXPECT_TRUE(mentions(r, "waypoints[2]"));
  EXPECT_TRUE(mentions(r, "off the path"));
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// model/src/path.cpp's PathIndex against the brute force it stands in for (Path::closest_point): on random chains of
// lines, Bézier curves and arcs, every query's distance is the same whenever one lies within the reach, and the
// fallback is the brute force's otherwise.
TEST(PathIndex, FindsWhatTheWholePathsClosestPointFinds) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < 20; ++c) {
    Path path;
    Vec3 at(0, 0, 5);
    for (int k = 0; k < 200; ++k) {
      const Vec3 next = at + Vec3(8 * u(rng), 8 * u(rng), 0.5 * u(rng));
      if (k % 3 == 0) {
        path.segments.emplace_back(LineSegment{at, next});
      } else if (k % 3 == 1) {
        path.segments.emplace_back(CubicBezier{{at, at + Vec3(3 * u(rng), 3 * u(rng), 0), next + Vec3(3 * u(rng), 3 * u(rng), 0), next}});
      } else {
        ArcSegment a;
        a.center = Vec2(at.x() + 2.0, at.y()), a.radius = 2.0, a.start_angle = M_PI, a.sweep = 2.0 * u(rng);
        a.z0 = a.z1 = at.z();
        path.segments.emplace_back(a);
        at = a.end();
        continue;
      }
      at = next;
    }
    const PathIndex index(path);
    for (int q = 0; q < 100; ++q) {
      const Vec3 p = start_point(path.segments[static_cast<std::size_t>(q) % path.size()]) +
                     Vec3(6 * u(rng), 6 * u(rng), 2 * u(rng));
      const double truth = path.closest_point(p).closest.distance;
      for (const double reach : {0.5, 2.0, 10.0, 1e9}) {
        const double found = index.closest_within(p, reach).closest.distance;
        EXPECT_NEAR(found, truth, 1e-12) << "case " << c << " query " << q << " reach " << reach;
      }
    }
  }
}

}  // namespace
}  // namespace survplan
