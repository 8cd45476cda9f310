#include <fmt/format.h>

#include <chrono>


#include "commands.hpp"
#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/bounds/order_time_bound.hpp"
#include "survplan/bounds/problem_bounds.hpp"
#include "survplan/core/error.hpp"
#include "survplan/core/instance.hpp"
#include "survplan/core/solution.hpp"
#include "survplan/core/velocity_profile.hpp"
#include "survplan/core/verification.hpp"

namespace survplan::app {

namespace {

void print_cetsp(const char* what, const CetspResult& r) {
  fmt::print("{}: lower bound {:.6f} m, best tour {:.6f} m, gap {:.4f} %, {} ({}), {} nodes, {} locations implied "
             "by others\n",
             what, r.lower_bound, r.upper_bound, 100.0 * r.relative_gap(), r.proven ? "proven" : "not proven",
             r.exact_tsp ? "exact Euclidean TSP" : r.stopped_by, r.nodes, r.implied);
}

// The flight-time bound of a solution's order, its TTE as the known flight time.
int order_bound(const Problem& problem, const std::string& file, std::optional<double> time_limit, double gap) {
  const Solution s = read_solution(file);
  const double tte = VelocityProfiler(problem.limits).travel_time(s.path);
  OrderTimeBoundOptions options;
  options.upper_s = tte;
  options.gap = std::max(gap, 1e-4);
  options.deadline = time_limit ? Deadline::after(*time_limit) : Deadline::after(60.0);
  const auto start = std::chrono::steady_clock::now();
  const OrderTimeBound b = order_time_bound(problem, s.sequence, options);
  fmt::print("flight-time lower bound of {}'s order: {:.6f} s (its TTE {:.6f} s, gap {:.2f} %), {} rounds, {} LPs, "
             "{}, {:.3f} s\n",
             file, b.lower_s, tte, 100.0 * (tte - b.lower_s) / tte, b.rounds, b.nodes,
             b.converged ? "converged" : "stopped",
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return kOk;
}

}  // namespace

Action add_bound(CLI::App& app) {
  struct Options {
    std::string instance, out, limits, order;
    double delta = 0.0, gap = 1e-6;
    std::optional<double> time_limit;
  };
  auto o = std::make_shared<Options>();
  app.add_option("INSTANCE", o->instance, "Instance file")->required();
  app.add_option("--delta", o->delta, "Sensing distance [m]")->check(non_negative());
  app.add_option("--limits", o->limits, "Vehicle limits vh,ah,vv,av (default 5,2,1,1) for the TTE bound");
  app.add_option("--gap", o->gap, "Stop once the relative gap is at most this (default 1e-6)")
      ->check(within(0.0, 0.999));
  app.add_option("--time-limit", o->time_limit,
                 "Wall-clock budget [s]; then the bound proven so far (both searches of a 3D instance share it)")
      ->check(positive());
  app.add_option("--order", o->order,
                 "A solution file: the certified flight-time bound of its visiting order instead (docs/bounds.md)");
  app.add_option("--out", o->out, "Write the best tour as a solution here, flown stop-and-go (replaced if it exists)");
  return [o] {
    refuse_same_paths({{"INSTANCE", o->instance}}, {{"--out", o->out}});
    Problem problem{read_instance(o->instance), o->delta,
                    o->limits.empty() ? VehicleLimits{} : VehicleLimits::parse(o->limits)};
    problem.validate();
    if (!o->order.empty()) return order_bound(problem, o->order, o->time_limit, o->gap);
    const ProblemBounds b = problem_bounds(problem, o->time_limit, o->gap);
    print_cetsp(b.planar ? "close-enough TSP" : "close-enough TSP in 3D", b.tour);
    if (b.horizontal) print_cetsp("horizontal projection", *b.horizontal);
    fmt::print("TTE lower bound {:.6f} s (horizontal {:.6f} s, vertical {:.6f} s; limits {},{},{},{}), {:.3f} s\n",
               b.tte.tte_s, b.tte.horizontal_s, b.tte.vertical_s, problem.limits.v_horiz, problem.limits.a_horiz,
               problem.limits.v_vert, problem.limits.a_vert, b.seconds);
    const CetspResult& tour = b.tour;
    if (!o->out.empty()) {
      const Plan plan = polygon_plan(problem, NeighbourhoodPolygon{tour.order, tour.points, tour.upper_bound});
      if (plan.path.empty()) throw InputError("--out: the best tour stays at the depot, there is no path to write");
      Solution s;
      s.solver = "bound";
      s.instance = o->instance;
      s.limits = problem.limits;
      s.delta = problem.delta;
      s.sequence = plan.sequence, s.waypoints = plan.waypoints, s.path = plan.path;
      s.tte_s = VelocityProfiler(problem.limits).travel_time(s.path);
      s.length_m = s.path.length();
      const VerificationReport report = verify(problem, s);
      write_solution(s, o->out);
      fmt::print("best tour flown stop-and-go: TTE {:.3f} s, length {:.3f} m, {} -> {}\n", s.tte_s, s.length_m,
                 report.ok() ? "feasible" : "INFEASIBLE: " + report.violations.front(), o->out);
      if (!report.ok()) return kInfeasible;
    }
    return kOk;
  };
}

}  // namespace survplan::app
