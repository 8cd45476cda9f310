#include "survplan/model/kept_balls.hpp"

#include "survplan/model/plane_grid.hpp"

namespace survplan {

CetspBalls kept_balls(const Problem& problem) {
  const auto& locations = problem.instance.locations;
  const std::size_t n = locations.size();
  std::vector<Ball> all;
  std::vector<PlaneBox> centres;
  for (std::size_t i = 0; i < n; ++i) {
    all.push_back(Ball{locations[i].position, problem.radius(i)});
    const Vec3& c = locations[i].position;
    centres.push_back({c.x(), c.y(), c.x(), c.y()});
  }
  const PlaneGrid grid(centres, 1);
  CetspBalls kept;
  kept.ball.push_back(all[0]), kept.row.push_back(0);
  for (std::size_t j = 1; j < n; ++j) {
    const Ball& bj = all[j];
    // Ball i inside ball j (with a margin for rounding); of two equal balls the lower row stays.
    const auto inside = [&](std::size_t i) {
      if (i == j) return false;
      const double d = (all[i].centre - bj.centre).norm();
      const bool equal = d == 0.0 && all[i].radius == bj.radius;
      return equal ? i < j : d + all[i].radius <= bj.radius * (1.0 - 1e-12);
    };
    // Only centres within r_j of c_j in the plane can lie inside ball j.
    bool is_implied = false;
    const double r = bj.radius;
    grid.visit({bj.centre.x() - r, bj.centre.y() - r, bj.centre.x() + r, bj.centre.y() + r},
               [&](std::size_t i) { is_implied = is_implied || inside(i); });
    if (is_implied) ++kept.implied;
    else kept.ball.push_back(all[j]), kept.row.push_back(j);
  }
  return kept;
}

}  // namespace survplan
