#pragma once
// A waypoint mission flown as an autopilot's mission logic flies it (docs/field.md, "Replay"): a model of PX4's and
// ArduPilot's multicopter missions, not the autopilot. It reads a QGroundControl .plan or a `QGC WPL 110` file,
// whoever wrote it, and flies its items within the vehicle's limits: take-off straight up, straight legs at each
// speed item's ground speed, corners cut inside the firmware's acceptance radius, holds, landing and return to
// launch with the firmware's default descent speeds. Wind and the controller's tracking error are not modelled.
#include <string>
#include <vector>

#include "survplan/model/limits.hpp"
#include "survplan/field/mission_export.hpp"
#include "survplan/model/polyline_index.hpp"
#include "survplan/model/trajectory.hpp"

namespace survplan {

/// The firmware rules replay follows, each a parameter's default in that firmware's source (docs/field.md cites them).
struct FirmwareRules {
  double default_acceptance_m;  ///< PX4 NAV_ACC_RAD (param2 = 0); ArduPilot WPNAV_RADIUS (param2 always ignored)
  bool item_acceptance;         ///< whether a waypoint's param2 sets its acceptance radius (PX4 yes, ArduPilot no)
  double default_speed_mps;     ///< horizontal cruise before any speed item: PX4 MPC_XY_CRUISE, ArduPilot WPNAV_SPEED
  double takeoff_speed_mps;     ///< PX4 MPC_TKO_SPEED; ArduPilot WPNAV_SPEED_UP
  double climb_speed_mps;       ///< PX4 MPC_Z_V_AUTO_UP; ArduPilot WPNAV_SPEED_UP
  double descent_speed_mps;     ///< PX4 MPC_Z_V_AUTO_DN; ArduPilot WPNAV_SPEED_DN
  double land_speed_mps;        ///< PX4 MPC_LAND_SPEED; ArduPilot LAND_SPEED
  double land_slow_altitude_m;  ///< below it the land speed: PX4 MPC_LAND_ALT2; ArduPilot LAND_ALT_LOW
  double land_blend_altitude_m; ///< PX4 MPC_LAND_ALT1: from it down to the slow altitude the speed falls linearly
  double rtl_altitude_m;        ///< return altitude: PX4 RTL_RETURN_ALT; ArduPilot RTL_ALT
};
FirmwareRules firmware_rules(Firmware f);

/// Reads a mission: a QGroundControl .plan (JSON; simple items, and the items of complex ones such as a survey's
/// TransectStyleComplexItem) or a `QGC WPL 110` file, whatever wrote it. Throws InputError naming the file and the
/// item or line that is not what these formats' published rules allow (docs/field.md lists the rules checked).
Mission read_mission(const std::string& text, const std::string& source);

struct ReplayOptions {
  Firmware firmware = Firmware::px4;
  VehicleLimits limits;
};

struct ReplayedFlight {
  /// The flight in home's frame: x east and y north on the tangent plane at home, z above home; from the start of
  /// the take-off to the touchdown, about every 0.1 m of path, holds included.
  std::vector<TrajectoryState> states;
  double duration_s = 0.0;
  double takeoff_latitude = 0.0, takeoff_longitude = 0.0, landing_latitude = 0.0, landing_longitude = 0.0;
  double lowest_altitude_m = 0.0, highest_altitude_m = 0.0;  ///< above home, from the take-off's top to the landing
  double energy_wh = 0.0;                                     ///< energy.hpp's model over the states
  std::size_t ignored_items = 0;                              ///< DO_ commands replay does not fly (camera, ROI, ...)
};

/// Flies the mission. Throws InputError for what replay does not model: a navigation command other than take-off,
/// waypoint, land and return to launch, a terrain frame, a jump; or for a mission without a take-off.
ReplayedFlight replay(const Mission& mission, const ReplayOptions& options);

/// The point of home's frame at a geographic position and an altitude above home (the frame of ReplayedFlight).
Vec3 home_frame_point(const Mission& mission, const GeoPoint& p, const std::string& where = "a point");

/// The closest the flight comes to a point [m], along the polyline of its states.
double closest_approach(const ReplayedFlight& flight, const Vec3& point);

/// How far outside `radius` the flight of `mission` passes `location`, a point of the solution's frame that
/// `frame` places on the Earth [m]; at most 0 where the flight sees it. `flight` indexes the states of
/// `replay(mission)`, built once for every location. `where` names the location in errors.
double miss_m(const PolylineIndex& flight, const Mission& mission, const MissionFrame& frame, const Vec3& location,
              double radius, const std::string& where = "a location");

}  // namespace survplan
