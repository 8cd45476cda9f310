#pragma once
// The trajectory as CSV: the sampled states survplan writes and reads back, and setpoint streams for offboard
// control.
#include <string>
#include <vector>

#include "survplan/model/trajectory.hpp"

namespace survplan {

/// CSV with header t,x,y,z,vx,vy,vz,ax,ay,az (`digits` significant digits; 12 by default), written atomically.
void write_trajectory_csv(const std::vector<TrajectoryState>& states, const std::string& file, int digits = 12);
std::string trajectory_csv(const std::vector<TrajectoryState>& states, int digits = 12);
/// Reads that CSV; throws InputError naming file, line and column of a bad value.
std::vector<TrajectoryState> read_trajectory_csv(const std::string& file);

/// The axes of a setpoint stream for offboard control (issue #26, step 3): ENU, the solution's own (x east, y north,
/// z the altitude above the take-off point), or NED (x north, y east, z down), the local frame PX4 and ArduPilot
/// take setpoints in. "enu" or "ned"; InputError otherwise.
enum class SetpointFrame { enu, ned };
SetpointFrame parse_setpoint_frame(const std::string& name);
/// A state's vector in that frame.
Vec3 in_frame(const Vec3& v, SetpointFrame frame);
/// The trajectory at `rate_hz` (0.1 to 1000): CSV of t and position, velocity and acceleration in `frame`, the
/// header naming the axes (t,east,north,up,v_east,...,a_up or t,north,east,down,v_north,...,a_down); the last row is
/// the end of the flight, at rest at the depot.
std::string setpoint_csv(const Trajectory& trajectory, double rate_hz, SetpointFrame frame, int digits = 10);

}  // namespace survplan
