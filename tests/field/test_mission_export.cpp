// field/src/mission_export.cpp: every mission file read back by a reader of its own format here, checking the
// fields the formats require, reproduces the waypoints within 1 cm and the speeds within 0.1 m/s.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "survplan/system/error.hpp"
#include "survplan/geodesy/geoid.hpp"
#include "survplan/formats/geo_instance.hpp"
#include "survplan/field/mission_export.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/formats/trajectory_csv.hpp"

namespace survplan {
namespace {

using nlohmann::json;

struct Exported {
  Problem problem;
  Solution solution;
  Trajectory trajectory;
  MissionFrame frame;
};

// Five locations on a field near Prague, solved by SOM-Bezier at delta 2 m.
Exported solved() {
  const Instance inst = parse_instance(
      "lat,lon,alt\n50.1,14.415,0\n50.1003,14.4155,6\n50.1006,14.4149,6\n50.1004,14.4142,8\n50.1001,14.4144,6\n",
      "field.csv");
  Problem problem{inst, 2.0, {}};
  SolverOptions options;
  SolverResult r = make_solver("som-bezier")->solve(problem, options);
  EXPECT_TRUE(r.stats.feasible);
  r.solution.origin = inst.origin;
  const Trajectory t = VelocityProfiler(problem.limits).trajectory(r.solution.path);
  return {problem, r.solution, t, mission_frame(*inst.origin, inst.locations.front().position, problem, std::nullopt)};
}

void expect_same_point(const MissionFrame& frame, double lat, double lon, double alt, const MissionWaypoint& w) {
  const Vec3 a = frame.to_local({lat, lon, alt}), b = frame.to_local(w.point);
  EXPECT_LT((a - b).norm(), 0.01) << lat << " " << lon;
}

TEST(MissionExport, VisitWaypointsAreTheTourOwnVisitPointsInFlightOrder) {
  const Exported e = solved();
  const MissionSource src{e.solution, e.problem, e.trajectory, e.frame};
  const std::vector<MissionWaypoint> w = mission_waypoints(src, {});
  ASSERT_EQ(w.size(), e.solution.waypoints.size() + 1);  // and back at the depot
  EXPECT_LT((w.front().local - e.problem.instance.locations.front().position).norm(), 1e-12);  // home first and last
  EXPECT_LT((w.back().local - e.problem.instance.locations.front().position).norm(), 1e-12);
  for (std::size_t k = 0; k < e.solution.waypoints.size(); ++k) {
    EXPECT_LT((e.frame.to_local(w[k].point) - e.solution.waypoints[k]).norm(), 1e-6);
    if (k > 0) {
      EXPECT_GT(w[k].time_s, w[k - 1].time_s);
    }
    const std::size_t row = e.solution.sequence[k];
    EXPECT_LE((e.solution.waypoints[k] - e.problem.instance.locations[row].position).norm(), e.problem.radius(row) + 1e-9);
  }
  EXPECT_NEAR(w.back().time_s, e.trajectory.duration(), 1e-9);
  EXPECT_LT(w.back().speed_mps, 1e-6);  // at rest at the depot
  // A trajectory sample at each waypoint's time lies at the waypoint, at its speed.
  for (const MissionWaypoint& p : w) {
    const TrajectoryState s = e.trajectory.at_time(p.time_s);
    EXPECT_LT((s.position - e.frame.to_local(p.point)).norm(), 0.05);
    EXPECT_NEAR(s.velocity.norm(), p.speed_mps, 0.1);
  }
  MissionOptions samples;
  samples.waypoints = MissionWaypoints::samples, samples.sample_step_s = 0.5;
  const auto s = mission_waypoints(src, samples);
  // Samples of the climb out and the descent home below the lowest flight altitude are the take-off's and the
  // landing's; every other one is there.
  std::size_t high = 0;
  const auto all = e.trajectory.sample(0.5);
  for (std::size_t i = 1; i + 1 < all.size(); ++i) high += e.frame.to_geo(all[i].position).altitude >= kMinFlightAltitude;
  EXPECT_NEAR(static_cast<double>(s.size()), static_cast<double>(high + 2), 1.0);
  EXPECT_LT(s.size(), all.size());
  for (std::size_t k = 1; k + 1 < s.size(); ++k) EXPECT_GE(s[k].point.altitude, kMinFlightAltitude);
}

TEST(MissionExport, ThePlanFileHasQGroundControlsFieldsAndTheWaypoints) {
  const Exported e = solved();
  const MissionSource src{e.solution, e.problem, e.trajectory, e.frame};
  const auto w = mission_waypoints(src, {});
  MissionOptions o;
  o.acceptance_radius_m = 1.5;
  const json plan = json::parse(mission_file(MissionFormat::plan, src, make_mission(src, w, o), w, o));
  EXPECT_EQ(plan.at("fileType"), "Plan");
  EXPECT_EQ(plan.at("version"), 1);
  EXPECT_EQ(plan.at("groundStation"), "QGroundControl");
  EXPECT_EQ(plan.at("geoFence").at("version"), 2);
  EXPECT_EQ(plan.at("rallyPoints").at("version"), 2);
  const json& m = plan.at("mission");
  EXPECT_EQ(m.at("version"), 2);
  EXPECT_EQ(m.at("firmwareType"), 12);
  EXPECT_EQ(m.at("vehicleType"), 2);
  EXPECT_DOUBLE_EQ(m.at("cruiseSpeed").get<double>(), e.problem.limits.v_horiz);
  EXPECT_DOUBLE_EQ(m.at("hoverSpeed").get<double>(), e.problem.limits.v_horiz);
  EXPECT_EQ(m.at("plannedHomePosition").size(), 3u);
  const json& items = m.at("items");
  ASSERT_EQ(items.size(), 2 * (w.size() - 2) + 3);
  EXPECT_EQ(items.front().at("command"), 22);  // take-off
  EXPECT_EQ(items.back().at("command"), 21);   // land at home
  std::size_t k = 1;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const json& it = items[i];
    EXPECT_EQ(it.at("type"), "SimpleItem");
    EXPECT_EQ(it.at("doJumpId"), i + 1);
    EXPECT_TRUE(it.at("autoContinue").get<bool>());
    ASSERT_EQ(it.at("params").size(), 7u);
    if (it.at("command") == 178) {
      EXPECT_EQ(it.at("frame"), 2);
      EXPECT_NEAR(it.at("params")[1].get<double>(), w[k].leg_speed_mps, 0.1);
    }
    if (it.at("command") == 16) {
      EXPECT_TRUE(it.at("params")[3].is_null());  // yaw unset: the heading mode is kept
      EXPECT_EQ(it.at("frame"), 3);
      EXPECT_EQ(it.at("AltitudeMode"), 1);
      const json& p = it.at("params");
      EXPECT_DOUBLE_EQ(p[1].get<double>(), 1.5);
      expect_same_point(e.frame, p[4].get<double>(), p[5].get<double>(), p[6].get<double>(), w[k]);
      ++k;
    }
  }
  EXPECT_EQ(k, w.size() - 1);
  o.firmware = Firmware::ardupilot;
  EXPECT_EQ(json::parse(mission_file(MissionFormat::plan, src, make_mission(src, w, o), w, o)).at("mission").at("firmwareType"), 3);
}

TEST(MissionExport, TheWplFileIsTabSeparatedMavlinkItems) {
  const Exported e = solved();
  const MissionSource src{e.solution, e.problem, e.trajectory, e.frame};
  const auto w = mission_waypoints(src, {});
  std::istringstream in(mission_file(MissionFormat::wpl, src, make_mission(src, w, {}), w, {}));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "QGC WPL 110");
  std::size_t index = 0, k = 1;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string s; std::getline(fields, s, '\t');) f.push_back(s);
    ASSERT_EQ(f.size(), 12u) << line;
    EXPECT_EQ(std::stoul(f[0]), index);
    EXPECT_EQ(f[1], index == 0 ? "1" : "0");  // the home item is the current one
    EXPECT_EQ(f[11], "1");
    const int command = std::stoi(f[3]);
    if (command == 178) {
      EXPECT_NEAR(std::stod(f[5]), w[k].leg_speed_mps, 0.1);
    }
    if (command == 16 && index > 0) {
      EXPECT_EQ(f[2], "3");
      EXPECT_EQ(f[7], "nan");  // yaw unset, as the .plan's null
      expect_same_point(e.frame, std::stod(f[8]), std::stod(f[9]), std::stod(f[10]), w[k]);
      ++k;
    }
    ++index;
  }
  EXPECT_EQ(k, w.size() - 1);
}

TEST(MissionExport, GeoJsonAndKmlCarryThePathTheWaypointsAndTheLocations) {
  const Exported e = solved();
  const MissionSource src{e.solution, e.problem, e.trajectory, e.frame};
  const auto w = mission_waypoints(src, {});
  const Mission m = make_mission(src, w, {});
  const json g = json::parse(mission_file(MissionFormat::geojson, src, m, w, {}));
  EXPECT_EQ(g.at("type"), "FeatureCollection");
  std::size_t waypoints = 0, locations = 0;
  for (const json& f : g.at("features")) {
    const std::string kind = f.at("properties").at("kind");
    const json& c = f.at("geometry").at("coordinates");
    if (kind == "flight") {
      EXPECT_EQ(f.at("geometry").at("type"), "LineString");
      const json& times = f.at("properties").at("times_s");
      const json& speeds = f.at("properties").at("speeds_mps");
      ASSERT_EQ(times.size(), c.size());
      for (std::size_t i = 0; i < c.size(); i += 7) {
        const TrajectoryState s = e.trajectory.at_time(times[i].get<double>());
        ASSERT_EQ(c[i].size(), 2u);  // no height above the ellipsoid is known: RFC 7946 positions without it
        const double alt = f.at("properties").at("altitudes_above_home_m")[i];
        EXPECT_LT((e.frame.to_local({c[i][1], c[i][0], alt}) - s.position).norm(), 0.01);
        EXPECT_NEAR(speeds[i].get<double>(), s.velocity.norm(), 0.1);
      }
    } else if (kind == "waypoint") {
      const auto k = f.at("properties").at("index").get<std::size_t>();
      expect_same_point(e.frame, c[1], c[0], f.at("properties").at("altitude_above_home_m"), w.at(k));
      EXPECT_NEAR(f.at("properties").at("speed_mps").get<double>(), w[k].speed_mps, 0.1);
      ++waypoints;
    } else {
      const auto row = f.at("properties").at("row").get<std::size_t>();
      EXPECT_LT((e.frame.to_local({c[1], c[0], f.at("properties").at("altitude_above_home_m")}) -
                 e.problem.instance.locations.at(row).position)
                    .norm(),
                0.01);
      EXPECT_DOUBLE_EQ(f.at("properties").at("radius_m").get<double>(), e.problem.radius(row));
      ++locations;
    }
  }
  EXPECT_EQ(waypoints, w.size());
  EXPECT_EQ(locations, e.problem.instance.size());

  const std::string kml = mission_file(MissionFormat::kml, src, m, w, {});
  EXPECT_NE(kml.find("<kml xmlns=\"http://www.opengis.net/kml/2.2\">"), std::string::npos);
  const std::regex point("<Point>\\s*<altitudeMode>relativeToGround</altitudeMode>\\s*<coordinates>([^<]+)</coordinates>");
  const std::regex speed("<Data name=\"speed_mps\"><value>([^<]+)</value>");
  std::vector<std::string> points, speeds;
  for (auto it = std::sregex_iterator(kml.begin(), kml.end(), point); it != std::sregex_iterator(); ++it)
    points.push_back((*it)[1]);
  for (auto it = std::sregex_iterator(kml.begin(), kml.end(), speed); it != std::sregex_iterator(); ++it)
    speeds.push_back((*it)[1]);
  ASSERT_EQ(points.size(), w.size());
  ASSERT_EQ(speeds.size(), w.size());
  for (std::size_t k = 0; k < w.size(); ++k) {
    double lon = 0, lat = 0, alt = 0;
    ASSERT_EQ(std::sscanf(points[k].c_str(), "%lf,%lf,%lf", &lon, &lat, &alt), 3);
    expect_same_point(e.frame, lat, lon, alt, w[k]);
    EXPECT_NEAR(std::stod(speeds[k]), w[k].speed_mps, 0.1);
  }
}

TEST(MissionExport, BadChoicesAreRefused) {
  EXPECT_THROW(parse_mission_format("kmz"), InputError);
  EXPECT_THROW(parse_mission_waypoints("centres"), InputError);
  const Exported e = solved();
  Solution empty = e.solution;
  empty.path = {};
  const MissionSource src{empty, e.problem, e.trajectory, e.frame};
  EXPECT_THROW(mission_waypoints(src, {}), InputError);
}


MissionWaypoint at(double x, double y, double z = 5.0) {
  MissionWaypoint w;
  w.local = Vec3(x, y, z);
  return w;
}

// Issue #26, step 3: what the autopilot flies through the waypoints. Stopping, it flies the polygon; passing
// through, it cuts each corner inside the acceptance radius, tangent-continuous, and is faster; both start and end
// at the take-off point.
TEST(WaypointFlight, StopsAtEachWaypointOrCutsItsCornerWithinTheRadius) {
  const std::vector<MissionWaypoint> square{at(0, 0), at(20, 0), at(20, 20), at(0, 20), at(0, 0)};
  const Path stop = waypoint_flight(square, 2.0, true);
  ASSERT_EQ(stop.size(), 4u);
  EXPECT_NEAR(stop.length(), 80.0, 1e-9);
  const Path pass = waypoint_flight(square, 2.0, false);
  EXPECT_LT((pass.start() - square.front().local).norm(), 1e-12);
  EXPECT_LT((pass.end() - square.back().local).norm(), 1e-12);
  EXPECT_LT(pass.length(), stop.length());
  for (std::size_t k = 1; k + 1 < square.size(); ++k) {
    const double d = (pass.closest_point(square[k].local).closest.point - square[k].local).norm();
    EXPECT_LE(d, 1.0 + 1e-9) << "waypoint " << k;  // half the radius
    EXPECT_GT(d, 0.5) << "waypoint " << k;       // the corner is cut, not flown
  }
  for (std::size_t i = 0; i + 1 < pass.size(); ++i) {  // one tangent at every joint
    const Vec3 out = derivative(pass.segments[i], 1.0).normalized(), in = derivative(pass.segments[i + 1], 0.0).normalized();
    EXPECT_GT(out.dot(in), 1.0 - 1e-12) << "joint " << i;
  }
  const VehicleLimits limits;
  VelocityProfiler profiler(limits);
  const double stopping = profiler.travel_time(stop), passing = profiler.travel_time(pass);
  EXPECT_LT(passing, stopping);
  EXPECT_GT(passing, 80.0 / limits.v_horiz);
  // The radius is at most half of each leg: a radius of 50 m on 20 m legs meets the legs' middles.
  const Path wide = waypoint_flight(square, 50.0, false);
  EXPECT_EQ(wide.size(), 5u);  // a line to the first middle, three corners, a line home
}

TEST(WaypointFlight, CollinearWaypointsAddNoCornerAndAReversalIsAStop) {
  const Path line = waypoint_flight({at(0, 0), at(10, 0), at(20, 0), at(0, 0)}, 1.0, false);
  // 0 -> 20 is straight through 10; at 20 the path turns straight back, where the vehicle must stop.
  ASSERT_EQ(line.size(), 2u);
  EXPECT_NEAR(line.length(), 40.0, 1e-9);
  EXPECT_THROW(waypoint_flight({at(0, 0), at(1, 0)}, 0.0, false), InputError);
  EXPECT_THROW(waypoint_flight({at(0, 0), at(1, 0)}, std::nan(""), true), InputError);
  EXPECT_TRUE(waypoint_flight({at(0, 0), at(0, 0)}, 1.0, true).empty());
}

// The setpoint stream: the trajectory at a fixed rate, in ENU as it is or in NED (north, east, down).
TEST(Setpoints, AreTheTrajectoryAtTheRateInTheChosenFrame) {
  const Exported e = solved();
  const double rate = 20.0;
  const auto rows = [](const std::string& text) {
    std::vector<std::vector<double>> out;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::vector<double> v;
      std::istringstream fields(line);
      std::string f;
      while (std::getline(fields, f, ',')) v.push_back(std::stod(f));
      out.push_back(v);
    }
    return out;
  };
  const std::string enu = setpoint_csv(e.trajectory, rate, SetpointFrame::enu);
  const std::string ned = setpoint_csv(e.trajectory, rate, SetpointFrame::ned);
  EXPECT_EQ(enu.substr(0, enu.find('\n')), "t,east,north,up,v_east,v_north,v_up,a_east,a_north,a_up");
  EXPECT_EQ(ned.substr(0, ned.find('\n')), "t,north,east,down,v_north,v_east,v_down,a_north,a_east,a_down");
  const auto a = rows(enu), b = rows(ned);
  ASSERT_EQ(a.size(), b.size());
  const double duration = e.trajectory.duration();
  EXPECT_GE(a.size(), static_cast<std::size_t>(duration * rate));
  EXPECT_LE(a.size(), static_cast<std::size_t>(duration * rate) + 2);
  for (std::size_t k = 0; k + 1 < a.size(); ++k) EXPECT_NEAR(a[k][0], static_cast<double>(k) / rate, 1e-9);
  EXPECT_NEAR(a.back()[0], duration, 1e-9);
  double fastest = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const TrajectoryState s = e.trajectory.at_time(a[k][0]);
    ASSERT_EQ(a[k].size(), 10u);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(a[k][1 + c], s.position[c], 1e-6);
      EXPECT_NEAR(a[k][4 + c], s.velocity[c], 1e-6);
    }
    EXPECT_NEAR(b[k][1], a[k][2], 1e-9);   // north
    EXPECT_NEAR(b[k][2], a[k][1], 1e-9);   // east
    EXPECT_NEAR(b[k][3], -a[k][3], 1e-9);  // down
    EXPECT_NEAR(b[k][6], -a[k][6], 1e-9);
    EXPECT_NEAR(b[k][9], -a[k][9], 1e-9);
    fastest = std::max(fastest, std::hypot(a[k][4], a[k][5]));
  }
  EXPECT_LE(fastest, e.problem.limits.v_horiz * (1.0 + 1e-4));  // the profile's sampling (docs/tte.md)
  EXPECT_LT(std::hypot(a.back()[4], a.back()[5]), 1e-6);  // at rest at the end
  // Issue #34, finding 7: the last row held a braking acceleration (1.94 m/s^2) at rest; it commands none now.
  for (int c = 4; c < 10; ++c) {
    EXPECT_EQ(a.back()[c], 0.0) << "column " << c;
    EXPECT_FALSE(std::signbit(b.back()[c])) << "column " << c;  // no "-0" in the NED columns
  }
  EXPECT_THROW(setpoint_csv(e.trajectory, 0.0, SetpointFrame::ned), InputError);
  EXPECT_THROW(setpoint_csv(e.trajectory, 2000.0, SetpointFrame::ned), InputError);
  EXPECT_THROW(parse_setpoint_frame("nwu"), InputError);
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// A metric instance (the text format) placed by --origin: the origin names its depot, wherever the depot's
// coordinates are (issue #34, finding 1: the take-off item lay 54.4 m from plannedHomePosition on paper22-2d).
struct Placed {
  Problem problem;
  Solution solution;
  Trajectory trajectory;
};

Placed metric(const std::string& text, double delta = 1.0) {
  Problem problem{parse_instance(text, "m.txt"), delta, {}};
  SolverOptions options;
  SolverResult r = make_solver("som-bezier")->solve(problem, options);
  EXPECT_TRUE(r.stats.feasible);
  const Trajectory t = VelocityProfiler(problem.limits).trajectory(r.solution.path);
  return {problem, r.solution, t};
}

TEST(MissionFrame, TheOriginIsTheDepotAndHomeIsTheVehiclesOwnDepot) {
  const Placed p = metric("27.5 47 0\n10 36.5 0\n51.5 41.5 0\n32 60 0\n");
  const GeoOrigin origin{50.1, 14.415, std::nullopt};
  const MissionFrame frame = mission_frame(origin, p.problem.instance.locations[0].position, p.problem, 10.0);
  const GeoPoint home = frame.home_geo();
  EXPECT_NEAR(geodesic_distance_m(home.latitude, home.longitude, 50.1, 14.415), 0.0, 1e-6);
  const MissionSource src{p.solution, p.problem, p.trajectory, frame};
  const auto w = mission_waypoints(src, {});
  const Mission m = make_mission(src, w, {});
  EXPECT_NEAR(m.home_latitude, 50.1, 1e-12);
  EXPECT_NEAR(m.home_longitude, 14.415, 1e-12);
  ASSERT_EQ(m.items.front().command, kNavTakeoff);
  EXPECT_NEAR(geodesic_distance_m(m.items.front().params[4], m.items.front().params[5], 50.1, 14.415), 0.0, 1e-6);
  ASSERT_EQ(m.items.back().command, kNavLand);
  EXPECT_NEAR(geodesic_distance_m(m.items.back().params[4], m.items.back().params[5], 50.1, 14.415), 0.0, 1e-6);
  // Location 3 is 13 m north and 4.5 m east of the depot: so it is on the map, whatever the frame's (0, 0).
  const GeoPoint g = frame.to_geo(p.problem.instance.locations[3].position);
  EXPECT_NEAR(geodesic_distance_m(50.1, 14.415, g.latitude, g.longitude), std::hypot(4.5, 13.0), 1e-3);
  // A second vehicle's home is its own depot: 30 m east of the first here.
  Problem second = p.problem;
  std::swap(second.instance.locations[0], second.instance.locations[2]);
  const MissionFrame other = mission_frame(origin, p.problem.instance.locations[0].position, second, 10.0);
  const GeoPoint h2 = other.home_geo();
  EXPECT_NEAR(geodesic_distance_m(h2.latitude, h2.longitude, 50.1, 14.415), std::hypot(24.0, 5.5), 1e-3);
}

// Issue #34, finding 3: a planar tour became a mission at 0 m above home. It needs a flight altitude, at least the
// lowest take-off altitude; an instance with altitudes of its own refuses one.
TEST(MissionFrame, APlanarTourNeedsAFlightAltitude) {
  const Placed p = metric("0 0 0\n20 0 0\n20 20 0\n");
  const GeoOrigin origin{50.1, 14.415, std::nullopt};
  const Vec3 anchor = p.problem.instance.locations[0].position;
  EXPECT_THROW(mission_frame(origin, anchor, p.problem, std::nullopt), InputError);
  EXPECT_THROW(mission_frame(origin, anchor, p.problem, 1.0), InputError);
  const MissionFrame f = mission_frame(origin, anchor, p.problem, 12.0);
  const MissionSource src{p.solution, p.problem, p.trajectory, f};
  const auto w = mission_waypoints(src, {});
  const Mission m = make_mission(src, w, {});
  EXPECT_DOUBLE_EQ(m.items.front().params[6], 12.0);  // the take-off's altitude
  for (const MissionItem& it : m.items) {
    if (it.command == kNavWaypoint) {
      EXPECT_DOUBLE_EQ(it.params[6], 12.0);
    }
  }
  const Placed air = metric("0 0 5\n20 0 10\n20 20 5\n");
  EXPECT_THROW(mission_frame(origin, air.problem.instance.locations[0].position, air.problem, 12.0), InputError);
  EXPECT_NO_THROW(mission_frame(origin, air.problem.instance.locations[0].position, air.problem, std::nullopt));
}

// Issue #34, finding 6: each speed item carried the leg's mean 3D speed, above the horizontal limit on a climbing
// leg and 0 on a leg of no duration. Now each is the highest horizontal speed the tour reaches on that leg: never
// above the limit, never below 1 m/s, and never below what the trajectory flies there.
TEST(MissionExport, SpeedItemsAreHorizontalAndWithinTheLimit) {
  const Placed p = metric("0 0 5\n30 0 15\n30 30 5\n0 30 15\n", 2.0);
  const MissionFrame f = mission_frame({50.1, 14.415, std::nullopt}, p.problem.instance.locations[0].position,
                                       p.problem, std::nullopt);
  const MissionSource src{p.solution, p.problem, p.trajectory, f};
  for (const MissionWaypoints kind : {MissionWaypoints::visits, MissionWaypoints::samples}) {
    MissionOptions o;
    o.waypoints = kind, o.sample_step_s = 0.5;
    const auto w = mission_waypoints(src, o);
    const Mission m = make_mission(src, w, o);
    std::size_t speeds = 0;
    for (const MissionItem& it : m.items)
      if (it.command == kDoChangeSpeed) {
        ++speeds;
        EXPECT_EQ(it.params[0], 1.0);  // ground speed
        EXPECT_LE(it.params[1], p.problem.limits.v_horiz);
        EXPECT_GE(it.params[1], 1.0);
      }
    EXPECT_EQ(speeds, w.size() - 1);
    const auto states = p.trajectory.sample(0.02);
    for (std::size_t k = 1; k < w.size(); ++k)
      for (const TrajectoryState& s : states) {
        if (s.t > w[k - 1].time_s + 1e-9 && s.t < w[k].time_s - 1e-9) {
          EXPECT_LE(std::hypot(s.velocity.x(), s.velocity.y()), w[k].leg_speed_mps + 1e-9);
        }
      }
  }
}

// Issue #34, finding 7: a radius on the depot row moved the take-off off the depot (the trajectory may start inside
// its disc); the take-off and the landing are at home whatever the tour's first point.
TEST(MissionExport, TakeOffAndLandingAreAtHomeEvenWhenTheTourStartsInsideTheDepotsDisc) {
  const Placed p = metric("0 0 5 2.5\n30 0 5\n30 30 5\n0 30 5\n", 1.0);
  const MissionFrame f = mission_frame({50.1, 14.415, 300.0}, p.problem.instance.locations[0].position, p.problem,
                                       std::nullopt);
  const MissionSource src{p.solution, p.problem, p.trajectory, f};
  const auto w = mission_waypoints(src, {});
  EXPECT_LT((w.front().local - p.problem.instance.locations[0].position).norm(), 1e-12);
  EXPECT_LT((w.back().local - p.problem.instance.locations[0].position).norm(), 1e-12);
  const Mission m = make_mission(src, w, {});
  EXPECT_NEAR(geodesic_distance_m(m.items.front().params[4], m.items.front().params[5], 50.1, 14.415), 0.0, 1e-6);
  // Home's altitude above mean sea level through the geoid: 300 m above the ellipsoid is 254.93 m here (PROJ's
  // cs2cs on EGM96 gives 254.9259 for 50.1 N 14.415 E at h = 300).
  if (Geoid::installed()) {
    ASSERT_TRUE(m.home_amsl_m);
    EXPECT_NEAR(*m.home_amsl_m, 254.9259, 1e-3);
  }
}

// RFC 7946 section 3.1.9: a path that crosses the antimeridian is cut there into a MultiLineString.
TEST(MissionExport, GeoJsonCutsAPathAtTheAntimeridian) {
  const Placed p = metric("0 0 5\n-300 100 5\n300 100 5\n", 1.0);
  const MissionFrame f = mission_frame({-16.5, 179.999, std::nullopt}, p.problem.instance.locations[0].position,
                                       p.problem, std::nullopt);
  const MissionSource src{p.solution, p.problem, p.trajectory, f};
  const auto w = mission_waypoints(src, {});
  const json g = json::parse(mission_file(MissionFormat::geojson, src, make_mission(src, w, {}), w, {}));
  const json& flight = g.at("features").at(0).at("geometry");
  ASSERT_EQ(flight.at("type"), "MultiLineString");
  for (const json& part : flight.at("coordinates"))
    for (std::size_t i = 1; i < part.size(); ++i)
      EXPECT_LT(std::abs(part[i][0].get<double>() - part[i - 1][0].get<double>()), 1.0);
  for (const json& part : flight.at("coordinates"))
    for (const json& c : part) EXPECT_LE(std::abs(c[0].get<double>()), 180.0);
}

}  // namespace
}  // namespace survplan
