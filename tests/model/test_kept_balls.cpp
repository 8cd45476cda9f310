// model/src/kept_balls.cpp: the ball reduction the length bounds rest on, against the pairs it stands in for.
#include <gtest/gtest.h>

#include <random>

#include "survplan/model/kept_balls.hpp"

namespace survplan {
namespace {

// Every pair looked at: ball j is left out when another ball lies inside it (the lower row of two equal balls
// stays).
std::vector<std::size_t> kept_rows_by_pairs(const Problem& p) {
  std::vector<std::size_t> rows{0};
  for (std::size_t j = 1; j < p.instance.size(); ++j) {
    bool implied = false;
    for (std::size_t i = 0; i < p.instance.size() && !implied; ++i) {
      if (i == j) continue;
      const double d = (p.instance.locations[i].position - p.instance.locations[j].position).norm();
      const double ri = p.radius(i), rj = p.radius(j);
      implied = d == 0.0 && ri == rj ? i < j : d + ri <= rj * (1.0 - 1e-12);
    }
    if (!implied) rows.push_back(j);
  }
  return rows;
}

// Random balls in clusters, some of their own radius (nested and equal ones among them), in 2D and 3D, from 10 to
// 3000 locations (the grid's cells hold several centres, the radii span many cells): the same balls are kept.
TEST(KeptBalls, TheSameBallsAsEveryPair) {
  std::mt19937_64 rng(36);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const std::size_t n : {10u, 200u, 3000u}) {
    for (const double height : {0.0, 20.0}) {
      Instance inst;
      inst.locations.push_back({Vec3(50, 50, 0), std::nullopt});
      while (inst.size() < n) {
        const Vec3 c(100 * unit(rng), 100 * unit(rng), height * unit(rng));
        const double r = unit(rng);
        inst.locations.push_back({c, r < 0.3 ? std::optional<double>(8.0 * unit(rng)) : std::nullopt});
        if (r > 0.9) inst.locations.push_back({c + Vec3(0.1, 0, 0), 0.5});   // inside the one before, mostly
        if (r > 0.95) inst.locations.push_back(inst.locations.back());     // an equal ball
      }
      const Problem p{inst, 2.0, {}};
      const CetspBalls kept = kept_balls(p);
      const std::vector<std::size_t> truth = kept_rows_by_pairs(p);
      EXPECT_EQ(kept.row, truth) << n << " locations, height " << height;
      EXPECT_EQ(kept.implied, p.instance.size() - truth.size());
      for (std::size_t k = 0; k < kept.row.size(); ++k) {
        EXPECT_EQ(kept.ball[k].centre, p.instance.locations[kept.row[k]].position);
        EXPECT_EQ(kept.ball[k].radius, p.radius(kept.row[k]));
      }
    }
  }
}

}  // namespace
}  // namespace survplan
