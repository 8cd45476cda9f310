#include "survplan/baselines/stop_and_go.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "survplan/baselines/dubins_tour.hpp"
#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/baselines/sequencing.hpp"

namespace survplan {

namespace {

struct Closest {
  std::size_t leg = 0;  // from vertex leg to vertex leg + 1
  double u = 0.0;       // share of the leg
  double distance = std::numeric_limits<double>::infinity();
};

Closest closest_on_polygon(const std::vector<Vec3>& p, const Vec3& q) {
  Closest best;
  for (std::size_t s = 0; s < p.size(); ++s) {
    const SegmentPoint c = closest_on_segment(q, p[s], p[(s + 1) % p.size()]);
    if (c.distance < best.distance) best = {s, c.u, c.distance};
  }
  return best;
}

// The polygon through the balls of `rows` in order, and whether it meets every other location's ball.
NeighbourhoodPolygon solve_order(const Problem& problem, const std::vector<std::size_t>& rows, bool& meets_all,
                                 const Deadline& deadline) {
  std::vector<Ball> balls;
  std::vector<bool> vertex(problem.instance.size(), false);
  for (const auto r : rows) balls.push_back({problem.instance.locations[r].position, problem.radius(r)}), vertex[r] = true;
  OrderedTourOptions options;
  options.deadline = deadline;  // stopped early, the points are still in their balls
  NeighbourhoodPolygon polygon{rows, shortest_ordered_tour(balls, options).points, 0.0};
  polygon.length = closed_polygon_length(polygon.points);
  meets_all = true;
  for (std::size_t i = 0; i < problem.instance.size() && meets_all; ++i)
    meets_all = vertex[i] || closest_on_polygon(polygon.points, problem.instance.locations[i].position).distance <=
                                 problem.radius(i);
  return polygon;
}

}  // namespace

namespace {

bool meets_every_ball(const Problem& problem, const NeighbourhoodPolygon& polygon) {
  std::vector<bool> vertex(problem.instance.size(), false);
  for (const auto r : polygon.rows) vertex[r] = true;
  for (std::size_t i = 0; i < problem.instance.size(); ++i)
    if (!vertex[i] && closest_on_polygon(polygon.points, problem.instance.locations[i].position).distance >
                          problem.radius(i))
      return false;
  return true;
}

// Leaves out, one at a time, every vertex whose neighbours' straight leg meets its ball while the shorter polygon
// still meets every other ball: each step a shorter tour (the triangle inequality), no solve needed.
bool drop_vertices(const Problem& problem, NeighbourhoodPolygon& polygon, const Deadline& deadline) {
  bool dropped = false;
  for (std::size_t k = 1; k < polygon.rows.size() && polygon.rows.size() > 2 && !deadline.expired(); ++k) {
    const std::size_t n = polygon.points.size();
    const Vec3& a = polygon.points[k - 1];
    const Vec3 ab = polygon.points[(k + 1) % n] - a;
    const Vec3& c = problem.instance.locations[polygon.rows[k]].position;
    const double u = ab.squaredNorm() > 0.0 ? std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    if ((a + u * ab - c).norm() > problem.radius(polygon.rows[k])) continue;
    NeighbourhoodPolygon fewer = polygon;
    fewer.rows.erase(fewer.rows.begin() + static_cast<std::ptrdiff_t>(k));
    fewer.points.erase(fewer.points.begin() + static_cast<std::ptrdiff_t>(k));
    fewer.length = closed_polygon_length(fewer.points);
    if (!meets_every_ball(problem, fewer)) continue;
    polygon = std::move(fewer), dropped = true, --k;
  }
  return dropped;
}

// The shortest polygon in the order of `polygon`'s vertices, when it still meets every ball and is shorter.
bool resolve(const Problem& problem, NeighbourhoodPolygon& polygon, const Deadline& deadline) {
  bool meets_all = false;
  NeighbourhoodPolygon solved = solve_order(problem, polygon.rows, meets_all, deadline);
  if (!meets_all || !(solved.length < polygon.length)) return false;
  polygon = std::move(solved);
  return true;
}

}  // namespace

NeighbourhoodPolygon neighbourhood_polygon(const Problem& problem, const Deadline& deadline) {
  bool meets_all = true;
  NeighbourhoodPolygon best = solve_order(problem, etsp_order(problem, deadline.share(0.3)), meets_all, deadline);
  for (int round = 0; round < 100 && !deadline.expired(); ++round) {
    const bool dropped = drop_vertices(problem, best, deadline);
    if (!(dropped && resolve(problem, best, deadline))) break;
  }
  // New orders: the Euclidean tour of the polygon's own vertices (they sit where the balls are met, not at the
  // centres), solved and thinned again; kept while shorter.
  for (int round = 0; round < 20 && !deadline.expired(); ++round) {
    NeighbourhoodPolygon candidate;
    for (const auto k : local_search_tour(best.points, deadline))
      candidate.rows.push_back(best.rows[k]), candidate.points.push_back(best.points[k]);
    candidate = solve_order(problem, candidate.rows, meets_all, deadline);
    if (!meets_all) break;
    for (int thin = 0; thin < 100 && drop_vertices(problem, candidate, deadline) && resolve(problem, candidate, deadline); ++thin) {
    }
    if (!(candidate.length < best.length * (1.0 - 1e-9))) break;
    best = std::move(candidate);
  }
  return best;
}

Plan polygon_plan(const Problem& problem, const NeighbourhoodPolygon& polygon) {
  // Every location at its place along the tour: a vertex at its own, another at its closest point of a leg.
  struct Stop {
    double at;  // leg + share of it
    std::size_t row;
    Vec3 point;
  };
  std::vector<Stop> stops;
  std::vector<bool> vertex(problem.instance.size(), false);
  for (std::size_t k = 0; k < polygon.rows.size(); ++k) {
    stops.push_back({static_cast<double>(k), polygon.rows[k], polygon.points[k]});
    vertex[polygon.rows[k]] = true;
  }
  for (std::size_t i = 0; i < problem.instance.size(); ++i) {
    if (vertex[i]) continue;
    const Closest c = closest_on_polygon(polygon.points, problem.instance.locations[i].position);
    const Vec3& a = polygon.points[c.leg];
    const Vec3& b = polygon.points[(c.leg + 1) % polygon.points.size()];
    // The last leg returns to the depot: its points come before the share 1, which is the depot again.
    stops.push_back({static_cast<double>(c.leg) + std::min(c.u, 1.0 - 1e-12), i, a + c.u * (b - a)});
  }
  std::stable_sort(stops.begin(), stops.end(), [](const Stop& x, const Stop& y) { return x.at < y.at; });
  Plan plan;
  for (const auto& s : stops) plan.sequence.push_back(s.row), plan.waypoints.push_back(s.point);
  // Straight legs between distinct consecutive points; where the heading turns the profile stops the vehicle.
  std::vector<Vec3> corners;
  for (const auto& p : plan.waypoints)
    if (corners.empty() || (p - corners.back()).norm() > 1e-9) corners.push_back(p);
  while (corners.size() > 1 && (corners.back() - corners.front()).norm() <= 1e-9) corners.pop_back();
  for (std::size_t k = 0; k < corners.size() && corners.size() > 1; ++k)
    plan.path.segments.push_back(LineSegment{corners[k], corners[(k + 1) % corners.size()]});
  plan.iterations = 1;
  return plan;
}

Plan StopAndGo::plan(const PlanContext& c) const {
  Plan plan = polygon_plan(c.problem, neighbourhood_polygon(c.problem, c.deadline));
  plan.timed_out = c.deadline.expired();
  if (plan.path.empty()) plan.message = "every location is at the depot: there is nothing to fly";
  return plan;
}

}  // namespace survplan
