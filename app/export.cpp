// `survplan export`: a solution's trajectory and path as CSV beside it, or as a mission an autopilot loads.
#include <fmt/format.h>

#include <filesystem>

#include "commands.hpp"
#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/field/mission_export.hpp"
#include "survplan/field/mission_replay.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/formats/team_file.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/sweep/trial_runner.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/formats/trajectory_csv.hpp"

namespace survplan::app {
namespace {

std::string default_extension(MissionFormat f) {
  switch (f) {
    case MissionFormat::plan: return ".plan";
    case MissionFormat::wpl: return ".waypoints";
    case MissionFormat::geojson: return ".geojson";
    case MissionFormat::kml: return ".kml";
  }
  return ".txt";
}

// The file a solution's export goes to: --out, or the solution's name with `extension`.
std::string output_of(const std::string& solution, const std::string& out, const std::string& extension) {
  return out.empty() ? std::filesystem::path(solution).replace_extension(extension).string() : out;
}

// What one vehicle flies, from a solution file: the file's own route, or one vehicle of a team's plan with its own
// problem (team.hpp, vehicle_alone); the instance it was read from and that instance's depot (row 0, which places
// the frame on the Earth); and the file its export goes to.
struct VehicleFlight {
  std::string name;  // the solution file, and "vehicle k" for a team's
  Solution solution;
  std::optional<Problem> problem;  // a team vehicle's own; a single route's is read from its instance when needed
  std::string instance;            // the instance file, where it was resolved
  Vec3 anchor = Vec3::Zero();      // the instance's row 0
  std::string out;
};

// The flights of a solution file: one for a single route, written to --out or the solution's name with
// `extension`; one per moving vehicle of a team, written to that name with "-vehicle<k>" before the extension (a
// vehicle that stays at its depot has nothing to fly). `instance` is --instance; `need_problem` reads a single
// route's instance too.
std::vector<VehicleFlight> flights_of(const std::string& file, const std::string& out, const std::string& extension,
                                      const std::string& instance, bool need_problem) {
  const std::string to = output_of(file, out, extension);
  if (solution_format(file) != kTeamSolutionFormat) {
    VehicleFlight f{file, read_solution(file), std::nullopt, "", Vec3::Zero(), to};
    if (need_problem) {
      f.instance = solution_instance(instance, file, f.solution.instance);
      Instance inst = read_instance(f.instance);
      f.anchor = inst.locations.front().position;
      f.problem = Problem{std::move(inst), f.solution.delta, f.solution.limits};
    }
    return {std::move(f)};
  }
  const TeamSolution team = read_team_solution(file);
  const std::string instance_file = solution_instance(instance, file, team.instance);
  const TeamProblem problem = team_problem_of(team, read_instance(instance_file));
  // The extension is the format's (".setpoints.csv" whole), or --out's last one.
  const std::string ext = out.empty() ? extension : std::filesystem::path(to).extension().string();
  const std::string stem = to.substr(0, to.size() - ext.size());
  std::vector<VehicleFlight> flights;
  for (std::size_t k = 0; k < team.vehicles.size(); ++k) {
    if (team.vehicles[k].path.empty()) {
      fmt::print("{}: vehicle {} stays at its depot: nothing to export\n", file, k);
      continue;
    }
    auto [own, solution] = vehicle_alone(problem, team, k);
    flights.push_back({fmt::format("{} vehicle {}", file, k), std::move(solution), std::move(own), instance_file,
                       problem.instance.locations.front().position, fmt::format("{}-vehicle{}{}", stem, k, ext)});
  }
  return flights;
}

// Every output against every input (the solution files and the instances they read) and against every other
// output, by the file's identity, before anything is written.
void refuse_collisions(const std::vector<std::string>& solutions, const std::vector<VehicleFlight>& flights,
                       const std::string& out_flag) {
  std::vector<std::pair<std::string, std::string>> inputs, outputs;
  for (const std::string& s : solutions) inputs.emplace_back("solution", s);
  for (const VehicleFlight& f : flights) {
    if (!f.instance.empty()) inputs.emplace_back(fmt::format("instance of {}", f.name), f.instance);
    outputs.emplace_back(out_flag, f.out);
  }
  refuse_same_paths(inputs, outputs);
}

// Writes one vehicle's mission and prints its times: the trajectory's TTE, and the mission as the firmware flies it
// (mission_replay.hpp's model), with the locations that flight sees only from outside their radius.
void export_mission(const VehicleFlight& f, const GeoOrigin& origin, std::optional<double> altitude,
                    MissionFormat format, const std::string& format_name, const MissionOptions& options) {
  const Problem& problem = *f.problem;
  const Trajectory trajectory = VelocityProfiler(f.solution.limits).trajectory(f.solution.path);  // verified and flown
  const VerificationReport report = verify(problem, f.solution, trajectory);
  if (!report.ok())
    throw InputError(fmt::format("{}: fails verification against {} ({} violation(s), the first: {}); export writes "
                                 "missions of verified tours only (`survplan verify` lists them)",
                                 f.name, f.instance, report.violations.size(), report.violations.front()));
  const MissionFrame frame = mission_frame(origin, f.anchor, problem, altitude);
  const MissionSource source{f.solution, problem, trajectory, frame};
  const std::vector<MissionWaypoint> waypoints = mission_waypoints(source, options);
  const Mission mission = make_mission(source, waypoints, options);
  const ReplayedFlight flown = replay(mission, {options.firmware, f.solution.limits});
  write_file_atomically(f.out, mission_file(format, source, mission, waypoints, options));
  fmt::print("{}: {} mission of {} waypoints in {} (TTE {:.3f} s; as {} flies it, by survplan replay's model, "
             "{:.3f} s from take-off to landing",
             f.name, format_name, waypoints.size(), f.out, trajectory.duration(), firmware_name(options.firmware),
             flown.duration_s);
  std::size_t missed = 0;
  double worst = 0.0;
  const PolylineIndex flown_path(flown.states);
  for (std::size_t i = 1; i < problem.instance.size(); ++i) {
    const double excess = miss_m(flown_path, mission, frame, problem.instance.locations[i].position, problem.radius(i));
    if (excess > 1e-6) ++missed, worst = std::max(worst, excess);
  }
  if (missed > 0) fmt::print(", which misses {} location(s) by up to {:.2f} m", missed, worst);
  fmt::print(")\n");
  if (!mission.home_amsl_m)
    fmt::print("{}: home's height is unknown (no height in the instance or --origin), so the file's home altitude "
               "above mean sea level is 0; the autopilot's own home replaces it\n",
               f.name);
}

}  // namespace

Action add_export(CLI::App& app) {
  struct Options {
    std::vector<std::string> files;
    std::string format = "csv", out, instance, waypoints = "visits", firmware = "px4", origin, frame = "ned";
    double step = 1.0, acceptance = 1.0, rate = 50.0, altitude = 0.0;
  };
  auto o = std::make_shared<Options>();
  app.add_option("SOLUTION", o->files, "Solution files (survplan-solution/1 JSON)")->required();
  app.add_option("--format", o->format,
                 "csv (trajectory and path CSV beside each solution; the default), or a mission: plan "
                 "(QGroundControl), wpl (QGC WPL 110), geojson, kml; or setpoints (the trajectory at --rate in "
                 "--frame, for offboard control)");
  app.add_option("--out", o->out,
                 "The mission or setpoints file (default: the solution's name with the format's extension); a team's "
                 "plan writes one per vehicle, with -vehicle<k> before the extension");
  app.add_option("--instance", o->instance,
                 "Instance file (default: the solution's, as written in it or relative to the solution's folder)");
  app.add_option("--waypoints", o->waypoints, "visits (where each location is seen; the default) or samples (of the "
                                              "trajectory, every --step seconds)");
  app.add_option("--step", o->step, "Seconds between path samples (default 1)")->check(within(0.02, 3600.0));
  app.add_option("--acceptance", o->acceptance, "Acceptance radius of each waypoint [m] (default 1; PX4 uses it, "
                                                "ArduPilot its WPNAV_RADIUS)")
      ->check(within(0.01, 1000.0));
  CLI::Option* rate = app.add_option("--rate", o->rate, "Setpoints per second (default 50)")->check(within(0.1, 1000.0));
  CLI::Option* frame_flag =
      app.add_option("--frame", o->frame, "ned (north, east, down; the default) or enu (east, north, up), for setpoints");
  app.add_option("--firmware", o->firmware, "px4 (the default) or ardupilot: the .plan's firmwareType and the rules "
                                            "its printed flight time follows");
  app.add_option("--origin", o->origin,
                 "LAT,LON[,HEIGHT]: where the depot (the instance's first row) lies, HEIGHT its height above the "
                 "WGS84 ellipsoid, for a solution whose instance was not read from a map");
  CLI::Option* altitude = app.add_option("--altitude", o->altitude,
                                         "Flight altitude above the take-off point [m] for a planar tour (at least 2.5)");
  return [o, rate, frame_flag, altitude] {
    if (o->format != "setpoints" && (rate->count() > 0 || frame_flag->count() > 0))
      throw InputError("--rate and --frame go with --format setpoints");
    const bool mission_format = o->format != "csv" && o->format != "setpoints";
    if (!mission_format && altitude->count() > 0) throw InputError("--altitude goes with a mission --format");
    const auto one_out = [&](const char* what) {
      if (o->files.size() > 1 && !o->out.empty())
        throw InputError(fmt::format("--out names one {} file: give one SOLUTION, or leave --out out", what));
    };
    if (o->format == "csv") {
      if (!o->out.empty() || !o->origin.empty()) throw InputError("--out and --origin go with a mission --format");
      std::vector<std::pair<std::string, std::string>> inputs, outputs;
      std::vector<sweep::KeptFiles> kept_of;
      for (const auto& file : o->files) {
        inputs.emplace_back("SOLUTION", file);
        kept_of.push_back(sweep::kept_files(file));
        outputs.emplace_back("trajectory", kept_of.back().trajectory), outputs.emplace_back("path", kept_of.back().path);
      }
      refuse_same_paths(inputs, outputs);
      for (std::size_t k = 0; k < o->files.size(); ++k) {
        const std::string& file = o->files[k];
        const sweep::KeptFiles& kept = kept_of[k];
        if (solution_format(file) == kTeamSolutionFormat)
          sweep::write_kept_files(read_team_solution(file), kept);
        else
          sweep::write_kept_files(read_solution(file), kept);
        fmt::print("{}: {} and {}\n", file, kept.trajectory, kept.path);
      }
      return kOk;
    }
    if (o->format == "setpoints") {
      if (!o->origin.empty()) throw InputError("--origin goes with a mission --format; setpoints are local");
      const SetpointFrame frame = parse_setpoint_frame(o->frame);
      one_out("setpoints");
      std::vector<VehicleFlight> all;
      for (const auto& file : o->files)
        for (VehicleFlight& f : flights_of(file, o->out, ".setpoints.csv", o->instance, false)) all.push_back(std::move(f));
      refuse_collisions(o->files, all, "--out");
      for (const VehicleFlight& f : all) {
        const Trajectory trajectory = VelocityProfiler(f.solution.limits).trajectory(f.solution.path);
        write_file_atomically(f.out, setpoint_csv(trajectory, o->rate, frame));
        fmt::print("{}: setpoints at {} Hz in {} in {} (TTE {:.3f} s)\n", f.name, format_number(o->rate), o->frame,
                   f.out, trajectory.duration());
      }
      return kOk;
    }
    const MissionFormat format = parse_mission_format(o->format);
    MissionOptions options;
    options.waypoints = parse_mission_waypoints(o->waypoints);
    options.sample_step_s = o->step, options.acceptance_radius_m = o->acceptance;
    options.firmware = parse_firmware(o->firmware);
    one_out("mission");
    const std::optional<GeoOrigin> given_origin =
        o->origin.empty() ? std::nullopt : std::optional<GeoOrigin>(parse_origin(o->origin));
    const std::optional<double> flight_altitude =
        altitude->count() > 0 ? std::optional<double>(o->altitude) : std::nullopt;
    std::vector<VehicleFlight> all;
    for (const auto& file : o->files)
      for (VehicleFlight& f : flights_of(file, o->out, default_extension(format), o->instance, true)) {
        const Solution& s = f.solution;
        if (given_origin && s.origin && !(*given_origin == *s.origin))
          throw InputError(fmt::format("{}: --origin {} differs from the solution's own origin {:.9f},{:.9f} (from its "
                                       "instance's map); leave --origin out",
                                       file, o->origin, s.origin->latitude, s.origin->longitude));
        if (!given_origin && !s.origin)
          throw InputError(fmt::format("{}: no geodetic origin (its instance was not read from GeoJSON or a lat,lon "
                                       "CSV); give --origin LAT,LON[,HEIGHT] of its depot",
                                       file));
        all.push_back(std::move(f));
      }
    refuse_collisions(o->files, all, "--out");
    for (const VehicleFlight& f : all)
      export_mission(f, given_origin ? *given_origin : *f.solution.origin, flight_altitude, format, o->format, options);
    return kOk;
  };
}

}  // namespace survplan::app
