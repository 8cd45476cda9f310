#pragma once
// A path: the ordered list of segments the vehicle flies. The one path interface of the project: the velocity
// profile, the trajectory export and the verifier depend only on it, never on how a solver made it.
#include <string>
#include <vector>

#include "survplan/core/segment.hpp"

namespace survplan {

struct PathPoint {
  std::size_t segment = 0;
  ClosestPoint closest;
};

struct Path {
  std::vector<Segment> segments;

  bool empty() const { return segments.empty(); }
  std::size_t size() const { return segments.size(); }
  double length() const;
  Vec3 start() const { return start_point(segments.front()); }
  Vec3 end() const { return end_point(segments.back()); }
  /// The point of the whole path closest to q.
  PathPoint closest_point(const Vec3& q) const;
};

/// CSV `segment,u,x,y,z`: each segment at `per_segment` + 1 evenly spaced values of u (what plots draw), written
/// atomically.
std::string path_csv(const Path& path, int per_segment);
void write_path_csv(const Path& path, int per_segment, const std::string& file);

}  // namespace survplan
