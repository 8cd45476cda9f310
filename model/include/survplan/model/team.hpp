#pragma once
// Several vehicles (the paper's future work; Faigl et al., J. Field Robotics 2018): each starts and ends at rest at
// its own depot, every location is seen by at least one of them, and the mission time is the longest vehicle's TTE
// (min-max) or the sum of all (min-sum). Its file: team_file.hpp; its verification: team_verification.hpp.
#include <string>
#include <utility>
#include <vector>

#include "survplan/model/instance.hpp"
#include "survplan/model/solution.hpp"

namespace survplan {

/// The most vehicles a team problem may have.
inline constexpr std::size_t kMaxVehicles = 1000;

enum class TeamObjective { MinMax, MinSum };
/// "min-max" or "min-sum"; throws InputError naming `what` otherwise.
TeamObjective parse_objective(const std::string& text, const std::string& what);
std::string objective_name(TeamObjective objective);

struct TeamProblem {
  Instance instance;
  double delta = 0.0;
  VehicleLimits limits;
  std::vector<std::size_t> depots;  ///< instance rows, one per vehicle (several may share one); not locations
  TeamObjective objective = TeamObjective::MinMax;

  /// `m` vehicles at row 0: rows 1.. are the locations.
  static TeamProblem from_first_row(Instance instance, double delta, VehicleLimits limits, std::size_t m);
  /// The rows to see: every row that is no vehicle's depot.
  std::vector<std::size_t> locations() const;
  /// Vehicle k's own problem: its depot row first (radius its own, else 0), then `rows` in the given order, each
  /// with its radius in the team problem.
  Problem vehicle_problem(std::size_t k, const std::vector<std::size_t>& rows) const;
  /// The radius of row i: its own where given, else 0 for a depot row and delta for the others.
  double radius(std::size_t row) const;
  /// Throws InputError for no vehicle, a depot row out of range, a bad delta or limits.
  void validate() const;
};

/// A team's plan: one single-vehicle solution per vehicle, its sequence in instance rows (its depot first), an
/// empty path for a vehicle that stays at its depot.
struct TeamSolution {
  std::string solver;
  std::string parameters_json = "{}";
  std::string instance;
  VehicleLimits limits;
  double delta = 0.0;
  std::uint64_t seed = 0;
  std::optional<GeoOrigin> origin;  ///< the instance's, when it was read from a map
  TeamObjective objective = TeamObjective::MinMax;
  std::vector<std::size_t> depots;
  std::vector<Solution> vehicles;
  double tte_s = 0.0;        ///< the mission time: the longest vehicle's TTE
  double total_tte_s = 0.0;  ///< the sum over the vehicles
  double cpu_time_s = 0.0;
  /// The objective's value: tte_s (min-max) or total_tte_s (min-sum).
  double cost() const { return objective == TeamObjective::MinMax ? tte_s : total_tte_s; }
  double length_m() const;
};

/// A single-vehicle solution with the team's solver, parameters, instance, limits, delta and seed, and no route:
/// what every vehicle of the team starts from, and the header of a team file.
Solution vehicle_header(const TeamSolution& team);

/// The header fields a single-vehicle solution and a team solution share (solver, parameters, instance, limits,
/// delta, seed), from one to the other.
template <class From, class To>
void copy_header(const From& from, To& to) {
  to.solver = from.solver;
  to.parameters_json = from.parameters_json;
  to.instance = from.instance;
  to.limits = from.limits;
  to.delta = from.delta;
  to.seed = from.seed;
  to.origin = from.origin;
}

/// The team problem a team solution was planned for: its depots, delta, limits and objective on `instance`.
TeamProblem team_problem_of(const TeamSolution& solution, Instance instance);

/// Vehicle k of a team's plan on its own, for what takes one vehicle (missions, setpoints): its problem (its depot,
/// then the rows it sees in its order; TeamProblem::vehicle_problem) and its solution with the sequence renumbered
/// to that problem's rows. Throws InputError when k is no vehicle of the plan or its sequence does not start at its
/// depot.
std::pair<Problem, Solution> vehicle_alone(const TeamProblem& problem, const TeamSolution& team, std::size_t k);

}  // namespace survplan
