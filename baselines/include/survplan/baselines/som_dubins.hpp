#pragma once
// SOM for the Dubins TSP with neighbourhoods (after Faigl et al.): a growing ring of neurons adapted to the
// neighbourhoods finds the visiting order and points; the Dubins tour through the winners is then optimised.
#include "survplan/solvers/solver.hpp"

namespace survplan {

class SomDubins : public Solver {
public:
  std::string name() const override { return "som-dubins"; }
  std::vector<ParameterSpec> parameters() const override;

protected:
  Plan plan(const PlanContext& context) const override;
  void check(const Parameters& params) const override;
};

}  // namespace survplan
