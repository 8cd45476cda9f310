#include <fmt/format.h>

#include "commands.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/model/team.hpp"
#include "survplan/formats/team_file.hpp"
#include "survplan/model/team_verification.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/formats/trajectory_csv.hpp"

namespace survplan::app {

namespace {

int print_report(const std::string& file, const VerificationReport& report) {
  for (const auto& v : report.violations) fmt::print("violation: {}\n", v);
  fmt::print("{}: {} ({} violations); max speed {:.3f} m/s horizontal, {:.3f} m/s vertical; max acceleration "
             "{:.3f} m/s^2 horizontal, {:.3f} m/s^2 vertical\n",
             file, report.ok() ? "feasible" : "INFEASIBLE", report.violations.size(), report.max_speed_horiz,
             report.max_speed_vert, report.max_accel_horiz, report.max_accel_vert);
  return report.ok() ? kOk : kInfeasible;
}

}  // namespace

Action add_verify(CLI::App& app) {
  struct Options {
    std::string instance, solution, trajectory, limits;
    std::optional<double> delta;
    double dt = 0.01;
  };
  auto o = std::make_shared<Options>();
  app.add_option("INSTANCE", o->instance, "Instance file")->required();
  app.add_option("SOLUTION", o->solution, "Solution file")->required();
  app.add_option("TRAJECTORY", o->trajectory, "Trajectory CSV; exported from the solution when omitted");
  app.add_option("--delta", o->delta, "Sensing distance [m] (default: the solution's)");
  app.add_option("--limits", o->limits, "Vehicle limits vh,ah,vv,av (default: the solution's)");
  app.add_option("--dt", o->dt, "Time step of the exported trajectory [s]")->check(positive());
  return [o] {
    if (solution_format(o->solution) == kTeamSolutionFormat) {
      if (!o->trajectory.empty())
        throw InputError("TRAJECTORY: a team's trajectories are checked from its solution file, give none");
      const TeamSolution t = read_team_solution(o->solution);
      TeamProblem problem = team_problem_of(t, read_instance(o->instance));
      if (o->delta) problem.delta = *o->delta;
      if (!o->limits.empty()) problem.limits = VehicleLimits::parse(o->limits);
      problem.validate();
      VerificationReport report = verify_team(problem, t, o->dt);
      for (std::size_t k = 0; k < t.vehicles.size(); ++k)
        verify_claims(t.vehicles[k], report, {}, fmt::format("vehicle {}: ", k));
      return print_report(o->solution, report);
    }
    const Solution s = read_solution(o->solution);
    Problem problem{read_instance(o->instance), o->delta.value_or(s.delta),
                    o->limits.empty() ? s.limits : VehicleLimits::parse(o->limits)};
    problem.validate();
    std::vector<TrajectoryState> states;
    if (!o->trajectory.empty()) states = read_trajectory_csv(o->trajectory);
    VerificationReport report = verify(problem, s, o->trajectory.empty() ? nullptr : &states, o->dt);
    verify_claims(s, report);
    return print_report(o->solution, report);
  };
}

}  // namespace survplan::app
