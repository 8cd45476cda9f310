#pragma once
// One solve as every front end asks for it: the command line (`survplan solve`), the Python module
// (`survplan.solve`, `survplan.solve_team`) and a sweep's trial all fill a SolveRequest and run it, so that they
// check the same things with the same messages and give the same result for the same request.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "survplan/model/instance.hpp"
#include "survplan/model/team.hpp"
#include "survplan/solvers/external.hpp"
#include "survplan/solvers/solver.hpp"
#include "survplan/team/team_solver.hpp"

namespace survplan {

struct SolveRequest {
  std::string solver = "som-bezier";  ///< a registry name (registry.hpp) or "external"
  ExternalCommand command;            ///< the external solver's program and arguments
  Instance instance;
  std::string instance_label;  ///< what the solution's `instance` field says: the file, or the instance's name
  double delta = 0.0;
  VehicleLimits limits;
  SolverOptions options;  ///< seed, time limit, parameters as text
  /// The best of `restarts` seeds from options.seed on, run on `threads` threads (one vehicle only, so far).
  int restarts = 1, threads = 1;
  /// A team (docs/team.md): this many vehicles at row 0, or one vehicle per listed row; neither: one vehicle.
  std::optional<std::size_t> vehicles;
  std::vector<std::size_t> depots;
  TeamObjective objective = TeamObjective::MinMax;
  TeamOptions team;

  bool is_team() const { return vehicles.has_value() || !depots.empty(); }
};

/// The request's method, after every check that does not need the instance: the solver's name (and command),
/// its parameters and time limit, restarts and threads, the team's size and options. Throws InputError naming the
/// field ("vehicles: expected 1 to 1000").
std::unique_ptr<Solver> check_request(const SolveRequest& request);

/// What a request gave: a single vehicle's result, or a team's.
struct SolveOutcome {
  std::optional<SolverResult> single;
  std::optional<TeamResult> team;

  const SolverStats& stats() const { return single ? single->stats : team->stats; }
  /// Whether there is a tour to write (a team: some vehicle's path).
  bool has_tour() const;
  /// TTE (a team: the mission time) and length (a team: all vehicles') of what was found.
  double tte_s() const;
  double length_m() const;
  /// The flight's battery energy (a team: all vehicles'), by the default power model (model/energy.hpp) [Wh].
  double energy_wh() const;
};

/// Checks the request (check_request, then the instance against the team) and runs it: the method's solve flow,
/// the best of restarts, or the team. The solution's `instance` is request.instance_label.
SolveOutcome run_request(const SolveRequest& request);

}  // namespace survplan
