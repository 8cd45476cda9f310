#pragma once
// The polyline through a sampled trajectory's positions, indexed for many distance queries: the verifier's
// "passes every location" check and a replayed mission's closest approach to each location.
#include <cstddef>
#include <vector>

#include "survplan/model/plane_grid.hpp"
#include "survplan/model/trajectory.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

/// Chunks of 64 consecutive samples, each with its bounding box, and a plane grid over the boxes. A query looks at
/// the chunks of the cells within its reach, then at the box nearest to it: O(chunks) at worst, a few chunks near
/// the polyline (issue #35, finding 7: the verifier at 10^5 locations, export at 12 000 waypoints). Holds a
/// reference to the states, which must outlive it.
class PolylineIndex {
public:
  explicit PolylineIndex(const std::vector<TrajectoryState>& states);
  PolylineIndex(const PolylineIndex&) = delete;
  PolylineIndex& operator=(const PolylineIndex&) = delete;

  /// The distance from q to the polyline (infinite for no states; one state is a point).
  double distance(const Vec3& q) const;
  /// The same value, found faster where it is at most `reach`: only the cells within reach are looked at first.
  double distance_within(const Vec3& q, double reach) const;

private:
  struct Chunk {
    std::size_t first, last;  // samples first..last, last shared with the next chunk
    Vec3 lo, hi;
  };
  void scan(const Chunk& c, const Vec3& q, double& best) const;

  const std::vector<TrajectoryState>& states_;
  std::vector<Chunk> chunks_;
  PlaneGrid grid_;  // the chunks' boxes, for a polyline of 64 chunks or more
  mutable std::vector<double> box_;  // per chunk: the squared distance of the query to its box
};

}  // namespace survplan
