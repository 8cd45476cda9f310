#include "survplan/model/segment.hpp"
#include "survplan/model/golden_section.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace survplan {

Vec3 ArcSegment::position(double u) const {
  const double a = start_angle + u * sweep;
  return {center.x() + radius * std::cos(a), center.y() + radius * std::sin(a), z0 + u * (z1 - z0)};
}

Vec3 ArcSegment::derivative(double u) const {
  const double a = start_angle + u * sweep;
  return {-radius * sweep * std::sin(a), radius * sweep * std::cos(a), z1 - z0};
}

Vec3 ArcSegment::derivative2(double u) const {
  const double a = start_angle + u * sweep;
  return {-radius * sweep * sweep * std::cos(a), -radius * sweep * sweep * std::sin(a), 0.0};
}

double ArcSegment::length() const { return std::hypot(radius * sweep, z1 - z0); }

Vec3 position(const Segment& s, double u) {
  return std::visit([u](const auto& seg) { return seg.position(u); }, s);
}
Vec3 derivative(const Segment& s, double u) {
  return std::visit([u](const auto& seg) { return seg.derivative(u); }, s);
}
Vec3 derivative2(const Segment& s, double u) {
  return std::visit([u](const auto& seg) { return seg.derivative2(u); }, s);
}
Vec3 start_point(const Segment& s) {
  return std::visit([](const auto& seg) -> Vec3 { return seg.start(); }, s);
}
Vec3 end_point(const Segment& s) {
  return std::visit([](const auto& seg) -> Vec3 { return seg.end(); }, s);
}
double length(const Segment& s) {
  return std::visit([](const auto& seg) { return seg.length(); }, s);
}

std::string_view kind_name(const Segment& s) {
  static constexpr std::string_view names[] = {"bezier", "line", "arc"};
  return names[s.index()];
}

namespace {

ClosestPoint closest_on_line(const LineSegment& line, const Vec3& q) {
  const Vec3 d = line.to - line.from;
  const double len2 = d.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((q - line.from).dot(d) / len2, 0.0, 1.0) : 0.0;
  const Vec3 p = line.position(u);
  return {u, (p - q).norm(), p};
}

// A helix has no closed-form closest point: sample densely, then refine the best bracket by golden section.
ClosestPoint closest_on_arc(const ArcSegment& arc, const Vec3& q) {
  // A level arc in closed form: the point at q's bearing from the centre when that lies within the sweep, else the
  // nearer end (the numeric search below took 316 evaluations; 2·10^5 Dubins arcs are verified at 10^5 locations).
  if (arc.z0 == arc.z1 && std::isfinite(arc.sweep) && arc.sweep != 0.0 && arc.radius > 0.0) {
    const Vec2 r(q.x() - arc.center.x(), q.y() - arc.center.y());
    const double span = std::abs(arc.sweep);
    double ahead = 0.0;  // from the start angle to q's bearing, in the sweep's direction, in [0, 2 pi)
    if (r.squaredNorm() > 0.0) {
      const double bearing = std::atan2(r.y(), r.x());
      ahead = std::remainder((arc.sweep > 0.0 ? bearing - arc.start_angle : arc.start_angle - bearing), 2.0 * std::numbers::pi);
      if (ahead < 0.0) ahead += 2.0 * std::numbers::pi;
    }
    double u = 0.0;
    if (ahead <= span) {
      u = std::min(1.0, ahead / span);
    } else {
      const double to_start = (arc.position(0.0) - q).squaredNorm(), to_end = (arc.position(1.0) - q).squaredNorm();
      u = to_end < to_start ? 1.0 : 0.0;
    }
    const Vec3 p = arc.position(u);
    return {u, (p - q).norm(), p};
  }
  constexpr int kSamples = 256;
  auto dist2 = [&](double u) { return (arc.position(u) - q).squaredNorm(); };
  int best = 0;
  double best_d = dist2(0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const double d = dist2(static_cast<double>(i) / kSamples);
    if (d < best_d) best_d = d, best = i;
  }
  double a = std::max(0, best - 1) / static_cast<double>(kSamples);
  double b = std::min(kSamples, best + 1) / static_cast<double>(kSamples);
  double u = golden_section(dist2, a, b, 1000, 1e-13).middle();
  if (best_d < dist2(u)) u = best / static_cast<double>(kSamples);
  const Vec3 p = arc.position(u);
  return {u, (p - q).norm(), p};
}

}  // namespace

double distance_lower_bound(const Segment& s, const Vec3& q) {
  if (const auto* c = std::get_if<CubicBezier>(&s)) return distance_lower_bound(*c, q);
  if (const auto* l = std::get_if<LineSegment>(&s)) return closest_on_line(*l, q).distance;
  const auto& a = std::get<ArcSegment>(s);
  // Every point of the arc lies on the cylinder of its radius, between its two altitudes.
  const double radial = std::abs((q.head<2>() - a.center).norm() - a.radius);
  const double below = std::min(a.z0, a.z1) - q.z(), above = q.z() - std::max(a.z0, a.z1);
  return std::hypot(radial, std::max({0.0, below, above}));
}

ClosestPoint closest_point(const Segment& s, const Vec3& q) {
  if (const auto* c = std::get_if<CubicBezier>(&s)) return closest_point(*c, q);
  if (const auto* l = std::get_if<LineSegment>(&s)) return closest_on_line(*l, q);
  return closest_on_arc(std::get<ArcSegment>(s), q);
}

}  // namespace survplan
