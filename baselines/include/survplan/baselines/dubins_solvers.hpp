#pragma once
// Dubins TSP(N) baselines of the paper's comparison (Sec. IV) behind the common solver interface:
// the Alternating Algorithm (Savla, Frazzoli, Bullo) and Local Iterative Optimisation (Vana, Faigl, IROS 2015).
// Both take the visiting order of the exact Euclidean TSP and minimise the Dubins tour length for `rho`.
#include "survplan/solvers/solver.hpp"

namespace survplan {

class AlternatingAlgorithm : public Solver {
public:
  std::string name() const override { return "aa"; }
  std::vector<ParameterSpec> parameters() const override;

protected:
  Plan plan(const PlanContext& context) const override;
};

class LocalIterativeOptimization : public Solver {
public:
  std::string name() const override { return "lio"; }
  std::vector<ParameterSpec> parameters() const override;

protected:
  Plan plan(const PlanContext& context) const override;
};

}  // namespace survplan
