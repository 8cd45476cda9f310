#pragma once
// A team version of every single-vehicle method: partition the locations among the vehicles by a fast estimate of
// each vehicle's TTE (the shortest tour's order, a smooth chain through points pulled within the radii, the common
// profile), improve the partition by moving and swapping locations while the objective falls, then plan each
// vehicle's part with the method itself. docs/team.md.
#include "survplan/model/team.hpp"
#include "survplan/model/team_verification.hpp"
#include "survplan/solvers/solver.hpp"

namespace survplan {

struct TeamOptions {
  /// Nested: also plan with the first 1, 2, ..., m-1 vehicles (the others staying at their depots) and keep the
  /// best, so that the mission time never grows with m. Auto: nested when two vehicles share a depot (where an
  /// idle vehicle is the natural alternative), else only the m-vehicle plan (about a third of the CPU time).
  enum class Nesting { Auto, Always, Never };
  Nesting nesting = Nesting::Auto;
  /// Partition: the meta-solver above, for every method. Rings: the method plans the whole team itself
  /// (Solver::plan_team; SOM-Bezier's one ring per vehicle learning its share); no nesting.
  enum class Method { Partition, Rings };
  Method method = Method::Partition;
  double ring_balance = 0.05;  ///< Rings: the balance of the vehicles' shares (TeamPlanContext::balance), in [0, 1000]

  /// Throws InputError for a balance out of range, or rings with a method that does not plan teams itself.
  void validate(const Solver& solver) const;
};
/// "partition" or "rings"; throws InputError naming `what` otherwise.
TeamOptions::Method parse_team_method(const std::string& text, const std::string& what);
/// "auto", "always" or "never"; throws InputError naming `what` otherwise.
TeamOptions::Nesting parse_nesting(const std::string& text, const std::string& what);

struct TeamResult {
  TeamSolution solution;
  SolverStats stats;  ///< summed over the vehicles' solves; feasible = the whole team passed verify_team
};

/// Plans for the team with `method` (its parameters, seed and time limit in `options`; every vehicle's solve gets
/// the same seed). With one vehicle at row 0 the result is the method's own solution of the instance. Throws
/// InputError for a bad problem or parameters.
TeamResult solve_team(const Solver& method, const TeamProblem& problem, const SolverOptions& options,
                      const TeamOptions& team = {});

/// The estimate of the time vehicle k needs for `rows` that the partition minimises [s]; 0 for no rows.
double estimated_tte(const TeamProblem& problem, std::size_t k, const std::vector<std::size_t>& rows);

}  // namespace survplan
