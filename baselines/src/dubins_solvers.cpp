#include "survplan/baselines/dubins_solvers.hpp"

#include <string>

#include "survplan/baselines/dubins_tour.hpp"

namespace survplan {

std::vector<ParameterSpec> AlternatingAlgorithm::parameters() const { return {rho_spec()}; }

Plan AlternatingAlgorithm::plan(const PlanContext& c) const {
  const DubinsGeometry g(c.params.real("rho"));
  const auto order = etsp_order(c.problem, c.deadline);
  Plan plan = dubins_plan(g, alternating_tour(order, shorten_in_neighbourhoods(c.problem, order, c.deadline)), 1);
  plan.timed_out = c.deadline.expired();
  return plan;
}

std::vector<ParameterSpec> LocalIterativeOptimization::parameters() const {
  using P = ParameterSpec;
  return {rho_spec(),
          P::real("heading_step", 0.5, 0.0, 3.2, "first step of a heading [rad]; doubles after a success, halves after a failure", true),
          P::real("position_step", 0.5, 0.0, 3.2, "first step of a waypoint's angle on its disk [rad], likewise adaptive", true),
          P::real("min_step", 1e-3, 0.0, 1.0, "a variable is done when its step falls below this (rad, or share of the radius)", true),
          P::integer("max_passes", 200, 0, 1000000, "the most passes over the waypoints"),
          P::integer("scan", kLioScan, 0, 4096,
                     "headings and disk angles tried evenly around the circle before the first pass's climbs (0: none)")};
}

// LIO (Vana, Faigl, IROS 2015) from the AA tour: local_optimise (dubins_tour.hpp).
Plan LocalIterativeOptimization::plan(const PlanContext& c) const {
  const Parameters& p = c.params;
  const DubinsGeometry g(p.real("rho"));
  const LocalSteps steps{p.real("heading_step"), p.real("position_step"), p.real("min_step"),
                         static_cast<int>(p.integer("max_passes")), static_cast<int>(p.integer("scan"))};
  int passes = 0;
  const DubinsTour best = lio_tour(c.problem, g, steps, c.deadline, &passes);
  Plan plan = dubins_plan(g, best, passes);
  plan.timed_out = c.deadline.expired();
  return plan;
}

}  // namespace survplan
