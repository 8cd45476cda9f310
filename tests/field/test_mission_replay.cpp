// field/src/mission_replay.cpp: missions read by the published rules of their formats and flown by the firmware's
// mission logic, against flights whose times follow from the limits by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "survplan/system/error.hpp"
#include "survplan/field/mission_replay.hpp"

namespace survplan {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A point `east` and `north` metres from home at 50.1 N 14.415 E (to well under a millimetre over 100 m).
MissionItem at(int command, double east, double north, double altitude, double param1 = 0.0, double param2 = 0.0) {
  const LocalFrame frame({50.1, 14.415, std::nullopt});
  const GeoPoint g = frame.to_geo(Vec3(east, north, altitude));
  return {command, kFrameGlobalRelativeAlt, {param1, param2, 0, kNan, g.latitude, g.longitude, altitude}};
}

Mission mission(std::vector<MissionItem> items) {
  Mission m;
  m.home_latitude = 50.1, m.home_longitude = 14.415, m.home_amsl_m = 200.0;
  m.items = std::move(items);
  return m;
}

// Up 10 m at 1 m/s and 1 m/s^2: 1 s up to speed, 9 m at it, 1 s to rest: 11 s. East 100 m at 5 m/s and 2 m/s^2:
// 2.5 s, 87.5 m in 17.5 s, 2.5 s: 22.5 s. ArduPilot lands at LAND_SPEED 0.5 m/s below LAND_ALT_LOW 10 m: 0.5 s,
// 9.75 m in 19.5 s, 0.5 s: 20.5 s. In all 54 s.
TEST(Replay, AStraightMissionTakesTheTimeItsLimitsGive) {
  const Mission m = mission({at(kNavTakeoff, 0, 0, 10), {kDoChangeSpeed, kFrameMission, {1, 5, -1, 0, 0, 0, 0}},
                             at(kNavWaypoint, 100, 0, 10), at(kNavLand, 100, 0, 0)});
  const ReplayedFlight f = replay(m, {Firmware::ardupilot, {}});
  EXPECT_NEAR(f.duration_s, 11.0 + 22.5 + 20.5, 0.05);
  EXPECT_NEAR(f.lowest_altitude_m, 10.0, 1e-9);
  EXPECT_NEAR(f.highest_altitude_m, 10.0, 1e-9);
  EXPECT_NEAR(geodesic_distance_m(f.takeoff_latitude, f.takeoff_longitude, 50.1, 14.415), 0.0, 1e-6);
  EXPECT_NEAR(geodesic_distance_m(f.landing_latitude, f.landing_longitude, 50.1, 14.415), 100.0, 1e-3);
  EXPECT_GT(f.energy_wh, 0.0);
  // A cruise speed of 2 m/s: 1 s, 98 m in 49 s, 1 s for the leg, 51 s instead of 22.5.
  Mission slow = m;
  slow.items[1].params[1] = 2.0;
  EXPECT_NEAR(replay(slow, {Firmware::ardupilot, {}}).duration_s, 11.0 + 51.0 + 20.5, 0.05);
  // A hold of 3 s at the waypoint adds 3 s.
  Mission held = m;
  held.items[2].params[0] = 3.0;
  EXPECT_NEAR(replay(held, {Firmware::ardupilot, {}}).duration_s, 57.0, 0.05);
}

// PX4 takes each waypoint's acceptance radius (param2) for its corner; ArduPilot ignores it for WPNAV_RADIUS (2 m).
// A wider corner is faster and passes farther from its waypoint.
TEST(Replay, TheCornerFollowsEachFirmwaresAcceptanceRule) {
  const auto square = [](double radius) {
    return mission({at(kNavTakeoff, 0, 0, 10), at(kNavWaypoint, 40, 0, 10, 0, radius), at(kNavWaypoint, 40, 40, 10, 0, radius),
                    at(kNavWaypoint, 0, 40, 10, 0, radius), at(kNavLand, 0, 0, 0)});
  };
  const ReplayedFlight narrow = replay(square(0.5), {Firmware::px4, {}}), wide = replay(square(8.0), {Firmware::px4, {}});
  EXPECT_LT(wide.duration_s, narrow.duration_s);
  const Vec3 corner(40, 0, 10);
  EXPECT_LT(closest_approach(narrow, corner), 0.5);
  EXPECT_GT(closest_approach(wide, corner), 2.0);
  const ReplayedFlight a = replay(square(0.5), {Firmware::ardupilot, {}}), b = replay(square(8.0), {Firmware::ardupilot, {}});
  EXPECT_NEAR(closest_approach(a, corner), closest_approach(b, corner), 1e-9);  // param2 is ignored
  EXPECT_GT(closest_approach(a, corner), 0.5);
}

// Return to launch climbs to the firmware's return altitude (PX4's RTL_RETURN_ALT 60 m) before it flies home.
TEST(Replay, ReturnToLaunchClimbsToTheReturnAltitude) {
  const Mission m = mission({at(kNavTakeoff, 0, 0, 10), at(kNavWaypoint, 50, 0, 10), {kNavReturnToLaunch, kFrameMission, {0, 0, 0, 0, 0, 0, 0}}});
  const ReplayedFlight px4 = replay(m, {Firmware::px4, {}}), ap = replay(m, {Firmware::ardupilot, {}});
  EXPECT_NEAR(px4.highest_altitude_m, 60.0, 1e-9);
  EXPECT_NEAR(ap.highest_altitude_m, 15.0, 1e-9);
  EXPECT_NEAR(geodesic_distance_m(px4.landing_latitude, px4.landing_longitude, 50.1, 14.415), 0.0, 1e-3);
}

TEST(Replay, WhatItCannotFlyIsRefused) {
  EXPECT_THROW(replay(mission({at(kNavWaypoint, 10, 0, 10)}), {}), InputError);  // no take-off
  MissionItem terrain = at(kNavWaypoint, 10, 0, 10);
  terrain.frame = 10;
  EXPECT_THROW(replay(mission({at(kNavTakeoff, 0, 0, 10), terrain}), {}), InputError);
  EXPECT_THROW(replay(mission({at(kNavTakeoff, 0, 0, 10), {177, kFrameMission, {1, 3, 0, 0, 0, 0, 0}}}), {}), InputError);
  EXPECT_THROW(replay(mission({at(kNavTakeoff, 0, 0, 10), at(19, 10, 0, 10)}), {}), InputError);  // loiter time
  // A camera trigger is not flown, and counted.
  const ReplayedFlight f = replay(mission({at(kNavTakeoff, 0, 0, 10), {206, kFrameMission, {1, 0, 0, 0, 0, 0, 0}},
                                           at(kNavLand, 0, 0, 0)}),
                                  {});
  EXPECT_EQ(f.ignored_items, 1u);
}

// QGroundControl's Plan loader (its rules: docs/field.md) and MAVLink's plain-text mission: what each refuses.
TEST(ReadMission, RefusesWhatTheFormatsRulesRefuse) {
  const std::string item = R"({"autoContinue": true, "command": 22, "doJumpId": 1, "frame": 3, "params": [0, 0, 0, null, 50.1, 14.415, 10], "type": "SimpleItem"})";
  const auto plan = [&](const std::string& mission_extra, const std::string& items, const std::string& top = "\"fileType\": \"Plan\", \"version\": 1") {
    return "{" + top + ", \"groundStation\": \"x\", \"geoFence\": {}, \"rallyPoints\": {}, \"mission\": {\"version\": 2, \"firmwareType\": 12, "
           "\"cruiseSpeed\": 5, \"hoverSpeed\": 5, \"plannedHomePosition\": [50.1, 14.415, 200]" + mission_extra +
           ", \"items\": [" + items + "]}}";
  };
  const Mission m = read_mission(plan("", item), "a.plan");
  ASSERT_EQ(m.items.size(), 1u);
  EXPECT_TRUE(std::isnan(m.items[0].params[3]));
  EXPECT_EQ(m.firmware, Firmware::px4);
  EXPECT_EQ(m.home_amsl_m, 200.0);
  const auto refused = [](const std::string& text, const std::string& what) {
    try {
      read_mission(text, "a.plan");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused(plan("", item, "\"fileType\": \"Mission\", \"version\": 1"), "fileType");
  refused(plan("", item, "\"fileType\": \"Plan\", \"version\": 2"), "version 2");
  refused("{\"fileType\": \"Plan\", \"version\": 1}", "groundStation");
  refused(plan("", R"({"command": 22, "doJumpId": 1, "frame": 3, "params": [0,0,0,0,0,0,0], "type": "SimpleItem"})"), "autoContinue");
  refused(plan("", R"({"autoContinue": true, "command": 22, "doJumpId": 1, "frame": 3, "params": [0,0,0], "type": "SimpleItem"})"), "7 values");
  refused(plan("", R"({"autoContinue": true, "command": 22, "doJumpId": 1, "frame": 3, "params": [0,0,0,0,0,0,0], "type": "Other"})"), "neither SimpleItem");
  refused(plan("", R"({"type": "ComplexItem", "complexItemType": "survey"})"), "without its generated items");
  // A survey's generated items are flown.
  const Mission survey = read_mission(plan("", item + ", {\"type\": \"ComplexItem\", \"complexItemType\": \"survey\", "
                                               "\"TransectStyleComplexItem\": {\"Items\": [" + item + "]}}"),
                                      "s.plan");
  EXPECT_EQ(survey.items.size(), 2u);
  const std::string wpl = "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t50.1\t14.415\t200\t1\n1\t0\t3\t22\t0\t0\t0\tnan\t50.1\t14.415\t10\t1\n";
  const Mission w = read_mission(wpl, "a.waypoints");
  ASSERT_EQ(w.items.size(), 1u);
  EXPECT_TRUE(std::isnan(w.items[0].params[3]));
  EXPECT_THROW(read_mission("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t50.1\t14.415\t200\n", "a.waypoints"), InputError);
  EXPECT_THROW(read_mission("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t50.1\t14.415\t200\t1\n2\t0\t3\t22\t0\t0\t0\t0\t50.1\t14.415\t10\t1\n", "a.waypoints"), InputError);
  EXPECT_THROW(read_mission("hello", "x.txt"), InputError);
}

}  // namespace
}  // namespace survplan
