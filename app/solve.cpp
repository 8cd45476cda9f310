#include <fmt/format.h>

#include <algorithm>

#include "commands.hpp"
#include "survplan/model/energy.hpp"
#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/model/team.hpp"
#include "survplan/formats/team_file.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/request/solve_request.hpp"
#include "survplan/formats/trajectory_csv.hpp"

namespace survplan::app {

namespace {

struct SolveOptions {
  std::string instance, solver = "som-bezier", out, trajectory, trace, limits, seed = "1", rho, command;
  std::string vehicles, depots, objective = "min-max", nesting = "auto", team_method = "partition";
  double balance = 0.05;
  int restarts = 1, threads = 1;
  double delta = 0.0, dt = 0.01;
  std::optional<double> time_limit, battery_wh;
  double reserve = 0.2;
  std::vector<std::string> params;
  bool list_params = false;
};

// The battery check: the flight's energy against the battery less its reserve. Exit 1 when it does not fit.
int check_battery(const std::vector<const Solution*>& flights, const SolveOptions& o) {
  if (!o.battery_wh) return kOk;
  const double usable = *o.battery_wh * (1.0 - o.reserve);
  int code = kOk;
  for (std::size_t k = 0; k < flights.size(); ++k) {
    const double e = solution_energy_wh(*flights[k]);
    const bool fits = e <= usable;
    fmt::print("battery{}: {:.2f} Wh of {:.2f} Wh usable ({:g} Wh less a {:g} % reserve): {}\n",
               flights.size() > 1 ? fmt::format(" of vehicle {}", k + 1) : "", e, usable, *o.battery_wh,
               100.0 * o.reserve, fits ? "fits" : "DOES NOT FIT");
    if (!fits) code = kInfeasible;
  }
  return code;
}

int report_team(const TeamResult& r, const SolveRequest& request, const SolveOptions& o) {
  const bool any = std::any_of(r.solution.vehicles.begin(), r.solution.vehicles.end(),
                               [](const Solution& v) { return !v.path.empty(); });
  if (!o.out.empty() && any) write_team_solution(r.solution, o.out);
  if (!o.trajectory.empty() && any) write_team_trajectory_csv(r.solution, o.dt, o.trajectory);
  std::string each;
  for (const auto& v : r.solution.vehicles) each += fmt::format("{}{:.3f}", each.empty() ? "" : ", ", v.tte_s);
  double energy = 0.0;
  std::vector<const Solution*> flights;
  for (const auto& v : r.solution.vehicles) energy += solution_energy_wh(v), flights.push_back(&v);
  fmt::print("{} team of {} on {} (delta {} m, seed {}, {}): mission time {:.3f} s (vehicles {} s), total {:.3f} s, "
             "length {:.3f} m, {:.3f} s CPU, {:.3f} s wall, {}, energy {:.3f} Wh\n",
             o.solver, r.solution.depots.size(), o.instance, o.delta, request.options.seed,
             objective_name(request.objective), r.solution.tte_s, each, r.solution.total_tte_s, r.solution.length_m(),
             r.stats.cpu_s, r.stats.wall_s, r.stats.feasible ? "feasible" : "INFEASIBLE", energy);
  if (!r.stats.feasible) {
    fmt::print("reason: {}\n", r.stats.message);
    return kInfeasible;
  }
  return check_battery(flights, o);
}

int report_single(const SolverResult& r, const SolveRequest& request, const SolveOptions& o) {
  if (!o.out.empty() && !r.solution.path.empty()) write_solution(r.solution, o.out);
  if (!o.trace.empty()) write_file_atomically(o.trace, trace_csv(r.trace));
  if (!o.trajectory.empty() && !r.solution.path.empty()) {
    VelocityProfiler profiler(request.limits);
    write_trajectory_csv(profiler.trajectory(r.solution.path).sample(o.dt), o.trajectory);
  }
  fmt::print("{} on {} (delta {} m, seed {}): TTE {:.3f} s, length {:.3f} m, {} epochs, {} TTE evaluations, "
             "{:.3f} s CPU, {:.3f} s wall, {}{}\n",
             o.solver, o.instance, o.delta, r.solution.path.empty() ? request.options.seed : r.solution.seed,
             r.solution.tte_s, r.solution.length_m, r.stats.epochs, r.stats.tte_evaluations, r.stats.cpu_s,
             r.stats.wall_s, r.stats.feasible ? "feasible" : "INFEASIBLE",
             r.solution.energy_wh ? fmt::format(", energy {:.3f} Wh", *r.solution.energy_wh) : "");
  if (!r.stats.feasible) {
    fmt::print("reason: {}\n", r.stats.message);
    return kInfeasible;
  }
  if (request.restarts > 1) fmt::print("{}\n", r.stats.message);
  return check_battery({&r.solution}, o);
}

}  // namespace

Action add_solve(CLI::App& app) {
  using Options = SolveOptions;
  auto o = std::make_shared<Options>();
  app.add_option("INSTANCE", o->instance, "Instance file")->required();
  app.add_option("--solver", o->solver, "Solver: " + solver_list() + ", or external (with --command)");
  app.add_option("--command", o->command,
                 "The external solver's program and arguments, split at white space; placeholders {instance} "
                 "{delta} {limits} {seed} {time_limit} {out} {request} (docs/python.md)");
  app.add_option("--delta", o->delta, "Sensing distance [m]")->check(non_negative());
  app.add_option("--seed", o->seed, "Random seed, a whole number in [0, 2^64 - 1]");
  app.add_option("--out", o->out, "Write the solution file here (replaced if it exists)");
  app.add_option("--trajectory", o->trajectory, "Write the time-sampled trajectory CSV here (replaced if it exists)");
  app.add_option("--dt", o->dt, "Time step of the trajectory CSV [s]")->check(positive());
  app.add_option("--trace", o->trace,
                 "Write each improvement of the best verified tour here as CSV cpu_s,wall_s,tte_s,length_m (replaced "
                 "if it exists); the solve then returns the best verified tour it saw (one vehicle)");
  app.add_option("--limits", o->limits, "Vehicle limits vh,ah,vv,av (default 5,2,1,1)");
  app.add_option("--time-limit", o->time_limit,
                 "Wall-clock budget of the whole solve [s]; the best tour by then, or exit 1 when there is none")
      ->check(positive());
  app.add_option("--rho", o->rho, "Short for --param rho=R: the turning radius of the Dubins solvers [m]");
  app.add_option("--param", o->params, "Solver parameter key=value (repeatable); --list-params shows them");
  app.add_flag("--list-params", o->list_params, "List the solver's parameters and exit");
  app.add_option("--battery", o->battery_wh,
                 "Battery capacity [Wh], up to 1e6: exit 1 unless the flight's energy (docs/energy.md) fits, less the "
                 "reserve")
      ->check(within(1e-6, 1e6));
  CLI::Option* reserve = app.add_option("--reserve", o->reserve,
                                        "With --battery: the share kept in reserve, 0 to 0.9 (default 0.2)")
                             ->check(within(0.0, 0.9));
  app.add_option("--vehicles", o->vehicles, "A team of M vehicles, all starting at row 0 (docs/team.md)");
  app.add_option("--depots", o->depots,
                 "A team, one vehicle per listed row i,j,...: those rows are depots, not locations (docs/team.md)");
  app.add_option("--objective", o->objective, "A team's objective: min-max (mission time, default) or min-sum");
  app.add_option("--nesting", o->nesting,
                 "A team: also plan with the first 1..M-1 vehicles and keep the best (always), never, or when two "
                 "vehicles share a depot (auto, default)");
  app.add_option("--restarts", o->restarts,
                 "Run K seeds (seed, seed + 1, ...), 1 to 10000, and keep the best feasible tour (the same for any "
                 "--threads; one vehicle only)");
  app.add_option("--threads", o->threads, "Threads for --restarts, 1 to 10000 (default 1)");
  app.add_option("--team-method", o->team_method,
                 "A team: partition (any solver, default) or rings (SOM-Bezier with one ring per vehicle)");
  app.add_option("--balance", o->balance, "A team with rings: the balance of the vehicles' shares, 0 to 1000 (default 0.05)");
  return [o, reserve] {
    if (reserve->count() > 0 && !o->battery_wh)
      throw InputError("--reserve goes with --battery: the share of the battery kept in reserve");
    SolveRequest request;
    request.solver = o->solver;
    request.command = ExternalCommand{split_command(o->command), ""};
    if (o->list_params) {
      for (const auto& p : require_solver(request.solver, "--solver", request.command)->parameters())
        fmt::print("{:<20} {:<8} {} ({})\n", p.name, p.default_value, p.description, p.range());
      return kOk;
    }
    request.options.seed = parse_unsigned(o->seed, "--seed");
    request.options.time_limit_s = o->time_limit;
    request.options.trace = !o->trace.empty();
    for (const auto& p : o->params) parse_parameter(p, request.options.params);
    if (!o->rho.empty()) {
      if (request.options.params.count("rho")) throw InputError("--rho and --param rho=: give the turning radius once");
      request.options.params["rho"] = o->rho;
    }
    request.delta = o->delta;
    request.limits = o->limits.empty() ? VehicleLimits{} : VehicleLimits::parse(o->limits);
    request.restarts = o->restarts, request.threads = o->threads;
    if (!o->vehicles.empty()) request.vehicles = static_cast<std::size_t>(parse_unsigned(o->vehicles, "--vehicles"));
    if (!o->depots.empty()) request.depots = parse_rows(o->depots, "--depots");
    request.objective = parse_objective(o->objective, "--objective");
    request.team = {parse_nesting(o->nesting, "--nesting"), parse_team_method(o->team_method, "--team-method"),
                    o->balance};
    check_request(request);  // bad values are refused before the instance is read
    refuse_same_paths({{"INSTANCE", o->instance}},
                      {{"--out", o->out}, {"--trajectory", o->trajectory}, {"--trace", o->trace}});
    request.instance = read_instance(o->instance);
    request.instance_label = o->instance;
    const SolveOutcome outcome = run_request(request);
    return outcome.team ? report_team(*outcome.team, request, *o) : report_single(*outcome.single, request, *o);
  };
}

}  // namespace survplan::app
