#include "survplan/core/path.hpp"

#include <iterator>

#include <fmt/format.h>

#include "survplan/core/files.hpp"

#include <limits>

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

std::string path_csv(const Path& path, int per_segment) {
  std::string out = "segment,u,x,y,z\n";
  for (std::size_t k = 0; k < path.segments.size(); ++k)
    for (int i = 0; i <= per_segment; ++i) {
      const double u = static_cast<double>(i) / per_segment;
      const Vec3 p = position(path.segments[k], u);
      fmt::format_to(std::back_inserter(out), "{},{:.4g},{:.7g},{:.7g},{:.7g}\n", k, u, p.x(), p.y(), p.z());
    }
  return out;
}

void write_path_csv(const Path& path, int per_segment, const std::string& file) {
  write_file_atomically(file, path_csv(path, per_segment));
}

}  // namespace survplan
