#include "survplan/field/mission_replay.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "survplan/model/energy.hpp"
#include "survplan/system/error.hpp"
#include "survplan/geodesy/geodesy.hpp"
#include "survplan/formats/json_fields.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan {
namespace {

using nlohmann::json;

// ---- reading: QGroundControl's Plan loader and MAVLink's plain-text format, rule by rule (docs/field.md) ----

const json& key(const json& o, const char* name, const std::string& where) {
  const auto it = o.find(name);
  if (it == o.end()) throw InputError(fmt::format("{}: the key \"{}\" is missing", where, name));
  return *it;
}

double number_or_nan(const json& v, const std::string& where) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();  // QGC writes NaN as null
  if (!v.is_number()) throw InputError(fmt::format("{}: expected a number or null", where));
  return v.get<double>();
}

int integer(const json& v, const std::string& where) {
  if (!v.is_number_integer()) throw InputError(fmt::format("{}: expected a whole number", where));
  return v.get<int>();
}

void simple_item(const json& it, const std::string& where, Mission& m) {
  if (!key(it, "autoContinue", where).is_boolean()) throw InputError(fmt::format("{}.autoContinue: expected true or false", where));
  MissionItem item;
  item.command = integer(key(it, "command", where), where + ".command");
  item.frame = integer(key(it, "frame", where), where + ".frame");
  integer(key(it, "doJumpId", where), where + ".doJumpId");
  const json& params = key(it, "params", where);
  if (!params.is_array() || params.size() != 7) throw InputError(fmt::format("{}.params: expected 7 values", where));
  for (std::size_t k = 0; k < 7; ++k) item.params[k] = number_or_nan(params[k], fmt::format("{}.params[{}]", where, k));
  m.items.push_back(item);
}

void plan_items(const json& items, const std::string& where, Mission& m) {
  if (!items.is_array()) throw InputError(fmt::format("{}: expected an array", where));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const json& it = items[i];
    const std::string w = fmt::format("{}[{}]", where, i);
    if (!it.is_object()) throw InputError(fmt::format("{}: expected an object", w));
    const json& type = key(it, "type", w);
    if (type == "SimpleItem") {
      simple_item(it, w, m);
    } else if (type == "ComplexItem") {
      // A survey, corridor or structure scan keeps the items it generated (TransectStyleComplexItem.Items).
      const auto t = it.find("TransectStyleComplexItem");
      if (t == it.end() || !t->is_object() || !t->contains("Items"))
        throw InputError(fmt::format("{}: a complex item ({}) without its generated items; save it again from "
                                     "QGroundControl",
                                     w, it.value("complexItemType", std::string("?"))));
      plan_items((*t)["Items"], w + ".TransectStyleComplexItem.Items", m);
    } else {
      throw InputError(fmt::format("{}.type: \"{}\" is neither SimpleItem nor ComplexItem", w, type.dump()));
    }
  }
}

Mission read_plan(const std::string& text, const std::string& source) {
  const json doc = JsonFields(source).parse(text);
  if (!doc.is_object()) throw InputError(fmt::format("{}: a Plan is a JSON object", source));
  if (key(doc, "fileType", source) != "Plan") throw InputError(fmt::format("{}: fileType is not \"Plan\"", source));
  if (!key(doc, "groundStation", source).is_string())
    throw InputError(fmt::format("{}: groundStation: expected a string", source));
  if (integer(key(doc, "version", source), source + ".version") != 1)
    throw InputError(fmt::format("{}: version {} (QGroundControl's Plan files are version 1)", source, doc["version"].dump()));
  for (const char* part : {"geoFence", "rallyPoints"})
    if (!key(doc, part, source).is_object()) throw InputError(fmt::format("{}.{}: expected an object", source, part));
  const json& mission = key(doc, "mission", source);
  const std::string w = source + ": mission";
  if (!mission.is_object()) throw InputError(fmt::format("{}: expected an object", w));
  if (integer(key(mission, "version", w), w + ".version") != 2)
    throw InputError(fmt::format("{}.version: QGroundControl reads mission version 2", w));
  const json& home = key(mission, "plannedHomePosition", w);
  if (!home.is_array() || home.size() != 3)
    throw InputError(fmt::format("{}.plannedHomePosition: expected [latitude, longitude, altitude]", w));
  Mission m;
  m.home_latitude = number_or_nan(home[0], w + ".plannedHomePosition[0]");
  m.home_longitude = number_or_nan(home[1], w + ".plannedHomePosition[1]");
  const double alt = number_or_nan(home[2], w + ".plannedHomePosition[2]");
  check_geo_point(m.home_latitude, m.home_longitude, w + ".plannedHomePosition");
  if (std::isfinite(alt)) m.home_amsl_m = alt;
  const int firmware = integer(key(mission, "firmwareType", w), w + ".firmwareType");
  if (firmware == 12) m.firmware = Firmware::px4;
  if (firmware == 3) m.firmware = Firmware::ardupilot;
  for (const char* speed : {"cruiseSpeed", "hoverSpeed"}) {  // optional in QGroundControl's loader
    const auto v = mission.find(speed);
    if (v != mission.end() && !v->is_number()) throw InputError(fmt::format("{}.{}: expected a number", w, speed));
  }
  if (const auto v = mission.find("hoverSpeed"); v != mission.end()) m.cruise_speed_mps = v->get<double>();
  plan_items(key(mission, "items", w), w + ".items", m);
  return m;
}

Mission read_wpl(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  Mission m;
  bool home = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = fmt::format("{}:{}", source, number);
    if (number == 1) {
      if (line.rfind("QGC WPL ", 0) != 0) throw InputError(fmt::format("{}: expected the header 'QGC WPL 110'", where));
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string x; fields >> x;) f.push_back(x);
    if (f.size() != 12)
      throw InputError(fmt::format("{}: {} fields; a WPL line has 12 (index, current, frame, command, param1..7, "
                                   "autocontinue)",
                                   where, f.size()));
    const auto whole = [&](std::size_t k) { return static_cast<int>(parse_integer(f[k], fmt::format("{} field {}", where, k + 1), -1, 1 << 20)); };
    const auto value = [&](std::size_t k) {
      const std::string& s = f[k];
      if (s == "nan" || s == "NaN" || s == "NAN") return std::numeric_limits<double>::quiet_NaN();
      return parse_number(s, fmt::format("{} field {}", where, k + 1));
    };
    const int index = whole(0);
    const std::size_t expected = home ? m.items.size() + 1 : 0;
    if (index < 0 || static_cast<std::size_t>(index) != expected)
      throw InputError(fmt::format("{}: item index {}, expected {} (items are numbered from 0, home first)", where,
                                   index, expected));
    MissionItem item{whole(3), whole(2), {}};
    for (std::size_t k = 0; k < 7; ++k) item.params[k] = value(4 + k);
    if (!home) {
      home = true;
      check_geo_point(item.params[4], item.params[5], where + " (home)");
      m.home_latitude = item.params[4], m.home_longitude = item.params[5];
      if (std::isfinite(item.params[6])) m.home_amsl_m = item.params[6];
      continue;
    }
    m.items.push_back(item);
  }
  if (!home) throw InputError(fmt::format("{}: no items, not even home", source));
  return m;
}

// ---- flying ----

// One piece of the flown path: a straight line, or a corner (the quadratic a -> p -> b, cut inside the radius).
enum class Climb { cruise, takeoff, landing };  // which vertical speeds apply
struct Piece {
  Vec3 a, p, b;
  bool corner = false;
  double cruise = 0.0;  // the horizontal speed commanded [m/s]
  Climb climb = Climb::cruise;
};

struct Point {
  Vec3 x = Vec3::Zero(), tangent = Vec3::Zero();
  double cap = 0.0, accel = 0.0, ds = 0.0;  // speed cap, tangential acceleration limit, arc length to the next
};

Vec3 piece_at(const Piece& q, double u) {
  if (!q.corner) return q.a + u * (q.b - q.a);
  return (1 - u) * (1 - u) * q.a + 2 * u * (1 - u) * q.p + u * u * q.b;
}

class Flight {
public:
  Flight(const FirmwareRules& rules, const VehicleLimits& limits) : rules_(rules), limits_(limits) {}

  // A path of pieces from rest to rest, timed by a forward and a backward pass over points about 0.1 m apart.
  void fly(const std::vector<Piece>& pieces) {
    std::vector<Point> pts;
    for (const Piece& q : pieces) {
      const double length = q.corner ? (q.a - q.p).norm() + (q.p - q.b).norm() : (q.b - q.a).norm();
      if (length < 1e-9) continue;
      const int n = std::max(1, static_cast<int>(std::ceil(length / 0.1)));
      for (int i = 0; i < n; ++i) {
        const double u0 = static_cast<double>(i) / n, u1 = static_cast<double>(i + 1) / n;
        const Vec3 x0 = piece_at(q, u0), x1 = piece_at(q, u1);
        Point p;
        p.x = x0, p.ds = (x1 - x0).norm();
        p.tangent = p.ds > 0 ? Vec3((x1 - x0) / p.ds) : Vec3(Vec3::Zero());
        const double th = std::hypot(p.tangent.x(), p.tangent.y()), tz = std::abs(p.tangent.z());
        const bool up = p.tangent.z() > 0;
        double vz = std::min(limits_.v_vert, up ? rules_.climb_speed_mps : rules_.descent_speed_mps);
        if (q.climb == Climb::takeoff) vz = std::min(limits_.v_vert, rules_.takeoff_speed_mps);
        if (q.climb == Climb::landing) vz = std::min(limits_.v_vert, landing_speed(x0.z()));
        double cap = std::numeric_limits<double>::infinity();
        if (th > 1e-9) cap = std::min(cap, std::min(q.cruise, limits_.v_horiz) / th);
        if (tz > 1e-9) cap = std::min(cap, vz / tz);
        if (q.corner) {  // the quadratic's curvature, from its constant second derivative
          const Vec3 d1 = 2 * ((1 - u0) * (q.p - q.a) + u0 * (q.b - q.p)), d2 = 2 * (q.b - 2 * q.p + q.a);
          const double speed = d1.norm();
          if (speed > 1e-12) {
            const Vec3 normal = (d2 - d2.dot(d1) / (speed * speed) * d1) / (speed * speed);  // curvature vector
            const double kh = std::hypot(normal.x(), normal.y()), kz = std::abs(normal.z());
            if (kh > 1e-12) cap = std::min(cap, std::sqrt(limits_.a_horiz / kh));
            if (kz > 1e-12) cap = std::min(cap, std::sqrt(limits_.a_vert / kz));
          }
        }
        p.cap = cap;
        p.accel = std::min(th > 1e-9 ? limits_.a_horiz / th : 1e300, tz > 1e-9 ? limits_.a_vert / tz : 1e300);
        pts.push_back(p);
      }
    }
    if (pts.empty()) return;
    Point end;
    end.x = piece_at(pieces.back(), 1.0);
    pts.push_back(end);
    std::vector<double> v(pts.size(), 0.0);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)  // forward: from rest
      v[i + 1] = std::min(pts[i + 1].cap, std::sqrt(v[i] * v[i] + 2 * pts[i].accel * pts[i].ds));
    v.back() = 0.0;
    for (std::size_t i = pts.size() - 1; i-- > 0;)  // backward: to rest
      v[i] = std::min({v[i], pts[i].cap, std::sqrt(v[i + 1] * v[i + 1] + 2 * pts[i].accel * pts[i].ds)});
    v.front() = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (i > 0) {
        const double mean = 0.5 * (v[i - 1] + v[i]);
        t_ += mean > 0 ? pts[i - 1].ds / mean : 0.0;
      }
      add(pts[i].x, v[i] * pts[i].tangent);
    }
  }

  void hold(double seconds) {
    if (!(seconds > 0) || states_.empty()) return;
    t_ += seconds;
    add(states_.back().position, Vec3::Zero());
  }

  void start(const Vec3& at) { add(at, Vec3::Zero()); }
  const Vec3& position() const { return states_.back().position; }
  std::vector<TrajectoryState>& states() { return states_; }

private:
  double landing_speed(double altitude) const {
    if (altitude <= rules_.land_slow_altitude_m) return rules_.land_speed_mps;
    if (altitude >= rules_.land_blend_altitude_m) return rules_.descent_speed_mps;
    const double f = (altitude - rules_.land_slow_altitude_m) / (rules_.land_blend_altitude_m - rules_.land_slow_altitude_m);
    return rules_.land_speed_mps + f * (rules_.descent_speed_mps - rules_.land_speed_mps);
  }
  void add(const Vec3& x, const Vec3& v) {
    TrajectoryState s;
    s.t = t_, s.position = x, s.velocity = v;
    states_.push_back(s);
  }
  FirmwareRules rules_;
  VehicleLimits limits_;
  double t_ = 0.0;
  std::vector<TrajectoryState> states_;
};

// The waypoints between two stops, flown through: straight legs, each corner cut inside its radius (at most half of
// each leg), as waypoint_flight does; a leg straight back is a stop. `cruise[k]` is the speed of the leg to point k.
// Each run of pieces is flown from rest to rest.
std::vector<std::vector<Piece>> through(const std::vector<Vec3>& points, const std::vector<double>& radii,
                                        const std::vector<double>& cruise) {
  std::vector<std::vector<Piece>> runs(1);
  Vec3 from = points.front();
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    const Vec3 in = points[k] - points[k - 1], next = points[k + 1] - points[k];
    if (in.norm() < 1e-9 || next.norm() < 1e-9) continue;
    const double turn = in.normalized().dot(next.normalized());
    if (turn > 1.0 - 1e-12) continue;
    if (turn < -1.0 + 1e-9) {  // straight back: it stops and turns round
      runs.back().push_back({from, from, points[k], false, cruise[k], Climb::cruise});
      runs.emplace_back();
      from = points[k];
      continue;
    }
    const double cut = std::min({radii[k], 0.5 * in.norm(), 0.5 * next.norm()});
    const Vec3 a = points[k] - cut * in.normalized(), b = points[k] + cut * next.normalized();
    runs.back().push_back({from, from, a, false, cruise[k], Climb::cruise});
    runs.back().push_back({a, points[k], b, true, std::min(cruise[k], cruise[k + 1]), Climb::cruise});
    from = b;
  }
  runs.back().push_back({from, from, points.back(), false, cruise.back(), Climb::cruise});
  return runs;
}

}  // namespace

FirmwareRules firmware_rules(Firmware f) {
  if (f == Firmware::px4) return {10.0, true, 5.0, 1.5, 3.0, 1.5, 0.7, 5.0, 10.0, 60.0};
  return {2.0, false, 10.0, 2.5, 2.5, 1.5, 0.5, 10.0, 10.0, 15.0};
}

Mission read_mission(const std::string& text, const std::string& source) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return read_plan(text, source);
  if (text.rfind("QGC WPL", 0) == 0) return read_wpl(text, source);
  throw InputError(fmt::format("{}: neither a QGroundControl .plan (JSON) nor a 'QGC WPL 110' file", source));
}

Vec3 home_frame_point(const Mission& m, const GeoPoint& p, const std::string& where) {
  const LocalFrame frame({m.home_latitude, m.home_longitude, std::nullopt});
  Vec3 x = frame.to_local(p, where);
  x.z() = p.altitude;
  return x;
}

ReplayedFlight replay(const Mission& m, const ReplayOptions& o) {
  o.limits.validate();
  const FirmwareRules rules = firmware_rules(o.firmware);
  Flight flight(rules, o.limits);
  ReplayedFlight out;
  flight.start(Vec3::Zero());
  bool airborne = false, landed = false;
  double cruise = rules.default_speed_mps, top = 0.0, bottom = 0.0;
  bool track = false;
  // The waypoints since the last stop, with their acceptance radii and the cruise speed of the leg to each.
  std::vector<Vec3> run;
  std::vector<double> radii, speeds;
  const auto flush = [&] {
    if (run.size() >= 2)
      for (const std::vector<Piece>& pieces : through(run, radii, speeds)) flight.fly(pieces);
    run.assign(1, flight.position()), radii.assign(1, 0.0), speeds.assign(1, cruise);
  };
  const auto altitude_of = [&](const MissionItem& it, const std::string& where) {
    switch (it.frame) {
      case kFrameGlobalRelativeAlt:
      case 6:  // MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
        return it.params[6];
      case kFrameGlobal:
      case 5:  // MAV_FRAME_GLOBAL_INT
        if (!m.home_amsl_m)
          throw InputError(fmt::format("{}: an altitude above mean sea level, and the mission gives home none", where));
        return it.params[6] - *m.home_amsl_m;
      default:
        throw InputError(fmt::format("{}: frame {} is not modelled by replay (it flies frames 0, 3, 5 and 6)", where,
                                     it.frame));
    }
  };
  const auto position_of = [&](const MissionItem& it, const std::string& where, double altitude) {
    const double lat = it.params[4], lon = it.params[5];
    Vec3 x = flight.position();
    const bool given = std::isfinite(lat) && std::isfinite(lon) && !(lat == 0.0 && lon == 0.0);
    if (given) {
      check_geo_point(lat, lon, where);
      x = home_frame_point(m, {lat, lon, altitude}, where);
    }
    x.z() = altitude;
    return x;
  };
  const auto note_altitude = [&](double z) {
    if (!track) return;
    top = std::max(top, z), bottom = std::min(bottom, z);
  };
  for (std::size_t i = 0; i < m.items.size() && !landed; ++i) {
    const MissionItem& it = m.items[i];
    const std::string where = fmt::format("item {} (MAV_CMD {})", i + 1, it.command);
    switch (it.command) {
      case kNavTakeoff: {
        if (airborne) throw InputError(fmt::format("{}: a second take-off", where));
        const double alt = altitude_of(it, where);
        if (!(alt > 0.0)) throw InputError(fmt::format("{}: take-off to {} m above home", where, alt));
        flight.fly({{Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, alt), false, cruise, Climb::takeoff}});
        airborne = true, track = true, top = bottom = alt;
        const Vec3 at = position_of(it, where, alt);
        run.assign(1, Vec3(0, 0, alt)), radii.assign(1, 0.0), speeds.assign(1, cruise);
        if ((at - run.front()).head<2>().norm() > 0.1) run.push_back(at), radii.push_back(0.0), speeds.push_back(cruise);
        break;
      }
      case kNavWaypoint: {
        if (!airborne) throw InputError(fmt::format("{}: a waypoint before the take-off", where));
        const double alt = altitude_of(it, where);
        const Vec3 at = position_of(it, where, alt);
        note_altitude(alt);
        run.push_back(at), speeds.push_back(cruise);
        radii.push_back(rules.item_acceptance && it.params[1] > 0 ? it.params[1] : rules.default_acceptance_m);
        if (it.params[0] > 0) {  // a hold: it stops there and waits
          flush();
          flight.hold(it.params[0]);
        }
        break;
      }
      case kNavLand:
      case kNavReturnToLaunch: {
        if (!airborne) throw InputError(fmt::format("{}: a landing before the take-off", where));
        const double here = run.empty() ? flight.position().z() : run.back().z();
        Vec3 over = it.command == kNavLand ? position_of(it, where, here) : Vec3(0, 0, here);
        if (it.command == kNavReturnToLaunch && here < rules.rtl_altitude_m) {  // climb to the return altitude first
          const Vec3 from = run.back();
          run.push_back(Vec3(from.x(), from.y(), rules.rtl_altitude_m)), radii.push_back(0.0), speeds.push_back(cruise);
          flush();
          over.z() = rules.rtl_altitude_m;
        }
        note_altitude(over.z());
        run.push_back(over), radii.push_back(0.0), speeds.push_back(cruise);
        flush();
        track = false;
        flight.fly({{over, over, Vec3(over.x(), over.y(), 0.0), false, cruise, Climb::landing}});
        landed = true;
        break;
      }
      case kDoChangeSpeed: {
        const double type = it.params[0], speed = it.params[1];
        if ((type == 0 || type == 1) && speed > 0) cruise = speed;  // ground speed (or airspeed, the same in still air)
        else if (!(speed == -1 || std::isnan(speed) || type == 2 || type == 3))
          throw InputError(fmt::format("{}: speed {} is neither a speed nor -1 (no change)", where, speed));
        break;
      }
      default:
        if (it.command < 100 || it.command == 177)  // NAV_ commands and DO_JUMP change where it flies
          throw InputError(fmt::format("{}: not modelled by replay (it flies take-off 22, waypoint 16, land 21, "
                                       "return to launch 20 and speed changes 178)",
                                       where));
        ++out.ignored_items;
    }
  }
  if (!airborne) throw InputError("the mission has no take-off (MAV_CMD_NAV_TAKEOFF, 22)");
  if (!landed) {  // the mission ends in the air: the autopilot holds there (replay ends the flight)
    flush();
  }
  out.states = std::move(flight.states());
  out.duration_s = out.states.back().t;
  out.lowest_altitude_m = bottom, out.highest_altitude_m = top;
  const LocalFrame home({m.home_latitude, m.home_longitude, std::nullopt});
  const GeoPoint a = home.to_geo({out.states.front().position.x(), out.states.front().position.y(), 0.0});
  const GeoPoint b = home.to_geo({out.states.back().position.x(), out.states.back().position.y(), 0.0});
  out.takeoff_latitude = a.latitude, out.takeoff_longitude = a.longitude;
  out.landing_latitude = b.latitude, out.landing_longitude = b.longitude;
  out.energy_wh = joules_to_wh(states_energy_j(out.states));
  return out;
}

double closest_approach(const ReplayedFlight& flight, const Vec3& p) { return PolylineIndex(flight.states).distance(p); }

double miss_m(const PolylineIndex& flight, const Mission& mission, const MissionFrame& frame, const Vec3& location,
              double radius, const std::string& where) {
  // The cells within the radius and a metre beyond are looked at first: 12 000 locations along a 300-km flight
  // scanned its 3·10^6 states each, over 60 s (issue #35, finding 7).
  return flight.distance_within(home_frame_point(mission, frame.to_geo(location), where), radius + 1.0) - radius;
}

}  // namespace survplan
