#include <fmt/format.h>

#include "commands.hpp"
#include "survplan/core/error.hpp"
#include "survplan/core/instance.hpp"
#include "survplan/core/solution.hpp"
#include "survplan/core/velocity_profile.hpp"
#include "survplan/core/numbers.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan::app {

Action add_solve(CLI::App& app) {
  struct Options {
    std::string instance, solver = "som-bezier", out, trajectory, limits, seed = "1", rho, command;
    double delta = 0.0, dt = 0.01;
    std::optional<double> time_limit;
    std::vector<std::string> params;
    bool list_params = false;
  };
  auto o = std::make_shared<Options>();
  app.add_option("INSTANCE", o->instance, "Instance file")->required();
  app.add_option("--solver", o->solver, "Solver: " + solver_list() + ", or external (with --command)");
  app.add_option("--command", o->command,
                 "The external solver's program and arguments, split at white space; placeholders {instance} "
                 "{delta} {limits} {seed} {time_limit} {out} {request} (docs/python.md)");
  app.add_option("--delta", o->delta, "Sensing distance [m]")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", o->seed, "Random seed, a whole number in [0, 2^64 - 1]");
  app.add_option("--out", o->out, "Write the solution file here (replaced if it exists)");
  app.add_option("--trajectory", o->trajectory, "Write the time-sampled trajectory CSV here (replaced if it exists)");
  app.add_option("--dt", o->dt, "Time step of the trajectory CSV [s]")->check(CLI::PositiveNumber);
  app.add_option("--limits", o->limits, "Vehicle limits vh,ah,vv,av (default 5,2,1,1)");
  app.add_option("--time-limit", o->time_limit,
                 "Wall-clock budget of the whole solve [s]; the best tour by then, or exit 1 when there is none")
      ->check(CLI::PositiveNumber);
  app.add_option("--rho", o->rho, "Short for --param rho=R: the turning radius of the Dubins solvers [m]");
  app.add_option("--param", o->params, "Solver parameter key=value (repeatable); --list-params shows them");
  app.add_flag("--list-params", o->list_params, "List the solver's parameters and exit");
  return [o] {
    const auto solver = require_solver(o->solver, "--solver", ExternalCommand{split_command(o->command), ""});
    if (o->list_params) {
      for (const auto& p : solver->parameters())
        fmt::print("{:<20} {:<8} {} ({})\n", p.name, p.default_value, p.description, p.range());
      return kOk;
    }
    SolverOptions options;
    options.seed = parse_unsigned(o->seed, "--seed");
    options.time_limit_s = o->time_limit;
    for (const auto& p : o->params) parse_parameter(p, options.params);
    if (!o->rho.empty()) {
      if (options.params.count("rho")) throw InputError("--rho and --param rho=: give the turning radius once");
      options.params["rho"] = o->rho;
    }
    solver->read_parameters(options.params);  // bad values are refused before the instance is read
    refuse_same_paths({{"INSTANCE", o->instance}}, {{"--out", o->out}, {"--trajectory", o->trajectory}});
    Problem problem{read_instance(o->instance), o->delta,
                    o->limits.empty() ? VehicleLimits{} : VehicleLimits::parse(o->limits)};
    SolverResult r = solver->solve(problem, options);
    r.solution.instance = o->instance;
    if (!o->out.empty() && !r.solution.path.empty()) write_solution(r.solution, o->out);
    if (!o->trajectory.empty() && !r.solution.path.empty()) {
      VelocityProfiler profiler(problem.limits);
      write_trajectory_csv(profiler.trajectory(r.solution.path).sample(o->dt), o->trajectory);
    }
    fmt::print("{} on {} (delta {} m, seed {}): TTE {:.3f} s, length {:.3f} m, {} epochs, {} TTE evaluations, "
               "{:.3f} s CPU, {:.3f} s wall, {}\n",
               o->solver, o->instance, o->delta, options.seed, r.solution.tte_s, r.solution.length_m, r.stats.epochs,
               r.stats.tte_evaluations, r.stats.cpu_s, r.stats.wall_s, r.stats.feasible ? "feasible" : "INFEASIBLE");
    if (!r.stats.feasible) {
      fmt::print("reason: {}\n", r.stats.message);
      return kInfeasible;
    }
    return kOk;
  };
}

}  // namespace survplan::app
