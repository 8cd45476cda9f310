#pragma once
// Path segments: a cubic Bézier curve, a straight line, a circular arc climbing linearly (a helix).
// Each is parameterised by u in [0, 1] and gives position and first and second derivatives.
#include <string_view>
#include <variant>

#include "survplan/model/bezier.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

struct LineSegment {
  Vec3 from, to;

  Vec3 position(double u) const { return from + u * (to - from); }
  Vec3 derivative(double /*u*/) const { return to - from; }
  Vec3 derivative2(double /*u*/) const { return Vec3::Zero(); }
  double length() const { return (to - from).norm(); }
  const Vec3& start() const { return from; }
  const Vec3& end() const { return to; }
};

/// Circular arc of the horizontal plane, z linear in the angle.
struct ArcSegment {
  Vec2 center = Vec2::Zero();
  double radius = 0.0;
  double start_angle = 0.0;  ///< [rad]
  double sweep = 0.0;        ///< signed angle [rad], counter-clockwise positive
  double z0 = 0.0, z1 = 0.0;

  Vec3 position(double u) const;
  Vec3 derivative(double u) const;
  Vec3 derivative2(double u) const;
  double length() const;
  Vec3 start() const { return position(0.0); }
  Vec3 end() const { return position(1.0); }
};

using Segment = std::variant<CubicBezier, LineSegment, ArcSegment>;

Vec3 position(const Segment& s, double u);
Vec3 derivative(const Segment& s, double u);
Vec3 derivative2(const Segment& s, double u);
Vec3 start_point(const Segment& s);
Vec3 end_point(const Segment& s);
double length(const Segment& s);
/// "bezier", "line" or "arc": the kind's name in solution files.
std::string_view kind_name(const Segment& s);
/// A lower bound of the distance from q to the segment, far cheaper than closest_point: the box of the control
/// points of a Bézier curve, the exact distance to a line, the cylinder shell and z range of an arc.
double distance_lower_bound(const Segment& s, const Vec3& q);
/// Closest point of the segment to q (exact for Bézier and line; arcs by sampling and golden-section refinement).
ClosestPoint closest_point(const Segment& s, const Vec3& q);

}  // namespace survplan
