#pragma once
// A fast upper estimate of a tour's flight time through fixed waypoints, after the point-mass model of Teissing,
// Novosad, Penicka and Saska, "Real-time planning of minimum-time trajectories for agile UAV flight" (RA-L 2024):
// each axis is a double integrator with its own bounds, every leg takes the least time all three axes can share,
// and the velocities at the waypoints are searched to shorten the total (docs/bounds.md, section 5). The horizontal
// budget is split evenly, v_h / sqrt(2) and a_h / sqrt(2) per axis, so the flight keeps the norm limits: a feasible
// flight, hence at least the order's optimum with these waypoints. Order-search can screen orders by it.
#include <array>
#include <vector>

#include "survplan/model/limits.hpp"
#include "survplan/model/path.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

/// One axis's bounds: |acceleration| <= accel, |velocity| <= speed.
struct AxisLimits {
  double accel = 1.0, speed = 1.0;
};

/// The least time from (0, v0) to (distance, v1) on one axis; v0, v1 within the speed bound.
double axis_min_time(double distance, double v0, double v1, const AxisLimits& limits);

/// The least time T >= `from` at which every axis of `leg` can go from v0 to v1 (the earliest common time: an
/// axis that could arrive sooner is slowed, which is always possible once T is outside the times it cannot meet).
double leg_time(const Vec3& leg, const Vec3& v0, const Vec3& v1, const std::array<AxisLimits, 3>& axes);

struct PointMassFlight {
  std::vector<double> leg_s;  ///< each leg's duration (waypoint k to k + 1, the last back to the first)
  std::vector<Vec3> velocity; ///< at each waypoint (at rest at the first)
  std::vector<Vec3> waypoints; ///< the points flown through (the input's, or where the search moved them)
  double duration_s = 0.0;
  int sweeps = 0;             ///< of the velocity search
  /// The flight as cubic pieces of constant acceleration, joint to joint: every axis's profile at its leg's time.
  Path path;
  std::vector<double> piece_s;   ///< each piece's duration
};

/// The closed tour through `waypoints` (the first the depot, left and reached at rest), with the velocities at the
/// others searched coordinate by coordinate with a shrinking step until no step shortens it.
PointMassFlight point_mass_flight(const std::vector<Vec3>& waypoints, const VehicleLimits& limits,
                                  bool with_path = false);
/// The balls the visit points may lie in, one per waypoint (the first, the depot's, of radius 0).
struct VisitBalls {
  std::vector<Vec3> centre;
  std::vector<double> radius;
  bool planar = true;  ///< the points move horizontally only
};
/// The same from the visit points `start`, each free in its ball: the points are searched with the velocities.
/// Still a feasible flight, so at least the order's optimum through these balls. Throws std::invalid_argument
/// unless there is one ball per point.
PointMassFlight point_mass_flight(const std::vector<Vec3>& start, const VisitBalls& balls, const VehicleLimits& limits,
                                  bool with_path = false);

}  // namespace survplan
