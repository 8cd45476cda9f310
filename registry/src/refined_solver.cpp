#include "survplan/registry/refined_solver.hpp"

#include <fmt/format.h>

#include "survplan/flight/refine.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {

std::vector<ParameterSpec> RefinedSolver::parameters() const {
  using P = ParameterSpec;
  return {P::choice("base", "som-bezier", {"som-bezier", "aa", "lio", "som-dubins", "stop-and-go"},
                    "the method whose tour is refined (with its default parameters and the trial's seed)"),
          P::real("step", 0.3, 0.01, 10.0, "duration of each constant-acceleration piece [s]"),
          P::real("tolerance", 1e-3, kMinRefineTolerance, kMaxRefineTolerance, "relative excess of the limits at which the cuts stop (then slowed by it)"),
          P::integer("rounds", 5, 1, 100, "re-timings of the visits"),
          P::boolean("exact", true, "then free each leg's duration (Ipopt): the fastest flight with these visits"),
          P::integer("split", 1, 1, kMaxRefineSplit, "the exact flight's pieces: each of the cut program's cut into this many")};
}

// The base method gets half of the time left; the refinement the rest.
Plan RefinedSolver::plan(const PlanContext& c) const {
  const auto base = make_solver(c.params.choice("base"));
  SolverOptions options;
  options.seed = c.seed;
  if (c.deadline.limited()) options.time_limit_s = std::max(c.deadline.remaining_s() * 0.5, 1e-3);
  if (base->name() == "som-bezier") options.params.emplace("runs", "1");  // its tour as an untimed solve gives it
  const SolverResult first = base->solve(c.problem, options);
  c.tte_evaluations += first.stats.tte_evaluations;
  Plan plan;
  if (first.solution.path.empty()) {
    // Under a time limit the solve flow says "no feasible tour within T s", as for every method.
    if (!c.deadline.limited()) plan.message = fmt::format("{} found no tour: {}", base->name(), first.stats.message);
    return plan;
  }
  RefineOptions refine_options{c.params.real("step"), c.params.real("tolerance"),
                               static_cast<int>(c.params.integer("rounds")), c.deadline, c.params.boolean("exact"),
                               static_cast<int>(c.params.integer("split"))};
  const RefineResult r = refine(c.problem, first.solution, refine_options);
  plan.sequence = r.solution.sequence;
  plan.waypoints = r.solution.waypoints;
  plan.path = r.solution.path;
  plan.iterations = r.linear_programs;
  plan.timed_out = c.deadline.expired();
  return plan;
}

}  // namespace survplan
