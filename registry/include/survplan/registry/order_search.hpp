#pragma once
// `order-search`: the planner that searches visiting orders for flight time (docs/bounds.md, section 7). Its orders
// come from the length search (the shortest tour's order) and SOM-Bézier's tours; moves of the best order are
// ranked by a quick flight-time estimate, and the best of them are flown by refine (flight/refine.hpp). The best
// verified flight is kept.
#include <optional>

#include "survplan/solvers/solver.hpp"

namespace survplan {

class OrderSearch : public Solver {
public:
  std::string name() const override { return "order-search"; }
  std::vector<ParameterSpec> parameters() const override;

protected:
  Plan plan(const PlanContext& context) const override;
};

/// order-search's tour (seed 1, default parameters), verified: what the flight-time bound prunes with when it is
/// given no tour, found in a fifth of the bound's `bound_time_limit_s` (unlimited without one). Throws InputError
/// when it found no feasible one.
Solution order_search_tour(const Problem& problem, std::optional<double> bound_time_limit_s);

}  // namespace survplan
