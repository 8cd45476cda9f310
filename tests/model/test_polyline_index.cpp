#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "survplan/model/polyline_index.hpp"

namespace survplan {
namespace {

double brute_force(const std::vector<TrajectoryState>& s, const Vec3& q) {
  if (s.size() == 1) return (s.front().position - q).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const Vec3 a = s[k].position, d = s[k + 1].position - a;
    const double u = d.squaredNorm() > 0.0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + u * d - q).norm());
  }
  return best;
}

std::vector<TrajectoryState> states_at(const std::vector<Vec3>& points) {
  std::vector<TrajectoryState> s(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) s[k].position = points[k], s[k].t = static_cast<double>(k);
  return s;
}

// Random walks of 10 to 20 000 samples, small steps with a few long jumps and repeated points (the cases where a
// chunk's box spans many cells or none), queried on, near and far off the walk: every distance is the brute force's
// (a mutant that skips the cells left of the query, or prunes boxes by the distance instead of its square, fails).
TEST(PolylineIndex, EveryDistanceIsTheBruteForces) {
  std::mt19937_64 rng(35);
  std::uniform_real_distribution<double> step(-1.0, 1.0), area(-300.0, 300.0), unit(0.0, 1.0);
  for (const std::size_t n : {1u, 2u, 10u, 300u, 5000u, 20000u}) {
    std::vector<Vec3> points{{0.0, 0.0, 5.0}};
    while (points.size() < n) {
      const double r = unit(rng);
      const Vec3 last = points.back();
      points.push_back(r < 0.005 ? Vec3(area(rng), area(rng), 5.0 + step(rng))
                       : r < 0.02 ? last
                                  : last + Vec3(step(rng), step(rng), 0.1 * step(rng)));
    }
    const auto states = states_at(points);
    const PolylineIndex index(states);
    for (int k = 0; k < 400; ++k) {
      const double off = k % 2 == 0 ? 2.0 : 25.0;  // on the walk, and a few cells off it
      const Vec3 near = points[static_cast<std::size_t>(unit(rng) * static_cast<double>(n - 1))] +
                        Vec3(off * step(rng), off * step(rng), step(rng));
      const Vec3 q = k % 5 == 0 ? Vec3(3.0 * area(rng), 3.0 * area(rng), area(rng)) : near;
      const double truth = brute_force(states, q);
      EXPECT_NEAR(index.distance(q), truth, 1e-9) << n << " samples, query " << k;
      for (const double reach : {0.0, 0.5, 3.0, 50.0, 1e6})
        EXPECT_NEAR(index.distance_within(q, reach), truth, 1e-9) << n << " samples, reach " << reach;
    }
  }
}

TEST(PolylineIndex, NoStatesIsInfinitelyFar) {
  const std::vector<TrajectoryState> none;
  const PolylineIndex index(none);
  EXPECT_TRUE(std::isinf(index.distance(Vec3::Zero())));
  EXPECT_TRUE(std::isinf(index.distance_within(Vec3::Zero(), 1.0)));
}

}  // namespace
}  // namespace survplan
