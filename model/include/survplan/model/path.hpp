#pragma once
// A path: the ordered list of segments the vehicle flies. The one path interface of the project: the velocity
// profile, the trajectory export and the verifier depend only on it, never on how a solver made it.
#include <string>
#include <vector>

#include "survplan/model/plane_grid.hpp"
#include "survplan/model/segment.hpp"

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

/// A grid over a path's segments in the plane (each under the box that holds it: a Bézier curve's control points,
/// a line's ends, an arc's circle), for the closest point of many queries: a query near the path looks at the few
/// segments of the cells around it, not at every segment (issue #35, finding 7: the verifier's n queries over n
/// segments took most of a 2-s limit at 2·10^4 locations).
class PathIndex {
public:
  explicit PathIndex(const Path& path);
  /// The closest point of the path to q where one lies within `reach` (the same point Path::closest_point finds
  /// then); else the whole path's closest point, by Path::closest_point.
  PathPoint closest_within(const Vec3& q, double reach) const;

private:
  const Path& path_;
  PlaneGrid grid_;  // the segments' boxes
};

}  // namespace survplan
