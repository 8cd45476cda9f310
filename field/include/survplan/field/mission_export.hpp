#pragma once
// Missions an autopilot loads, from a solution placed on the Earth (docs/field.md): QGroundControl's .plan (JSON),
// MAVLink's plain-text `QGC WPL 110`, GeoJSON (RFC 7946) of the flown path and KML for Google Earth. The waypoints
// are the tour's own visit points (where each location is seen) or samples of its timed trajectory, never the
// locations' centres unless delta is 0. Every mission takes off at its vehicle's depot, which is its home, and lands
// there; altitudes are above that home.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "survplan/geodesy/geodesy.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/model/trajectory.hpp"

namespace survplan {

enum class MissionFormat { plan, wpl, geojson, kml };
enum class MissionWaypoints { visits, samples };
enum class Firmware { px4, ardupilot };

/// "plan", "wpl", "geojson", "kml"; "visits", "samples"; "px4", "ardupilot". Throw InputError naming the accepted
/// words otherwise.
MissionFormat parse_mission_format(const std::string& name);
MissionWaypoints parse_mission_waypoints(const std::string& name);
Firmware parse_firmware(const std::string& name);
const char* firmware_name(Firmware f);

/// The lowest altitude above home a mission may fly at between take-off and landing [m]: PX4's default take-off
/// altitude MIS_TAKEOFF_ALT, below which its mission feasibility check refuses a take-off ("Takeoff altitude too low").
inline constexpr double kMinFlightAltitude = 2.5;

struct MissionOptions {
  MissionWaypoints waypoints = MissionWaypoints::visits;
  double sample_step_s = 1.0;        ///< between path samples (waypoints = samples) [s]
  double acceptance_radius_m = 1.0;  ///< a waypoint counts as reached within this [m] (PX4; ArduPilot ignores it)
  Firmware firmware = Firmware::px4;
};

/// Where one vehicle's mission lies on the Earth: the solution's frame placed by its depot, this vehicle's home (its
/// own depot's ground point: the take-off and landing point) and the altitude a planar tour is lifted to
/// (--altitude). z is the altitude above the ground at the take-off point (0 for every row of an instance read from a
/// map's ground heights); a depot at z > 0 is where the tour starts after the take-off's climb.
struct MissionFrame {
  MapFrame map;
  Vec3 home = Vec3::Zero();  ///< the vehicle's depot in the solution's frame (its ground point is home)
  double lift_m = 0.0;       ///< added to every altitude: the flight altitude of a planar tour

  /// Latitude and longitude of a point, its altitude above home (lift included).
  GeoPoint to_geo(const Vec3& p) const;
  /// The point of the solution's frame at a geographic position with an altitude above home (the inverse).
  Vec3 to_local(const GeoPoint& g, const std::string& where = "a point") const;
  GeoPoint home_geo() const { return to_geo(home); }
  /// Home's height above the WGS84 ellipsoid and above mean sea level, where the origin's height is known; the
  /// latter throws InputError when no geoid is installed (geoid.hpp).
  std::optional<double> home_ellipsoidal_height() const { return map.ellipsoidal_height(Vec3(home.x(), home.y(), 0.0)); }
  std::optional<double> home_amsl() const;
};

/// The frame of one vehicle: `origin` places the solution's depot (row 0, `anchor`), `home` is the vehicle's depot,
/// and `flight_altitude` (--altitude) is required for a planar tour (every row at altitude 0) and refused for one
/// with altitudes of its own. Throws InputError with the reason.
MissionFrame mission_frame(const GeoOrigin& origin, const Vec3& anchor, const Problem& problem,
                           std::optional<double> flight_altitude);

struct MissionWaypoint {
  GeoPoint point;              ///< latitude, longitude, altitude above home
  Vec3 local = Vec3::Zero();   ///< the same point in the solution's frame [m], without the lift
  double time_s = 0.0;         ///< when the trajectory passes it
  double speed_mps = 0.0;      ///< the trajectory's speed there
  double leg_speed_mps = 0.0;  ///< the horizontal speed the mission commands from the previous waypoint on (0 first)
};

/// What an export is made of: the solution, its problem (the locations and their radii), its timed trajectory and
/// the frame that places it on the Earth.
struct MissionSource {
  const Solution& solution;
  const Problem& problem;
  const Trajectory& trajectory;
  const MissionFrame& frame;
};

/// The mission's waypoints in flight order, home first and last. A leg's commanded speed is the highest horizontal
/// speed the trajectory reaches on it, within [min(1, v_horiz), v_horiz]: the autopilot never flies a leg faster
/// than the tour does, nor stops on one. Samples below kMinFlightAltitude at the start and the end are left to the
/// take-off and the landing; a waypoint below it in between is refused.
std::vector<MissionWaypoint> mission_waypoints(const MissionSource& source, const MissionOptions& options);

/// One mission item as MAVLink holds it (common.xml): command, frame and seven parameters (NaN: unset).
struct MissionItem {
  int command = 0, frame = 0;
  std::array<double, 7> params{};
};

// MAVLink's numbers (common.xml): the commands and frames survplan writes and replay flies.
inline constexpr int kNavWaypoint = 16, kNavReturnToLaunch = 20, kNavLand = 21, kNavTakeoff = 22;
inline constexpr int kDoChangeSpeed = 178;
inline constexpr int kFrameGlobal = 0, kFrameMission = 2, kFrameGlobalRelativeAlt = 3;

/// A waypoint mission as an autopilot holds it: home and the items.
struct Mission {
  double home_latitude = 0.0, home_longitude = 0.0;
  std::optional<double> home_amsl_m;  ///< home's altitude above mean sea level, where the file gives one
  std::vector<MissionItem> items;
  std::optional<Firmware> firmware;   ///< a .plan's firmwareType, where it names PX4 or ArduPilot
  double cruise_speed_mps = 0.0;      ///< a .plan's cruiseSpeed (0: not given)
};

/// The items survplan writes: a take-off at home to the first waypoint's altitude, then per waypoint a speed
/// change (MAV_CMD_DO_CHANGE_SPEED, ground speed) and the waypoint (pass-through, acceptance radius, yaw unset), then
/// a landing at home (MAV_CMD_NAV_LAND at its latitude and longitude).
Mission make_mission(const MissionSource& source, const std::vector<MissionWaypoint>& waypoints,
                     const MissionOptions& options);

/// What an autopilot flies through the waypoints, for the common profile to time at the solution's limits:
/// straight legs between them, stopping at each (`stop`), or passing through each (`stop` false), the corner cut
/// inside its acceptance radius by the cubic that degree-elevates the quadratic with the waypoint as middle control
/// point, from the radius (at most half of each leg) before it to the radius after. That curve passes within half
/// the radius of the waypoint; home, first and last, is a stop. Collinear waypoints add no corner.
Path waypoint_flight(const std::vector<MissionWaypoint>& waypoints, double acceptance_radius_m, bool stop);

/// The file's text.
std::string mission_file(MissionFormat format, const MissionSource& source, const Mission& mission,
                         const std::vector<MissionWaypoint>& waypoints, const MissionOptions& options);

}  // namespace survplan
