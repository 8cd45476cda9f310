#pragma once
// An experiment file (JSON, documented in bench/experiments/README.md) and the list of trials it expands into.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "survplan/core/instance.hpp"
#include "survplan/core/limits.hpp"

namespace survplan::app {

struct ExperimentInstance {
  std::string name;  ///< file stem: the CSV's `instance`; unique within the experiment
  std::string path;  ///< resolved against the experiment file's folder
  Instance instance;
  double altitude_lo = 0.0, altitude_hi = 0.0;  ///< as declared, else the locations' z range
  int trials = 0;
};

struct ExperimentSolver {
  std::string solver;  ///< registry name
  std::string config;  ///< label of this configuration: the CSV's `config`
  std::map<std::string, std::string> params;
  std::optional<double> time_limit_s;
  bool uses_rho = false;  ///< the solver has a `rho` parameter, so the grid's rho applies to it
  std::optional<double> rho;  ///< without grid.rho: the rho it runs at (its parameter or default), for the rows
  bool keep_solutions = false;
  std::optional<int> trials;  ///< overrides the instances' trials (e.g. fewer runs of a long time limit)
};

struct Experiment {
  std::string name, description, file;
  std::uint64_t first_seed = 1;
  VehicleLimits limits;
  std::vector<ExperimentInstance> instances;
  std::vector<ExperimentSolver> solvers;
  std::vector<double> rho, delta;
  std::optional<double> trial_timeout_s;  ///< a trial still running after this long is killed and recorded
};

/// One run: everything that determines its result.
struct Trial {
  std::size_t index = 0;  ///< position in the full expansion; sharding takes index mod N
  const ExperimentInstance* instance = nullptr;
  const ExperimentSolver* solver = nullptr;
  std::optional<double> rho;  ///< none for solvers without a rho parameter
  double delta = 0.0;
  int trial = 1;  ///< 1-based
  std::uint64_t seed = 1;
};

/// Reads and checks an experiment file: every field, solver name, parameter and instance, before anything runs.
/// Throws InputError naming the file and the field.
Experiment read_experiment(const std::string& path);
Experiment parse_experiment(const std::string& json_text, const std::string& source, const std::string& folder);

/// All trials in a fixed order: instance, delta, rho, solver, trial. Pointers refer into `experiment`.
std::vector<Trial> expand_trials(const Experiment& experiment);

/// "K/N" with 1 <= K <= N; throws InputError otherwise.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace survplan::app
