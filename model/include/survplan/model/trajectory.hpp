#pragma once
// The time-parameterised trajectory a flight controller follows: the path with the timing of its velocity profile.
#include <string>
#include <vector>

#include "survplan/model/path.hpp"

namespace survplan {

struct TrajectoryState {
  double t = 0.0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
};

/// Knots of the profile: between two knots the vehicle accelerates uniformly along the path, so that its squared
/// speed w is linear in arc length. Built by VelocityProfiler::trajectory().
class Trajectory {
public:
  struct Knot {
    std::size_t segment;  ///< index into path().segments
    double u;             ///< segment parameter
    double s;             ///< arc length from the start of the segment [m]
    double w;             ///< squared speed [m^2/s^2]
    double t;             ///< time of arrival [s]
  };

  Trajectory() = default;
  Trajectory(Path path, std::vector<Knot> knots);

  double duration() const { return knots_.empty() ? 0.0 : knots_.back().t; }
  const Path& path() const { return path_; }
  const std::vector<Knot>& knots() const { return knots_; }
  /// State at time t, clamped to [0, duration()].
  TrajectoryState at_time(double t) const;
  /// States at t = 0, dt, 2 dt, ... and a last one at t = duration().
  std::vector<TrajectoryState> sample(double dt) const;

private:
  Path path_;
  std::vector<Knot> knots_;
};

}  // namespace survplan
