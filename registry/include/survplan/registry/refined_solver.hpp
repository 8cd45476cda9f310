#pragma once
// `refine`: a method of the registry followed by the time-optimal reference for its visiting order
// (flight/refine.hpp): what lets a sweep show how much a given order still allows.
#include "survplan/solvers/solver.hpp"

namespace survplan {

class RefinedSolver : public Solver {
public:
  std::string name() const override { return "refine"; }
  std::vector<ParameterSpec> parameters() const override;

protected:
  Plan plan(const PlanContext& context) const override;
};

}  // namespace survplan
