#pragma once
// SOM-Bézier: the paper's unsupervised-learning planner (Sec. III). docs/som-bezier.md lists every choice the paper
// leaves open next to its equation numbers.
#include "survplan/model/team.hpp"
#include "survplan/solvers/solver.hpp"

namespace survplan {

class SomBezier : public Solver {
public:
  std::string name() const override { return "som-bezier"; }
  std::vector<ParameterSpec> parameters() const override;

  /// One ring per vehicle (docs/team.md): each ring starts around its depot and alone wins it; every other
  /// location goes to the ring whose chain is closest less balance * v_horiz * (the ring's TTE - the mean TTE), so
  /// the rings with the longer tours attract fewer; the best rings by the team's objective are kept.
  bool plans_teams() const override { return true; }
  std::vector<Plan> plan_team(const TeamPlanContext& context) const override;

protected:
  Plan plan(const PlanContext& context) const override;
  void check(const Parameters& params) const override;
};

}  // namespace survplan
