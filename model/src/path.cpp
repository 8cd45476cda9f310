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

struct Box2 {
  double x0, y0, x1, y1;
};

Box2 box_of(const Segment& s) {
  return std::visit(
      [](const auto& g) -> Box2 {
        using T = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<T, CubicBezier>) {
          Box2 b{g.b[0].x(), g.b[0].y(), g.b[0].x(), g.b[0].y()};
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

constexpr std::size_t kMaxCellsPerSide = 2048;
constexpr std::size_t kMaxCellsPerSegment = 4096;

}  // namespace

PathIndex::PathIndex(const Path& path) : path_(path), seen_(path.size(), 0) {
  if (path.empty()) return;
  std::vector<Box2> boxes;
  Box2 all = box_of(path.segments.front());
  for (const Segment& s : path.segments) {
    boxes.push_back(box_of(s));
    const Box2& b = boxes.back();
    all = {std::min(all.x0, b.x0), std::min(all.y0, b.y0), std::max(all.x1, b.x1), std::max(all.y1, b.y1)};
  }
  // About one cell per segment over the path's box, at most kMaxCellsPerSide a side.
  const double w = std::max(all.x1 - all.x0, 1e-9), h = std::max(all.y1 - all.y0, 1e-9);
  cell_ = std::max({std::sqrt(w * h / static_cast<double>(path.size())), w / kMaxCellsPerSide, h / kMaxCellsPerSide, 1e-9});
  x0_ = all.x0, y0_ = all.y0;
  nx_ = static_cast<std::size_t>(w / cell_) + 1, ny_ = static_cast<std::size_t>(h / cell_) + 1;
  cells_.resize(nx_ * ny_);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto cx0 = static_cast<std::size_t>((boxes[i].x0 - x0_) / cell_), cx1 = static_cast<std::size_t>((boxes[i].x1 - x0_) / cell_);
    const auto cy0 = static_cast<std::size_t>((boxes[i].y0 - y0_) / cell_), cy1 = static_cast<std::size_t>((boxes[i].y1 - y0_) / cell_);
    if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) > kMaxCellsPerSegment) {
      everywhere_.push_back(i);
      continue;
    }
    for (std::size_t y = cy0; y <= std::min(cy1, ny_ - 1); ++y)
      for (std::size_t x = cx0; x <= std::min(cx1, nx_ - 1); ++x) cells_[y * nx_ + x].push_back(i);
  }
}

PathPoint PathIndex::closest_within(const Vec3& q, double reach) const {
  PathPoint best;
  best.closest.distance = std::numeric_limits<double>::infinity();
  if (path_.empty() || !(reach >= 0.0) || !std::isfinite(reach) || reach / cell_ > 64.0) return path_.closest_point(q);
  ++stamp_;
  const auto look = [&](std::size_t i) {
    if (seen_[i] == stamp_) return;
    seen_[i] = stamp_;
    if (distance_lower_bound(path_.segments[i], q) >= best.closest.distance) return;
    const ClosestPoint cp = survplan::closest_point(path_.segments[i], q);
    if (cp.distance < best.closest.distance || (cp.distance == best.closest.distance && i < best.segment))
      best = {i, cp};
  };
  const auto clamp_cell = [](double v, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(n - 1)));
  };
  const double fx0 = (q.x() - reach - x0_) / cell_, fx1 = (q.x() + reach - x0_) / cell_;
  const double fy0 = (q.y() - reach - y0_) / cell_, fy1 = (q.y() + reach - y0_) / cell_;
  if (fx1 >= 0.0 && fy1 >= 0.0 && fx0 < static_cast<double>(nx_) && fy0 < static_cast<double>(ny_)) {
    for (std::size_t y = clamp_cell(fy0, ny_); y <= clamp_cell(fy1, ny_); ++y)
      for (std::size_t x = clamp_cell(fx0, nx_); x <= clamp_cell(fx1, nx_); ++x)
        for (const std::size_t i : cells_[y * nx_ + x]) look(i);
  }
  for (const std::size_t i : everywhere_) look(i);
  if (best.closest.distance <= reach) return best;
  return path_.closest_point(q);
}

}  // namespace survplan
