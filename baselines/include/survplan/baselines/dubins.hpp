#pragma once
// Shortest Dubins paths (forward-only, turning radius rho) between SE(2) poses, as segments of the path
// interface. The geometry comes from OMPL's DubinsStateSpace; every OMPL call of the project is behind this file.
#include <array>
#include <vector>

#include "survplan/model/segment.hpp"

namespace survplan {

struct Pose2 {
  double x = 0.0, y = 0.0, heading = 0.0;  ///< [m], [m], [rad]
};

/// The three parts of a Dubins path: kinds (L, S, R) and lengths [m].
struct DubinsWord {
  enum Kind { Left = 0, Straight = 1, Right = 2 };
  std::array<Kind, 3> kinds{Left, Straight, Left};
  std::array<double, 3> lengths{0.0, 0.0, 0.0};
  double start_heading = 0.0;  ///< the heading it leaves with: the start pose's, or a few microradians off (word())
  double length() const { return lengths[0] + lengths[1] + lengths[2]; }
};

class DubinsGeometry {
public:
  /// Throws InputError unless rho is finite and positive.
  explicit DubinsGeometry(double rho);
  ~DubinsGeometry();
  DubinsGeometry(const DubinsGeometry&) = delete;
  DubinsGeometry& operator=(const DubinsGeometry&) = delete;

  double rho() const { return rho_; }
  /// The shortest path from a to b. A goal within 1e-7 (m, relative to rho, and rad) of the straight ray or of a
  /// pure arc from `a` gets that simple path: there the Dubins distance jumps by 2 pi rho, and OMPL 1.5.2 can land
  /// on the wrong side of the jump for a goal that only rounding errors separate from it. A part within 1e-9 rad
  /// of a full turn is dropped: a full circle is never part of a shortest path.
  DubinsWord word(const Pose2& a, const Pose2& b) const;
  double length(const Pose2& a, const Pose2& b) const { return word(a, b).length(); }
  /// Its segments (arcs and lines; parts shorter than 1e-12 m are left out), climbing linearly from z0 to z1 along
  /// the path's length: a helix on the arcs. They end on b's position: OMPL's lengths can miss it by a few 1e-6 rho,
  /// and the longest part that can take the error (an arc within 1e-4 of rho and 1e-5 rad) absorbs it.
  std::vector<Segment> segments(const Pose2& a, const Pose2& b, double z0, double z1) const;
  /// Where the path leaving a's position with w.start_heading ends.
  static Pose2 end_pose(const Pose2& a, const DubinsWord& w, double rho);

private:
  double rho_;
  struct Ompl;
  Ompl* ompl_;
};

}  // namespace survplan
