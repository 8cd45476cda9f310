// `survplan replay`: a waypoint mission flown by a model of the autopilot's mission logic, against an instance.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "commands.hpp"
#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/geodesy/geodesy.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/field/mission_export.hpp"
#include "survplan/field/mission_replay.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan::app {

Action add_replay(CLI::App& app) {
  struct Options {
    std::vector<std::string> missions;
    std::string instance, origin, firmware, limits, depots = "0";
    std::optional<double> delta, altitude;
  };
  auto o = std::make_shared<Options>();
  app.add_option("MISSION", o->missions, "Mission files: QGroundControl .plan or QGC WPL 110 (.waypoints)")->required();
  app.add_option("--instance", o->instance, "The instance the mission should fly")->required();
  app.add_option("--depots", o->depots,
                 "The instance's rows the vehicles take off from and land at, one per MISSION for a team (default 0; "
                 "one row for several missions replays each alone)");
  app.add_option("--origin", o->origin,
                 "LAT,LON: where the instance's first row lies, for an instance that was not read from a map");
  app.add_option("--altitude", o->altitude, "The flight altitude of a planar instance above the take-off point [m]");
  app.add_option("--delta", o->delta, "Sensing distance [m] of the locations without their own radius");
  app.add_option("--firmware", o->firmware, "px4 or ardupilot (default: the .plan's firmwareType, else px4)");
  app.add_option("--limits", o->limits, "Vehicle limits vh,ah,vv,av (default 5,2,1,1)");
  return [o] {
    const Instance instance = read_instance(o->instance);
    const std::vector<std::size_t> depots = parse_rows(o->depots, "--depots");
    for (const std::size_t row : depots)
      if (row >= instance.size())
        throw InputError(fmt::format("--depots: row {} is beyond the instance's rows 0..{}", row, instance.size() - 1));
    const bool team = depots.size() > 1;
    if (team && depots.size() != o->missions.size())
      throw InputError(fmt::format("--depots names {} rows for {} missions: one per mission (a team), or one for all",
                                   depots.size(), o->missions.size()));
    GeoOrigin origin;
    if (!o->origin.empty()) {
      if (instance.origin) throw InputError(fmt::format("--origin: {} is placed on the map already", o->instance));
      origin = parse_origin(o->origin);
      if (origin.height) throw InputError(fmt::format("--origin '{}': expected LAT,LON", o->origin));
    } else if (instance.origin) {
      origin = *instance.origin;
    } else {
      throw InputError(fmt::format("{}: not read from a map; give --origin LAT,LON of its first row", o->instance));
    }
    const VehicleLimits limits = o->limits.empty() ? VehicleLimits{} : VehicleLimits::parse(o->limits);
    const Problem problem{instance, o->delta.value_or(0.0), limits};
    std::vector<std::size_t> locations;  // every row that is no depot
    for (std::size_t i = 0; i < instance.size(); ++i)
      if (std::find(depots.begin(), depots.end(), i) == depots.end()) {
        if (!o->delta && !instance.locations[i].radius)
          throw InputError(fmt::format("row {} has no radius of its own: give --delta", i));
        locations.push_back(i);
      }
    std::vector<double> best(locations.size(), std::numeric_limits<double>::infinity());  // excess over the radius
    int code = kOk;
    const auto report_seen = [&](const std::vector<double>& excess) {
      std::size_t seen = 0, worst = 0;
      for (std::size_t k = 0; k < excess.size(); ++k) {
        if (excess[k] <= 1e-6) ++seen;
        if (excess[k] > excess[worst]) worst = k;
      }
      fmt::print("  locations seen within their radius: {} of {}", seen, excess.size());
      if (seen < excess.size()) fmt::print("; the worst miss: row {} by {:.3f} m", locations[worst], excess[worst]);
      fmt::print("\n");
      return seen == excess.size();
    };
    for (std::size_t m = 0; m < o->missions.size(); ++m) {
      const std::string& file = o->missions[m];
      const std::size_t depot = depots[team ? m : 0];
      Problem own = problem;  // this vehicle's: its depot first
      std::swap(own.instance.locations[0], own.instance.locations[depot]);
      const MissionFrame frame = mission_frame(origin, instance.locations.front().position, own, o->altitude);
      const Mission mission = read_mission(read_text_file(file, "mission"), file);
      const Firmware firmware =
          !o->firmware.empty() ? parse_firmware(o->firmware) : mission.firmware.value_or(Firmware::px4);
      const ReplayedFlight flown = replay(mission, {firmware, limits});
      const GeoPoint home = frame.home_geo();
      const double off = geodesic_distance_m(home.latitude, home.longitude, flown.takeoff_latitude, flown.takeoff_longitude);
      const double back = geodesic_distance_m(home.latitude, home.longitude, flown.landing_latitude, flown.landing_longitude);
      fmt::print("{}: flown as {} flies a mission, by survplan's model of its mission logic (docs/field.md; no wind, "
                 "no tracking error)\n",
                 file, firmware_name(firmware));
      fmt::print("  take-off {:.3f} m from the depot (row {}), landing {:.3f} m from it\n", off, depot, back);
      fmt::print("  flight time {:.3f} s; altitude above home {:.2f} to {:.2f} m between take-off and landing; energy "
                 "{:.3f} Wh\n",
                 flown.duration_s, flown.lowest_altitude_m, flown.highest_altitude_m, flown.energy_wh);
      std::vector<double> excess(locations.size());
      const PolylineIndex flown_path(flown.states);
      for (std::size_t k = 0; k < locations.size(); ++k) {
        excess[k] = miss_m(flown_path, mission, frame, instance.locations[locations[k]].position,
                           problem.radius(locations[k]), fmt::format("row {}", locations[k]));
        best[k] = std::min(best[k], excess[k]);
      }
      const bool seen_all = team || report_seen(excess);
      if (flown.ignored_items > 0)
        fmt::print("  {} item(s) not flown (camera, region of interest, ...)\n", flown.ignored_items);
      const bool ok = off <= 0.1 && back <= 0.1 && seen_all && flown.lowest_altitude_m >= kMinFlightAltitude - 1e-9;
      if (!ok) code = kInfeasible;
      fmt::print("  {}\n", ok ? "flies the instance as asked" : "does NOT fly the instance as asked");
    }
    if (team) {
      fmt::print("the team of {}:\n", o->missions.size());
      if (!report_seen(best)) code = kInfeasible;
    }
    return code;
  };
}

}  // namespace survplan::app
