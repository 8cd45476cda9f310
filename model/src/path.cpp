#include "survplan/model/path.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <variant>

#include <fmt/format.h>


namespace survplan {

double Path::length() const {
  double sum = 0.0;
  for (const auto& s : segments) sum += survplan::length(s);
  return sum;
}

PathPoint Path::closest_point(const Vec3& q) const {
  PathPoint best;
  best.closest.distance = std::numeric_limits<double>::infinity();
  // The segment of the least lower bound first: its distance prunes almost every other segment by its bound.
  std::vector<double> bound(segments.size());
  std::size_t first = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    bound[i] = distance_lower_bound(segments[i], q);
    if (bound[i] < bound[first]) first = i;
  }
  if (!segments.empty()) best = {first, survplan::closest_point(segments[first], q)};
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (i == first || bound[i] >= best.closest.distance) continue;
    const ClosestPoint cp = survplan::closest_point(segments[i], q);
    if (cp.distance < best.closest.distance) best = {i, cp};
  }
  return best;
}

namespace {

PlaneBox box_of(const Segment& s) {
  return std::visit(
      [](const auto& g) -> PlaneBox {
        using T = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<T, CubicBezier>) {
          PlaneBox b{g.b[0].x(), g.b[0].y(), g.b[0].x(), g.b[0].y()};
          for (const Vec3& c : g.b) b = {std::min(b.x0, c.x()), std::min(b.y0, c.y()), std::max(b.x1, c.x()), std::max(b.y1, c.y())};
          return b;
        } else if constexpr (std::is_same_v<T, LineSegment>) {
          return {std::min(g.from.x(), g.to.x()), std::min(g.from.y(), g.to.y()), std::max(g.from.x(), g.to.x()),
                  std::max(g.from.y(), g.to.y())};
        } else {
          return {g.center.x() - g.radius, g.center.y() - g.radius, g.center.x() + g.radius, g.center.y() + g.radius};
        }
      },
      s);
}

std::vector<PlaneBox> boxes_of(const Path& path) {
  std::vector<PlaneBox> boxes;
  for (const Segment& s : path.segments) boxes.push_back(box_of(s));
  return boxes;
}

constexpr std::size_t kMaxCellsPerSegment = 4096;

}  // namespace

PathIndex::PathIndex(const Path& path) : path_(path), grid_(boxes_of(path), kMaxCellsPerSegment) {}

PathPoint PathIndex::closest_within(const Vec3& q, double reach) const {
  PathPoint best;
  best.closest.distance = std::numeric_limits<double>::infinity();
  if (!grid_.serves(reach)) return path_.closest_point(q);
  grid_.visit({q.x() - reach, q.y() - reach, q.x() + reach, q.y() + reach}, [&](std::size_t i) {
    if (distance_lower_bound(path_.segments[i], q) >= best.closest.distance) return;
    const ClosestPoint cp = survplan::closest_point(path_.segments[i], q);
    if (cp.distance < best.closest.distance || (cp.distance == best.closest.distance && i < best.segment))
      best = {i, cp};
  });
  if (best.closest.distance <= reach) return best;
  return path_.closest_point(q);
}

}  // namespace survplan
