#pragma once
// SOM-Bézier: the paper's unsupervised-learning planner (Sec. III). docs/som-bezier.md lists every choice the paper
// leaves open next to its equation numbers.
#include "survplan/solvers/solver.hpp"

namespace survplan {

class SomBezier : public Solver {
public:
  std::string name() const override { return "som-bezier"; }
  std::vector<ParameterSpec> parameters() const override;

protected:
  Plan plan(const PlanContext& context) const override;
  void check(const Parameters& params) const override;
};

}  // namespace survplan
