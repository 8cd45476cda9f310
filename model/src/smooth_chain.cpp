#include "survplan/model/smooth_chain.hpp"

#include <fmt/format.h>

#include "survplan/system/error.hpp"
#include "survplan/model/input_limits.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan {

Path catmull_rom_tour(const std::vector<Vec3>& points, double scale) {
  if (points.size() > kMaxLocations)
    throw InputError(fmt::format("a Catmull-Rom tour of {} points: at most {} (the most locations an instance has)",
                                 points.size(), kMaxLocations));
  // Refused here, where the chain is born: a NaN or huge scale or coordinate made control points that every later
  // step (the profile, the length, the verifier) either refused or spun on.
  if (!(scale >= kMinTangentScale && scale <= kMaxTangentScale))
    throw InputError(fmt::format("the tangent scale must be in [{}, {}], got {}", format_number(kMinTangentScale),
                                 format_number(kMaxTangentScale), format_number(scale)));
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!(points[i].array().abs() <= kMaxCoordinate).all())
      throw InputError(fmt::format("point {}: every coordinate must be finite and within {} m", i,
                                   format_number(kMaxCoordinate)));
  }
  std::vector<Vec3> p;
  for (const auto& q : points) {
    if (p.empty() || (q - p.back()).norm() > 1e-9) p.push_back(q);
  }
  while (p.size() > 1 && (p.back() - p.front()).norm() <= 1e-9) p.pop_back();
  if (p.size() < 2) throw InputError("a tour needs at least 2 distinct points");
  const std::size_t n = p.size();
  std::vector<Vec3> direction(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 chord = p[(i + 1) % n] - p[(i + n - 1) % n];
    // With two points the neighbours coincide: leave perpendicular to the segment in the horizontal plane.
    direction[i] = chord.norm() > 1e-12 ? chord.normalized()
                                        : Vec3(-(p[1] - p[0]).y(), (p[1] - p[0]).x(), 0.0).normalized();
  }
  Path path;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % n];
    const double l = scale * (b - a).norm() / 3.0;
    path.segments.emplace_back(CubicBezier{{a, a + l * direction[i], b - l * direction[(i + 1) % n], b}});
  }
  return path;
}

}  // namespace survplan
