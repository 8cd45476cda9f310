#pragma once
// The memetic algorithm for the DTSPN of Zhang, Chen, Xin and Peng (Chinese Journal of Aeronautics, 2014), as
// described in docs/baselines.md: a genetic search over visiting orders and visiting points with headings, and
// local optimisation of promising tours; it runs until its time limit and returns the shortest tour found.
#include "survplan/solvers/solver.hpp"

namespace survplan {

class Memetic : public Solver {
public:
  std::string name() const override { return "memetic"; }
  std::vector<ParameterSpec> parameters() const override;

protected:
  Plan plan(const PlanContext& context) const override;
  std::optional<double> default_time_limit(const Parameters& params) const override;
};

}  // namespace survplan
