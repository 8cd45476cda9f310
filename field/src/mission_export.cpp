#include "survplan/field/mission_export.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "survplan/system/error.hpp"
#include "survplan/geodesy/geoid.hpp"

namespace survplan {
namespace {

using nlohmann::ordered_json;

constexpr int kFirmwarePx4 = 12, kFirmwareArduPilot = 3, kVehicleQuadrotor = 2;
constexpr double kTimeStep = 0.02;  // [s] the trajectory samples that locate the visits and measure the legs
const double kNan = std::numeric_limits<double>::quiet_NaN();

std::string plan_file(const Mission& m) {
  ordered_json items = ordered_json::array();
  int id = 1;
  for (const MissionItem& it : m.items) {
    ordered_json item;
    const bool nav = it.frame == kFrameGlobalRelativeAlt;
    if (nav) item["AMSLAltAboveTerrain"] = nullptr, item["Altitude"] = it.params[6], item["AltitudeMode"] = 1;
    item["autoContinue"] = true;
    item["command"] = it.command;
    item["doJumpId"] = id++;
    item["frame"] = it.frame;
    item["params"] = ordered_json::array();
    for (const double p : it.params) item["params"].push_back(std::isnan(p) ? ordered_json(nullptr) : ordered_json(p));
    item["type"] = "SimpleItem";
    items.push_back(std::move(item));
  }
  ordered_json mission{{"cruiseSpeed", m.cruise_speed_mps},
                       {"firmwareType", m.firmware == Firmware::ardupilot ? kFirmwareArduPilot : kFirmwarePx4},
                       {"globalPlanAltitudeMode", 1},
                       {"hoverSpeed", m.cruise_speed_mps},
                       {"items", items},
                       {"plannedHomePosition", {m.home_latitude, m.home_longitude, m.home_amsl_m.value_or(0.0)}},
                       {"vehicleType", kVehicleQuadrotor},
                       {"version", 2}};
  ordered_json plan{{"fileType", "Plan"},
                    {"geoFence", {{"circles", ordered_json::array()}, {"polygons", ordered_json::array()}, {"version", 2}}},
                    {"groundStation", "QGroundControl"},
                    {"mission", mission},
                    {"rallyPoints", {{"points", ordered_json::array()}, {"version", 2}}},
                    {"version", 1}};
  return plan.dump(4) + "\n";
}

// QGC WPL 110: index, current, frame, command, param1..7, autocontinue; item 0 is home, its altitude above mean sea
// level (frame 0). An unset parameter is written "nan", as the .plan's null: both keep the heading mode (yaw).
std::string wpl_file(const Mission& m) {
  std::string out = "QGC WPL 110\n";
  out += fmt::format("0\t1\t{}\t{}\t0\t0\t0\t0\t{:.10f}\t{:.10f}\t{:.4f}\t1\n", kFrameGlobal, kNavWaypoint,
                     m.home_latitude, m.home_longitude, m.home_amsl_m.value_or(0.0));
  int index = 1;
  for (const MissionItem& it : m.items) {
    out += fmt::format("{}\t0\t{}\t{}", index++, it.frame, it.command);
    for (std::size_t k = 0; k < 7; ++k) {
      const double p = it.params[k];
      out += std::isnan(p) ? std::string("\tnan") : k == 4 || k == 5 ? fmt::format("\t{:.10f}", p) : fmt::format("\t{:.6g}", p);
    }
    out += "\t1\n";
  }
  return out;
}

// RFC 7946 positions: [longitude, latitude, height above the WGS84 ellipsoid], the height only where it is known.
ordered_json position(const MissionFrame& frame, const GeoPoint& p) {
  ordered_json out{p.longitude, p.latitude};
  if (const auto h = frame.home_ellipsoidal_height()) out.push_back(*h + p.altitude);
  return out;
}

// The flown path as a LineString, or as a MultiLineString cut at the antimeridian where it crosses it (RFC 7946
// section 3.1.9), the crossing's latitude interpolated.
ordered_json flight_geometry(const MissionFrame& frame, const std::vector<GeoPoint>& points) {
  std::vector<ordered_json> parts(1, ordered_json::array());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0 && std::abs(points[i].longitude - points[i - 1].longitude) > 180.0) {
      const GeoPoint& a = points[i - 1];
      const GeoPoint& b = points[i];
      const double side = a.longitude > 0.0 ? 180.0 : -180.0;
      const double b_lon = b.longitude + 2.0 * side;  // b's longitude on a's side of the line
      const double f = (side - a.longitude) / (b_lon - a.longitude);
      GeoPoint at{a.latitude + f * (b.latitude - a.latitude), side, a.altitude + f * (b.altitude - a.altitude)};
      parts.back().push_back(position(frame, at));
      at.longitude = -side;
      parts.push_back(ordered_json::array({position(frame, at)}));
    }
    parts.back().push_back(position(frame, points[i]));
  }
  if (parts.size() == 1) return {{"type", "LineString"}, {"coordinates", parts.front()}};
  return {{"type", "MultiLineString"}, {"coordinates", parts}};
}

std::string geojson_file(const MissionSource& src, const std::vector<MissionWaypoint>& w, const MissionOptions& o) {
  const MissionFrame& frame = src.frame;
  ordered_json features = ordered_json::array();
  ordered_json times = ordered_json::array(), speeds = ordered_json::array(), altitudes = ordered_json::array();
  std::vector<GeoPoint> line;
  for (const TrajectoryState& s : src.trajectory.sample(o.sample_step_s)) {
    line.push_back(frame.to_geo(s.position));
    times.push_back(s.t), speeds.push_back(s.velocity.norm()), altitudes.push_back(line.back().altitude);
  }
  features.push_back({{"type", "Feature"},
                      {"geometry", flight_geometry(frame, line)},
                      {"properties",
                       {{"kind", "flight"}, {"solver", src.solution.solver}, {"tte_s", src.solution.tte_s},
                        {"times_s", times}, {"speeds_mps", speeds}, {"altitudes_above_home_m", altitudes}}}});
  for (std::size_t k = 0; k < w.size(); ++k)
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Point"}, {"coordinates", position(frame, w[k].point)}}},
                        {"properties",
                         {{"kind", "waypoint"}, {"index", k}, {"time_s", w[k].time_s}, {"speed_mps", w[k].speed_mps},
                          {"leg_speed_mps", w[k].leg_speed_mps}, {"altitude_above_home_m", w[k].point.altitude}}}});
  const Instance& inst = src.problem.instance;
  for (std::size_t i = 0; i < inst.size(); ++i) {
    const GeoPoint g = frame.to_geo(inst.locations[i].position);
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Point"}, {"coordinates", position(frame, g)}}},
                        {"properties",
                         {{"kind", i == 0 ? "depot" : "location"}, {"row", i}, {"radius_m", src.problem.radius(i)},
                          {"altitude_above_home_m", g.altitude}}}});
  }
  return ordered_json{{"type", "FeatureCollection"}, {"features", features}}.dump(1) + "\n";
}

// KML altitudes: above mean sea level ("absolute", KML 2.2 section 9.1) where home's is known, else above the ground
// ("relativeToGround"), which is above home only over flat ground.
std::string kml_file(const MissionSource& src, const std::vector<MissionWaypoint>& w, const MissionOptions& o,
                     const Mission& m) {
  const std::optional<double> home = m.home_amsl_m;
  const std::string mode = home ? "absolute" : "relativeToGround";
  const auto coordinates = [&](const GeoPoint& p) {
    return fmt::format("{:.10f},{:.10f},{:.4f}", p.longitude, p.latitude, p.altitude + home.value_or(0.0));
  };
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n";
  out += fmt::format("<name>survplan {} tour, TTE {:.3f} s</name>\n", src.solution.solver, src.solution.tte_s);
  out += "<Placemark>\n<name>flight</name>\n<LineString>\n<altitudeMode>" + mode + "</altitudeMode>\n<coordinates>\n";
  for (const TrajectoryState& s : src.trajectory.sample(o.sample_step_s))
    out += coordinates(src.frame.to_geo(s.position)) + "\n";
  out += "</coordinates>\n</LineString>\n</Placemark>\n";
  for (std::size_t k = 0; k < w.size(); ++k) {
    out += fmt::format("<Placemark>\n<name>waypoint {}</name>\n<ExtendedData>\n"
                       "<Data name=\"time_s\"><value>{:.4f}</value></Data>\n"
                       "<Data name=\"speed_mps\"><value>{:.4f}</value></Data>\n"
                       "<Data name=\"altitude_above_home_m\"><value>{:.4f}</value></Data>\n</ExtendedData>\n",
                       k, w[k].time_s, w[k].speed_mps, w[k].point.altitude);
    out += "<Point>\n<altitudeMode>" + mode + "</altitudeMode>\n<coordinates>" + coordinates(w[k].point) +
           "</coordinates>\n</Point>\n</Placemark>\n";
  }
  out += "</Document>\n</kml>\n";
  return out;
}

}  // namespace

MissionFormat parse_mission_format(const std::string& name) {
  if (name == "plan") return MissionFormat::plan;
  if (name == "wpl") return MissionFormat::wpl;
  if (name == "geojson") return MissionFormat::geojson;
  if (name == "kml") return MissionFormat::kml;
  throw InputError(fmt::format("unknown mission format '{}' (plan, wpl, geojson or kml)", name));
}

MissionWaypoints parse_mission_waypoints(const std::string& name) {
  if (name == "visits") return MissionWaypoints::visits;
  if (name == "samples") return MissionWaypoints::samples;
  throw InputError(fmt::format("unknown waypoint choice '{}' (visits or samples)", name));
}

Firmware parse_firmware(const std::string& name) {
  if (name == "px4") return Firmware::px4;
  if (name == "ardupilot") return Firmware::ardupilot;
  throw InputError(fmt::format("unknown firmware '{}' (px4 or ardupilot)", name));
}

const char* firmware_name(Firmware f) { return f == Firmware::px4 ? "px4" : "ardupilot"; }

GeoPoint MissionFrame::to_geo(const Vec3& p) const {
  GeoPoint g = map.to_geo(p);
  g.altitude = p.z() + lift_m;
  return g;
}

Vec3 MissionFrame::to_local(const GeoPoint& g, const std::string& where) const {
  Vec3 p = map.to_local({g.latitude, g.longitude, g.altitude - lift_m}, where);
  p.z() = g.altitude - lift_m;
  return p;
}

std::optional<double> MissionFrame::home_amsl() const {
  const std::optional<double> h = home_ellipsoidal_height();
  if (!h) return std::nullopt;
  const GeoPoint g = home_geo();
  return amsl_height(g.latitude, g.longitude, *h, "a mission's home altitude (plannedHomePosition, WPL item 0)");
}

MissionFrame mission_frame(const GeoOrigin& origin, const Vec3& anchor, const Problem& problem,
                           std::optional<double> flight_altitude) {
  // z = 0 is the ground at the take-off points: the anchor's height is the ground's, wherever the depot flies.
  MissionFrame f{MapFrame(origin, Vec3(anchor.x(), anchor.y(), 0.0)), problem.instance.locations.front().position, 0.0};
  double low = 0.0, high = 0.0;
  for (const Location& l : problem.instance.locations)
    low = std::min(low, l.position.z()), high = std::max(high, l.position.z());
  const bool planar = low == 0.0 && high == 0.0;
  if (planar) {
    if (!flight_altitude)
      throw InputError(fmt::format("the tour is planar (every location at altitude 0, on the ground): a mission needs a "
                                   "flight altitude; give --altitude H, metres above the take-off point, at least {}",
                                   kMinFlightAltitude));
    if (!(*flight_altitude >= kMinFlightAltitude) || !std::isfinite(*flight_altitude) || *flight_altitude > 1000.0)
      throw InputError(fmt::format("--altitude {}: a flight altitude lies within {}..1000 m above the take-off point "
                                   "({} m is PX4's lowest take-off altitude, MIS_TAKEOFF_ALT)",
                                   *flight_altitude, kMinFlightAltitude, kMinFlightAltitude));
    f.lift_m = *flight_altitude;
  } else if (flight_altitude) {
    throw InputError(fmt::format("--altitude is for a planar tour; this instance has altitudes of its own, {:.2f} to "
                                 "{:.2f} m above the take-off point",
                                 low, high));
  }
  return f;
}

std::vector<MissionWaypoint> mission_waypoints(const MissionSource& src, const MissionOptions& options) {
  if (src.solution.path.empty()) throw InputError("the solution has no path: there is nothing to fly");
  if (!(options.sample_step_s > 0.0) || !std::isfinite(options.sample_step_s))
    throw InputError(fmt::format("the sample step must be a positive number of seconds, not {}", options.sample_step_s));
  const std::vector<TrajectoryState> states = src.trajectory.sample(kTimeStep);
  double longest_step = 0.0;
  for (std::size_t i = 1; i < states.size(); ++i)
    longest_step = std::max(longest_step, (states[i].position - states[i - 1].position).norm());
  std::vector<std::pair<Vec3, std::size_t>> picked;  // local position and its sample
  picked.push_back({src.frame.home, 0});              // take-off at home, wherever the trajectory starts
  if (options.waypoints == MissionWaypoints::visits) {
    if (src.solution.waypoints.empty()) throw InputError("the solution has no waypoints (visit points) to export");
    std::size_t from = 0;
    for (std::size_t k = 0; k < src.solution.waypoints.size(); ++k) {
      const Vec3& p = src.solution.waypoints[k];
      if (k == 0 && (p - src.frame.home).norm() < 1e-9) continue;  // the depot itself: home is there already
      // The trajectory passes through each visit point in order: the first sample within half a step of it, then
      // on to the closest of that pass. Linear in the samples, whatever the number of waypoints.
      std::size_t at = from;
      while (at + 1 < states.size() && (states[at].position - p).norm() > 0.5 * longest_step + 0.01) ++at;
      while (at + 1 < states.size() && (states[at + 1].position - p).norm() < (states[at].position - p).norm()) ++at;
      picked.push_back({p, at});
      from = at;
    }
  } else {
    const auto every = static_cast<std::size_t>(std::max(1.0, std::round(options.sample_step_s / kTimeStep)));
    for (std::size_t i = every; i + 1 < states.size(); i += every) picked.push_back({states[i].position, i});
  }
  picked.push_back({src.frame.home, states.size() - 1});  // landing at home
  if (options.waypoints == MissionWaypoints::samples) {
    // The climb out and the descent home are the take-off's and the landing's: samples below the lowest flight
    // altitude there are left out.
    const auto low = [&](const std::pair<Vec3, std::size_t>& q) {
      return src.frame.to_geo(q.first).altitude < kMinFlightAltitude;
    };
    while (picked.size() > 2 && low(picked[1])) picked.erase(picked.begin() + 1);
    while (picked.size() > 2 && low(picked[picked.size() - 2])) picked.erase(picked.end() - 2);
  }
  const VehicleLimits& limits = src.solution.limits;
  std::vector<MissionWaypoint> out;
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const auto& [p, i] = picked[k];
    MissionWaypoint w{src.frame.to_geo(p), p, states[i].t, states[i].velocity.norm(), 0.0};
    if (k > 0 && k + 1 < picked.size() && w.point.altitude < kMinFlightAltitude - 1e-9)
      throw InputError(fmt::format("waypoint {} is {:.2f} m above the take-off point, below the lowest flight "
                                   "altitude {} m (PX4's MIS_TAKEOFF_ALT): raise the locations or the tour",
                                   k, w.point.altitude, kMinFlightAltitude));
    if (k > 0) {
      double peak = 0.0;  // the highest horizontal speed of the trajectory on the leg
      for (std::size_t j = picked[k - 1].second; j <= i && j < states.size(); ++j)
        peak = std::max(peak, std::hypot(states[j].velocity.x(), states[j].velocity.y()));
      w.leg_speed_mps = std::clamp(peak, std::min(1.0, limits.v_horiz), limits.v_horiz);
    }
    out.push_back(w);
  }
  return out;
}

Mission make_mission(const MissionSource& src, const std::vector<MissionWaypoint>& w, const MissionOptions& o) {
  Mission m;
  const GeoPoint home = src.frame.home_geo();
  m.home_latitude = home.latitude, m.home_longitude = home.longitude;
  m.home_amsl_m = src.frame.home_amsl();
  m.firmware = o.firmware;
  m.cruise_speed_mps = src.solution.limits.v_horiz;
  const double climb = w.size() > 2 ? w[1].point.altitude : src.frame.lift_m;
  m.items.push_back({kNavTakeoff, kFrameGlobalRelativeAlt, {0, 0, 0, kNan, home.latitude, home.longitude, climb}});
  for (std::size_t k = 1; k < w.size(); ++k) {
    m.items.push_back({kDoChangeSpeed, kFrameMission, {1, w[k].leg_speed_mps, -1, 0, 0, 0, 0}});
    if (k + 1 == w.size()) break;
    m.items.push_back({kNavWaypoint, kFrameGlobalRelativeAlt,
                       {0, o.acceptance_radius_m, 0, kNan, w[k].point.latitude, w[k].point.longitude, w[k].point.altitude}});
  }
  // Land at home: fly there at the last altitude, then descend (MAV_CMD_NAV_LAND with its position).
  m.items.push_back({kNavLand, kFrameGlobalRelativeAlt, {0, 0, 0, kNan, home.latitude, home.longitude, 0}});
  return m;
}

Path waypoint_flight(const std::vector<MissionWaypoint>& w, double acceptance_radius_m, bool stop) {
  if (!(acceptance_radius_m > 0.0) || !std::isfinite(acceptance_radius_m))
    throw InputError(fmt::format("the acceptance radius must be a positive number of metres, not {}",
                                 acceptance_radius_m));
  std::vector<Vec3> points;  // without repeats: a zero-length leg has no direction
  for (const MissionWaypoint& p : w)
    if (points.empty() || (p.local - points.back()).norm() > 1e-9) points.push_back(p.local);
  Path path;
  if (points.size() < 2) return path;
  if (stop) {
    for (std::size_t k = 0; k + 1 < points.size(); ++k) path.segments.emplace_back(LineSegment{points[k], points[k + 1]});
    return path;
  }
  Vec3 from = points.front();  // where the next straight piece starts
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    const Vec3 in = points[k] - points[k - 1], out = points[k + 1] - points[k];
    const double cut = std::min({acceptance_radius_m, 0.5 * in.norm(), 0.5 * out.norm()});
    const double turn = in.normalized().dot(out.normalized());
    if (turn > 1.0 - 1e-12) continue;  // no turn here
    if (turn < -1.0 + 1e-9) {  // straight back: there is no corner to cut, the vehicle stops and turns round
      path.segments.emplace_back(LineSegment{from, points[k]});
      from = points[k];
      continue;
    }
    const Vec3 a = points[k] - cut * in.normalized(), b = points[k] + cut * out.normalized();
    if ((a - from).norm() > 1e-12) path.segments.emplace_back(LineSegment{from, a});
    const Vec3 a1 = a + (2.0 / 3.0) * (points[k] - a), b1 = b + (2.0 / 3.0) * (points[k] - b);
    path.segments.emplace_back(CubicBezier{{a, a1, b1, b}});
    from = b;
  }
  path.segments.emplace_back(LineSegment{from, points.back()});
  return path;
}

std::string mission_file(MissionFormat format, const MissionSource& source, const Mission& mission,
                         const std::vector<MissionWaypoint>& waypoints, const MissionOptions& options) {
  switch (format) {
    case MissionFormat::plan: return plan_file(mission);
    case MissionFormat::wpl: return wpl_file(mission);
    case MissionFormat::geojson: return geojson_file(source, waypoints, options);
    case MissionFormat::kml: return kml_file(source, waypoints, options, mission);
  }
  throw InputError("unknown mission format");
}

}  // namespace survplan
