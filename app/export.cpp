// `survplan export`: a solution's trajectory and path as CSV beside it, or as a mission an autopilot loads.
#include <fmt/format.h>

#include <filesystem>

#include "commands.hpp"
#include "survplan/core/error.hpp"
#include "survplan/core/files.hpp"
#include "survplan/core/mission_export.hpp"
#include "survplan/core/numbers.hpp"
#include "survplan/core/solution.hpp"
#include "survplan/core/team_file.hpp"
#include "survplan/core/velocity_profile.hpp"
#include "survplan/sweep/trial_runner.hpp"

namespace survplan::app {
namespace {

// "LAT,LON" or "LAT,LON,HEIGHT".
GeoOrigin parse_origin(const std::string& text) {
  std::vector<double> v;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    v.push_back(parse_number(text.substr(start, comma - start), "--origin"));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != 2 && v.size() != 3) throw InputError(fmt::format("--origin '{}': expected LAT,LON[,HEIGHT]", text));
  check_geo_point(v[0], v[1], "--origin");
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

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
// problem (team.hpp, vehicle_alone); and the file its export goes to.
struct VehicleFlight {
  std::string name;  // the solution file, and "vehicle k" for a team's
  Solution solution;
  std::optional<Problem> problem;  // a team vehicle's own; a single route's is read from its instance when needed
  std::string out;
};

// The flights of a solution file: one for a single route, written to --out or the solution's name with
// `extension`; one per moving vehicle of a team, written to that name with "-vehicle<k>" before the extension (a
// vehicle that stays at its depot has nothing to fly). `instance` is --instance.
std::vector<VehicleFlight> flights_of(const std::string& file, const std::string& out, const std::string& extension,
                                      const std::string& instance) {
  const std::string to = output_of(file, out, extension);
  if (solution_format(file) != kTeamSolutionFormat) return {{file, read_solution(file), std::nullopt, to}};
  const TeamSolution team = read_team_solution(file);
  const TeamProblem problem = team_problem_of(team, read_instance(solution_instance(instance, file, team.instance)));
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
    flights.push_back({fmt::format("{} vehicle {}", file, k), std::move(solution), std::move(own),
                       fmt::format("{}-vehicle{}{}", stem, k, ext)});
  }
  return flights;
}

// Writes one vehicle's mission and prints what flying its waypoints costs against streaming the trajectory, both
// timed by the common profile; a corner cut may pass a location outside its radius, which is said.
void export_mission(const VehicleFlight& f, const Problem& problem, const GeoOrigin& origin, MissionFormat format,
                    const std::string& format_name, const MissionOptions& options) {
  const LocalFrame frame(origin);
  VelocityProfiler profiler(f.solution.limits);
  const Trajectory trajectory = profiler.trajectory(f.solution.path);
  const MissionSource source{f.solution, problem, trajectory, frame};
  const std::vector<MissionWaypoint> waypoints = mission_waypoints(source, options);
  write_file_atomically(f.out, mission_file(format, source, waypoints, options));
  fmt::print("{}: {} mission of {} waypoints in {} (TTE {:.3f} s", f.name, format_name,
             waypoints.size(), f.out, trajectory.duration());
  const Path passing = waypoint_flight(waypoints, options.acceptance_radius_m, false);
  fmt::print("; its waypoints flown stop-and-go {:.3f} s, passing through {:.3f} s",
             profiler.travel_time(waypoint_flight(waypoints, options.acceptance_radius_m, true)),
             profiler.travel_time(passing));
  std::size_t missed = 0;
  double worst = 0.0;
  for (std::size_t i = 1; i < problem.instance.size(); ++i) {
    const Vec3& c = problem.instance.locations[i].position;
    const double excess = (passing.closest_point(c).closest.point - c).norm() - problem.radius(i);
    if (excess > 1e-6) ++missed, worst = std::max(worst, excess);
  }
  if (missed > 0) fmt::print(", which misses {} location(s) by up to {:.2f} m", missed, worst);
  fmt::print(")\n");
}

}  // namespace

Action add_export(CLI::App& app) {
  struct Options {
    std::vector<std::string> files;
    std::string format = "csv", out, instance, waypoints = "visits", firmware = "px4", origin, frame = "ned";
    double step = 1.0, acceptance = 1.0, rate = 50.0;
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
  app.add_option("--acceptance", o->acceptance, "Acceptance radius of each waypoint [m] (default 1)")
      ->check(within(0.01, 1000.0));
  CLI::Option* rate = app.add_option("--rate", o->rate, "Setpoints per second (default 50)")->check(within(0.1, 1000.0));
  CLI::Option* frame_flag =
      app.add_option("--frame", o->frame, "ned (north, east, down; the default) or enu (east, north, up), for setpoints");
  app.add_option("--firmware", o->firmware, "px4 (the default) or ardupilot, for a .plan's firmwareType");
  app.add_option("--origin", o->origin,
                 "LAT,LON[,HEIGHT]: where the local frame's origin (the depot) lies, for a solution whose instance "
                 "was not read from a map");
  return [o, rate, frame_flag] {
    if (o->format != "setpoints" && (rate->count() > 0 || frame_flag->count() > 0))
      throw InputError("--rate and --frame go with --format setpoints");
    const auto one_out = [&](const char* what) {
      if (o->files.size() > 1 && !o->out.empty())
        throw InputError(fmt::format("--out names one {} file: give one SOLUTION, or leave --out out", what));
    };
    if (o->format == "csv") {
      if (!o->out.empty() || !o->origin.empty()) throw InputError("--out and --origin go with a mission --format");
      for (const auto& file : o->files) {
        const sweep::KeptFiles kept = sweep::kept_files(file);
        refuse_same_paths({{"SOLUTION", file}}, {{"trajectory", kept.trajectory}, {"path", kept.path}});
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
      for (const auto& file : o->files) {
        for (const VehicleFlight& f : flights_of(file, o->out, ".setpoints.csv", o->instance)) {
          refuse_same_paths({{"SOLUTION", file}, {"--instance", o->instance}}, {{"--out", f.out}});
          const Trajectory trajectory = VelocityProfiler(f.solution.limits).trajectory(f.solution.path);
          write_file_atomically(f.out, setpoint_csv(trajectory, o->rate, frame));
          fmt::print("{}: setpoints at {} Hz in {} in {} (TTE {:.3f} s)\n", f.name, format_number(o->rate), o->frame,
                     f.out, trajectory.duration());
        }
      }
      return kOk;
    }
    const MissionFormat format = parse_mission_format(o->format);
    MissionOptions options;
    options.waypoints = parse_mission_waypoints(o->waypoints);
    options.sample_step_s = o->step, options.acceptance_radius_m = o->acceptance;
    if (o->firmware != "px4" && o->firmware != "ardupilot")
      throw InputError(fmt::format("--firmware '{}': expected px4 or ardupilot", o->firmware));
    options.ardupilot = o->firmware == "ardupilot";
    one_out("mission");
    const std::optional<GeoOrigin> given_origin =
        o->origin.empty() ? std::nullopt : std::optional<GeoOrigin>(parse_origin(o->origin));
    for (const auto& file : o->files) {
      for (const VehicleFlight& f : flights_of(file, o->out, default_extension(format), o->instance)) {
        refuse_same_paths({{"SOLUTION", file}, {"--instance", o->instance}}, {{"--out", f.out}});
        const Solution& s = f.solution;
        const std::optional<GeoOrigin> origin = given_origin ? given_origin : s.origin;
        if (!origin)
          throw InputError(fmt::format("{}: no geodetic origin (its instance was not read from GeoJSON or a lat,lon "
                                       "CSV); give --origin LAT,LON[,HEIGHT] of its depot",
                                       file));
        const Problem problem = f.problem ? *f.problem
                                          : Problem{read_instance(solution_instance(o->instance, file, s.instance)),
                                                    s.delta, s.limits};
        export_mission(f, problem, *origin, format, o->format, options);
      }
    }
    return kOk;
  };
}

}  // namespace survplan::app
