// The team's problem and solution (docs/team.md).
#include "survplan/model/team.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "survplan/system/error.hpp"
#include "survplan/model/input_limits.hpp"

namespace survplan {

TeamObjective parse_objective(const std::string& text, const std::string& what) {
  if (text == "min-max") return TeamObjective::MinMax;
  if (text == "min-sum") return TeamObjective::MinSum;
  throw InputError(fmt::format("{}: '{}' is not an objective (min-max or min-sum)", what, text));
}

std::string objective_name(TeamObjective objective) {
  return objective == TeamObjective::MinMax ? "min-max" : "min-sum";
}

TeamProblem TeamProblem::from_first_row(Instance instance, double delta, VehicleLimits limits, std::size_t m) {
  TeamProblem p;
  p.instance = std::move(instance);
  p.delta = delta;
  p.limits = limits;
  p.depots.assign(m, 0);
  return p;
}

std::vector<std::size_t> TeamProblem::locations() const {
  std::vector<bool> depot(instance.size(), false);
  for (const auto d : depots)
    if (d < depot.size()) depot[d] = true;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < instance.size(); ++i)
    if (!depot[i]) out.push_back(i);
  return out;
}

double TeamProblem::radius(std::size_t row) const {
  const auto& own = instance.locations.at(row).radius;
  if (own) return *own;
  return std::find(depots.begin(), depots.end(), row) != depots.end() ? 0.0 : delta;
}

Problem TeamProblem::vehicle_problem(std::size_t k, const std::vector<std::size_t>& rows) const {
  // Locations are copied as they are: a row without its own radius gets 0 as the vehicle's depot (index 0) and
  // delta elsewhere, as in the team problem. With one vehicle at row 0 this is the instance itself.
  Problem p;
  p.instance.name = instance.name;
  p.instance.locations.push_back(instance.locations.at(depots.at(k)));
  for (const auto r : rows) p.instance.locations.push_back(instance.locations.at(r));
  p.delta = delta;
  p.limits = limits;
  return p;
}

void TeamProblem::validate() const {
  Problem{instance, delta, limits}.validate();
  if (depots.empty()) throw InputError("a team needs at least one vehicle");
  if (depots.size() > kMaxVehicles)
    throw InputError(fmt::format("{} vehicles, more than the {} supported", depots.size(), kMaxVehicles));
  for (const auto d : depots)
    if (d >= instance.size())
      throw InputError(fmt::format("depot row {} is beyond the instance's {} rows", d, instance.size()));
  if (locations().empty()) throw InputError("every row of the instance is a depot: no location is left to see");
}

double TeamSolution::length_m() const {
  double sum = 0.0;
  for (const auto& v : vehicles) sum += v.length_m;
  return sum;
}

Solution vehicle_header(const TeamSolution& s) {
  Solution h;
  copy_header(s, h);
  return h;
}

std::pair<Problem, Solution> vehicle_alone(const TeamProblem& problem, const TeamSolution& team, std::size_t k) {
  if (k >= team.vehicles.size() || k >= problem.depots.size())
    throw InputError(fmt::format("vehicle {}: the plan has {} vehicles", k, team.vehicles.size()));
  Solution s = team.vehicles[k];
  if (s.sequence.empty() || s.sequence.front() != problem.depots[k])
    throw InputError(fmt::format("vehicle {}: its sequence does not start at its depot, row {}", k, problem.depots[k]));
  const std::vector<std::size_t> rows(s.sequence.begin() + 1, s.sequence.end());
  for (const auto r : rows)
    if (r >= problem.instance.size())
      throw InputError(fmt::format("vehicle {}: row {} is beyond the instance's {} rows", k, r, problem.instance.size()));
  for (std::size_t i = 0; i < s.sequence.size(); ++i) s.sequence[i] = i;
  copy_header(team, s);
  return {problem.vehicle_problem(k, rows), std::move(s)};
}

TeamProblem team_problem_of(const TeamSolution& s, Instance instance) {
  TeamProblem p;
  p.instance = std::move(instance);
  p.delta = s.delta;
  p.limits = s.limits;
  p.depots = s.depots;
  p.objective = s.objective;
  return p;
}

}  // namespace survplan
