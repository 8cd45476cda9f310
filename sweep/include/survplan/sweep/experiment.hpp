#pragma once
// An experiment file (JSON, documented in bench/experiments/README.md) and the list of trials it expands into.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "survplan/model/instance.hpp"
#include "survplan/model/limits.hpp"
#include "survplan/solvers/external.hpp"
#include "survplan/team/team_solver.hpp"

namespace survplan::sweep {

struct ExperimentInstance {
  std::string name;  ///< file stem: the CSV's `instance`; unique within the experiment
  std::string path;  ///< resolved against the experiment file's folder
  Instance instance;
  double altitude_lo = 0.0, altitude_hi = 0.0;  ///< as declared, else the locations' z range
  int trials = 0;
  std::vector<std::size_t> depots;  ///< a team, one vehicle per listed row (docs/team.md); empty: one vehicle
};

/// The grid axis that makes every trial a team of that many vehicles at row 0 (docs/team.md).
inline constexpr const char* kVehiclesAxis = "vehicles";

struct ExperimentSolver {
  std::string solver;  ///< registry name
  std::string config;  ///< label of this configuration: the CSV's `config`
  std::map<std::string, std::string> params;  ///< fixed parameters, as text
  std::optional<double> time_limit_s;
  std::vector<std::string> axes;  ///< the grid axes (parameter names) that apply to it, in grid order
  bool keep_solutions = false;
  bool trace = false;  ///< record each trial's improvements (SolverOptions::trace) in <csv stem>-traces/
  std::optional<int> trials;  ///< overrides the instances' trials (e.g. fewer runs of a long time limit)
  ExternalCommand command;    ///< the external solver's program, run in the experiment file's folder
  TeamOptions team;           ///< how a team trial plans (`team`: method, balance, nesting; docs/team.md)
};

/// A grid axis other than delta: a solver parameter and its values (as text), applied to every solver that has
/// the parameter. rho has a column of its own in the CSV; any other axis labels the configuration.
struct GridAxis {
  std::string parameter;
  std::vector<std::string> values;
};

struct Experiment {
  std::string name, description, file;
  std::uint64_t first_seed = 1;
  VehicleLimits limits;
  std::vector<ExperimentInstance> instances;
  std::vector<ExperimentSolver> solvers;
  std::vector<double> delta;
  std::vector<GridAxis> axes;  ///< rho first when swept, then the others in file order
  std::optional<double> trial_timeout_s;  ///< a trial still running after this long is killed and recorded
  /// `bounds`: compute the certified bounds of every (instance, delta) with this time limit each, into the results'
  /// bounds file (bounds_file.hpp)
  std::optional<double> bounds_time_limit_s;
  /// `bounds.flight_time_s`: also the certified flight-time bound over all orders (docs/bounds.md section 8) with
  /// this time limit each
  std::optional<double> bounds_flight_time_s;
};

/// One run: everything that determines its result.
struct Trial {
  std::size_t index = 0;  ///< position in the full expansion; sharding takes index mod N
  const ExperimentInstance* instance = nullptr;
  const ExperimentSolver* solver = nullptr;
  std::string config;                         ///< the solver's label, with its non-rho axis values
  std::map<std::string, std::string> params;  ///< every parameter given to the solver: fixed and axis values
  std::optional<double> rho;                  ///< the solver's rho (given or default); none without one
  double delta = 0.0;
  int trial = 1;  ///< 1-based
  std::uint64_t seed = 1;
  std::size_t vehicles = 0;  ///< grid.vehicles: a team of this many at row 0; 0 without the axis
};

/// Reads and checks an experiment file: every field, solver name, parameter value (type, range and the method's
/// cross-checks, for every grid point) and instance, before anything runs. Throws InputError naming the file
/// and the field.
Experiment read_experiment(const std::string& path);
Experiment parse_experiment(const std::string& json_text, const std::string& source, const std::string& folder);

/// All trials in a fixed order: instance, delta, solver, its grid points (rho first), trial. Pointers refer into
/// `experiment`.
std::vector<Trial> expand_trials(const Experiment& experiment);

/// "K/N" with 1 <= K <= N; throws InputError otherwise.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace survplan::sweep
