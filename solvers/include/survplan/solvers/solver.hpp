#pragma once
// The interface every method of the project implements: SOM-Bézier and the Dubins baselines alike.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "survplan/core/instance.hpp"
#include "survplan/core/solution.hpp"

namespace survplan {

struct SolverOptions {
  std::uint64_t seed = 1;
  std::optional<double> time_limit_s;         ///< wall-clock budget; a solver stops and returns its best by then
  std::map<std::string, std::string> params;  ///< the solver's own parameters, key=value as documented
};

struct SolverStats {
  int epochs = 0;                   ///< learning epochs or iterations
  std::int64_t tte_evaluations = 0;  ///< travel time evaluations (windows and tours)
  double wall_s = 0.0, cpu_s = 0.0;
  bool feasible = false;  ///< the returned solution passed the verifier
  std::string message;    ///< why it is infeasible, or empty
};

struct SolverResult {
  Solution solution;
  SolverStats stats;
};

/// A documented parameter of a solver.
struct ParameterSpec {
  std::string name, default_value, description;
};

class Solver {
public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  virtual std::vector<ParameterSpec> parameters() const = 0;
  /// Solves; same problem, options and build give the same solution, whatever else runs. Throws InputError for
  /// bad parameters. The result's stats.feasible says whether the solution passed the verifier.
  virtual SolverResult solve(const Problem& problem, const SolverOptions& options) = 0;
};

/// Typed access to SolverOptions::params against a solver's specs; unknown keys and bad values throw InputError
/// naming the key.
class Parameters {
public:
  Parameters(const std::string& solver, const std::vector<ParameterSpec>& specs,
             const std::map<std::string, std::string>& given);
  double number(const std::string& key) const;
  int integer(const std::string& key) const;
  /// All parameters with their values, as a JSON object (for the solution file).
  std::string json() const;

private:
  std::string solver_;
  std::map<std::string, std::string> values_;
};

/// Parses "key=value" into `params`; throws InputError on a missing '='.
void parse_parameter(const std::string& text, std::map<std::string, std::string>& params);

/// The solvers by name ("som-bezier", ...): nullptr for an unknown name.
std::unique_ptr<Solver> make_solver(const std::string& name);
std::vector<std::string> solver_names();

/// CPU time of the calling thread [s].
double thread_cpu_seconds();

}  // namespace survplan
