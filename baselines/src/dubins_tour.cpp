#include "survplan/baselines/dubins_tour.hpp"

#include <algorithm>
#include <cmath>

#include "survplan/core/velocity_profile.hpp"

namespace survplan {

double tour_length(const DubinsGeometry& g, const DubinsTour& tour) {
  double sum = 0.0;
  const std::size_t n = tour.poses.size();
  for (std::size_t i = 0; i < n; ++i) sum += g.length(tour.poses[i], tour.poses[(i + 1) % n]);
  return sum;
}

Path tour_path(const DubinsGeometry& g, const DubinsTour& tour) {
  Path path;
  const std::size_t n = tour.poses.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    for (auto& s : g.segments(tour.poses[i], tour.poses[j], tour.altitude[i], tour.altitude[j])) {
      path.segments.push_back(std::move(s));
    }
  }
  return path;
}

namespace {

// The point of the disk (centre c, radius r, horizontal) minimising |a - x| + |x - b|.
Vec3 best_in_disk(const Vec3& a, const Vec3& b, const Vec3& c, double r) {
  if (r <= 0.0) return c;
  auto cost = [&](const Vec3& x) { return (a - x).head<2>().norm() + (x - b).head<2>().norm(); };
  // If the segment a-b passes through the disk, its closest point to c is as good as any.
  const Vec2 ab = (b - a).head<2>(), ac = (c - a).head<2>();
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp(ac.dot(ab) / len2, 0.0, 1.0) : 0.0;
  const Vec2 p = a.head<2>() + u * ab;
  if ((p - c.head<2>()).norm() <= r) return Vec3(p.x(), p.y(), c.z());
  // Otherwise the optimum is on the circle: golden section on the angle around the direction to p.
  const double mid = std::atan2(p.y() - c.y(), p.x() - c.x());
  auto at = [&](double t) { return Vec3(c.x() + r * std::cos(t), c.y() + r * std::sin(t), c.z()); };
  double lo = mid - M_PI / 2, hi = mid + M_PI / 2;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = cost(at(x1)), f2 = cost(at(x2));
  for (int it = 0; it < 80; ++it) {
    if (f1 < f2) hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = cost(at(x1));
    else lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = cost(at(x2));
  }
  const Vec3 best = at(0.5 * (lo + hi));
  return cost(best) < cost(at(mid)) ? best : at(mid);
}

}  // namespace

std::vector<Vec3> shorten_in_neighbourhoods(const Problem& problem, const std::vector<std::size_t>& order) {
  const std::size_t n = order.size();
  std::vector<Vec3> w;
  for (const auto i : order) w.push_back(problem.instance.locations[i].position);
  if (n < 2) return w;
  for (int sweep = 0; sweep < 1000; ++sweep) {
    double gain = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3& a = w[(k + n - 1) % n];
      const Vec3& b = w[(k + 1) % n];
      const Vec3& c = problem.instance.locations[order[k]].position;
      const double r = problem.radius(order[k]) * (1.0 - 1e-9);
      const Vec3 x = best_in_disk(a, b, c, r);
      const double before = (a - w[k]).head<2>().norm() + (w[k] - b).head<2>().norm();
      const double after = (a - x).head<2>().norm() + (x - b).head<2>().norm();
      if (after < before) gain += before - after, w[k] = x;
    }
    if (gain < 1e-9) break;
  }
  return w;
}

Solution dubins_solution(const Problem& problem, const DubinsGeometry& g, const DubinsTour& tour,
                         const std::string& solver, const std::string& parameters_json, std::uint64_t seed) {
  Solution s;
  s.solver = solver;
  s.parameters_json = parameters_json;
  s.limits = problem.limits;
  s.delta = problem.delta;
  s.rho = g.rho();
  s.seed = seed;
  s.sequence = tour.order;
  for (std::size_t k = 0; k < tour.poses.size(); ++k) {
    s.waypoints.emplace_back(tour.poses[k].x, tour.poses[k].y, tour.altitude[k]);
  }
  s.path = tour_path(g, tour);
  s.length_m = s.path.length();
  s.tte_s = VelocityProfiler(problem.limits).travel_time(s.path);
  return s;
}

}  // namespace survplan
