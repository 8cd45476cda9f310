#include "survplan/request/solve_request.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "survplan/model/energy.hpp"
#include "survplan/system/error.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {

std::unique_ptr<Solver> check_request(const SolveRequest& r) {
  auto solver = require_solver(r.solver, "solver", r.command);
  solver->read_parameters(r.options.params);
  check_time_limit(solver->name(), r.options.time_limit_s);
  check_restarts(r.restarts, r.threads);
  if (r.vehicles && !r.depots.empty())
    throw InputError("vehicles and depots: give the team once (M vehicles at row 0, or one per depot row)");
  if (r.vehicles && (*r.vehicles < 1 || *r.vehicles > kMaxVehicles))
    throw InputError(fmt::format("vehicles: expected 1 to {}, got {}", kMaxVehicles, *r.vehicles));
  if (r.options.trace && (r.is_team() || r.restarts > 1))
    throw InputError("trace: the trace of one solve of one vehicle, so far (not of a team or of restarts)");
  if (r.is_team()) {
    if (r.restarts > 1 || r.threads > 1) throw InputError("restarts and threads: for one vehicle only, so far");
    r.team.validate(*solver);
  }
  return solver;
}

bool SolveOutcome::has_tour() const {
  if (single) return !single->solution.path.empty();
  return std::any_of(team->solution.vehicles.begin(), team->solution.vehicles.end(),
                     [](const Solution& v) { return !v.path.empty(); });
}

double SolveOutcome::tte_s() const { return single ? single->solution.tte_s : team->solution.tte_s; }
double SolveOutcome::length_m() const { return single ? single->solution.length_m : team->solution.length_m(); }

double SolveOutcome::energy_wh() const {
  if (single) return solution_energy_wh(single->solution);
  double sum = 0.0;
  for (const auto& v : team->solution.vehicles) sum += solution_energy_wh(v);
  return sum;
}

SolveOutcome run_request(const SolveRequest& r) {
  const auto solver = check_request(r);
  SolveOutcome out;
  if (r.is_team()) {
    TeamProblem problem = r.vehicles ? TeamProblem::from_first_row(r.instance, r.delta, r.limits, *r.vehicles)
                                     : TeamProblem{r.instance, r.delta, r.limits, r.depots};
    problem.objective = r.objective;
    out.team = solve_team(*solver, problem, r.options, r.team);
    out.team->solution.instance = r.instance_label;
    out.team->solution.origin = r.instance.origin;
    for (Solution& v : out.team->solution.vehicles) v.origin = r.instance.origin;
  } else {
    const Problem problem{r.instance, r.delta, r.limits};
    out.single = r.restarts > 1 || r.threads > 1 ? solve_restarts(*solver, problem, r.options, r.restarts, r.threads)
                                                 : solver->solve(problem, r.options);
    out.single->solution.instance = r.instance_label;
    out.single->solution.origin = r.instance.origin;
  }
  return out;
}

}  // namespace survplan
