#include <fmt/format.h>

#include <chrono>

#include "commands.hpp"
#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/bounds/flight_time_bound.hpp"
#include "survplan/bounds/order_time_bound.hpp"
#include "survplan/bounds/problem_bounds.hpp"
#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/order_search.hpp"

namespace survplan::app {

namespace {

void print_cetsp(const char* what, const CetspResult& r) {
  fmt::print("{}: lower bound {:.6f} m, best tour {:.6f} m, gap {:.4f} %, {} ({}), {} nodes, {} locations implied "
             "by others\n",
             what, r.lower_bound, r.upper_bound, 100.0 * r.relative_gap(), r.proven ? "proven" : "not proven",
             r.exact_tsp ? "exact Euclidean TSP" : r.stopped_by, r.nodes, r.implied);
}

// Throws InputError unless the path passes the waypoints in the sequence's order: each on a segment at or after the
// previous one's (and after it on a shared segment).
void check_flies_its_sequence(const Solution& s, const std::string& file) {
  std::size_t segment = 0;
  double u = 0.0;
  for (std::size_t k = 0; k < s.waypoints.size(); ++k) {
    bool found = false;
    for (std::size_t j = segment; j < s.path.size() && !found; ++j) {
      const ClosestPoint c = closest_point(s.path.segments[j], s.waypoints[k]);
      if (c.distance <= 1e-6 && (j > segment || c.tau >= u - 1e-9)) segment = j, u = c.tau, found = true;
    }
    if (!found)
      throw InputError(fmt::format("--order {}: its path does not pass waypoint {} after waypoint {}: the path does not "
                                   "fly its sequence",
                                   file, k, k == 0 ? 0 : k - 1));
  }
}

// The flight-time bound of a solution's order, its TTE as the known flight time. The solution is checked, not
// trusted (issue #35, finding 8): a feasible tour of this problem, its sequence every location once, its path
// flying that sequence; else exit 2 with the reason.
int order_bound(const Problem& problem, const std::string& file, std::optional<double> time_limit, double gap,
                std::optional<int> samples, std::optional<int> rounds) {
  const auto begun = std::chrono::steady_clock::now();  // the limit counts the solution's reading and verification
  Solution s = read_solution(file);
  s.limits = problem.limits;
  if (s.sequence.empty()) throw InputError(fmt::format("--order {}: the solution has no sequence to bound", file));
  const Trajectory flown = VelocityProfiler(problem.limits).trajectory(s.path);  // its TTE and its verification
  s.tte_s = flown.duration();
  const VerificationReport report = verify(problem, s, flown);
  if (!report.ok())
    throw InputError(fmt::format("--order {}: not a feasible tour of this instance ({} violation(s), the first: {})",
                                 file, report.violations.size(), report.violations.front()));
  if (s.waypoints.size() != s.sequence.size())
    throw InputError(fmt::format("--order {}: {} waypoints for a sequence of {}", file, s.waypoints.size(),
                                 s.sequence.size()));
  check_flies_its_sequence(s, file);
  const double tte = s.tte_s;
  OrderTimeBoundOptions options;
  options.upper_s = tte;
  options.gap = std::max(gap, 1e-4);
  if (samples) options.samples = *samples;
  if (rounds) options.max_rounds = *rounds;
  options.deadline = Deadline::after(begun, time_limit.value_or(60.0));
  // The command's promise (docs/reliability.md, "Time limits"): nothing solved past the limit and a quarter of its
  // grace (one leg's certification may still be running then).
  if (time_limit) options.hard_deadline = Deadline::after(begun, *time_limit + 0.25 * time_limit_grace_s(*time_limit));
  const auto start = std::chrono::steady_clock::now();
  const OrderTimeBound b = order_time_bound(problem, s.sequence, options);
  fmt::print("flight-time lower bound of {}'s order: {:.6f} s (its TTE {:.6f} s, gap {:.2f} %), {} rounds, {} LPs, "
             "{}, {:.3f} s\n",
             file, b.lower_s, tte, 100.0 * (tte - b.lower_s) / tte, b.rounds, b.lps,
             b.converged ? "converged" : "stopped",
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (!b.cut_short.empty()) fmt::print("the relaxation was cut short: {}\n", b.cut_short);
  return kOk;
}

struct FlightTimeRequest {
  std::string tour, history;
  int samples = 2;
  double node_seconds = 1.0;
  std::optional<double> gap;  // --gap, where given: the flight-time search stops (proven) at it too
};

// The best tour of the length bound's search flown stop-and-go: a feasible tour found at once.
Solution stop_and_go_tour(const Problem& problem, const CetspResult& tour) {
  const Plan plan = polygon_plan(problem, NeighbourhoodPolygon{tour.order, tour.points, tour.upper_bound});
  Solution s;
  s.solver = "bound";
  s.limits = problem.limits;
  s.delta = problem.delta;
  s.sequence = plan.sequence, s.waypoints = plan.waypoints, s.path = plan.path;
  s.tte_s = VelocityProfiler(problem.limits).travel_time(s.path);
  s.length_m = s.path.length();
  return s;
}

// The fastest verified tour the flight-time search prunes with: the given solution, or order-search's (seed 1) in
// a fifth of the time (300 s without --time-limit: the search's own default, issue #35, finding 8), or where that
// finds none in its share, the length bound's best tour flown stop-and-go. Throws InputError when the given one is
// not a feasible tour of this problem.
Solution known_tour(const Problem& problem, const std::string& file, std::optional<double> time_limit,
                    const CetspResult& length_tour) {
  if (file.empty()) {
    try {
      return order_search_tour(problem, time_limit.value_or(300.0));
    } catch (const InputError&) {
      Solution s = stop_and_go_tour(problem, length_tour);
      if (s.path.empty() || !verify(problem, s).ok())
        throw InputError("--flight-time: no feasible tour to prune with, not even the length bound's flown stop-and-go");
      return s;
    }
  }
  Solution s = read_solution(file);
  s.tte_s = VelocityProfiler(problem.limits).travel_time(s.path);
  const VerificationReport report = verify(problem, s);
  if (!report.ok())
    throw InputError(fmt::format("--tour {}: not a feasible tour of this problem: {}", file, report.violations.front()));
  return s;
}

// The flight-time bound over all orders (docs/bounds.md section 8), a progress line on stderr every 10 s.
int flight_time(const Problem& problem, const ProblemBounds& bounds, const FlightTimeRequest& request,
                std::optional<double> time_limit, const std::chrono::steady_clock::time_point start,
                const std::string& out) {
  const Solution best = known_tour(problem, request.tour, time_limit, bounds.tour);
  fmt::print("fastest verified tour: {} {:.6f} s ({})\n", best.solver, best.tte_s,
             !request.tour.empty() ? request.tour : best.solver == "bound" ? "the length bound's tour, stop-and-go"
                                                                            : "order-search, seed 1");
  FlightTimeBoundOptions options;
  options.upper_s = best.tte_s;
  options.floor_s = bounds.tte.tte_s;
  options.samples = request.samples;
  options.node_seconds = request.node_seconds;
  if (request.gap) options.gap = *request.gap;
  const double budget = time_limit.value_or(300.0);
  options.deadline = Deadline::after(start, budget);
  double next_line = 10.0;
  options.progress = [&](const FlightTimeProgress& p) {
    if (p.elapsed_s < next_line) return;
    next_line += 10.0;
    fmt::print(stderr, "flight-time bound: {:.3f} s after {} nodes ({} open), fastest tour {:.3f} s, {:.0f} s\n",
               p.lower_s, p.nodes, p.open, p.upper_s, p.elapsed_s);
  };
  const FlightTimeBoundResult r = flight_time_bound(problem, options);
  fmt::print("flight-time lower bound {:.6f} s (fastest tour {:.6f} s, gap {:.2f} %; length-only bound {:.6f} s), "
             "{} nodes by flight time, {} by length, {} open, deepest {} of {} locations, {}, {:.3f} s\n",
             r.lower_s, r.upper_s, 100.0 * (r.upper_s - r.lower_s) / r.upper_s, bounds.tte.tte_s, r.nodes, r.children,
             r.open, r.depth, problem.instance.size() - 1 - r.implied, r.proven ? "proven" : r.stopped_by,
             r.history.empty() ? 0.0 : r.history.back().elapsed_s);
  if (!request.history.empty()) {
    std::string text = "elapsed_s,lower_s,upper_s,nodes,open\n";
    for (const FlightTimeProgress& p : r.history)
      text += fmt::format("{:.3f},{:.6f},{:.6f},{},{}\n", p.elapsed_s, p.lower_s, p.upper_s, p.nodes, p.open);
    write_file_atomically(request.history, text);  // as every file the program writes whole
  }
  if (!out.empty()) {
    write_solution(best, out);
    fmt::print("fastest verified tour -> {}\n", out);
  }
  return kOk;
}

}  // namespace

Action add_bound(CLI::App& app) {
  struct Options {
    std::string instance, out, limits, order;
    double delta = 0.0, gap = 1e-6;
    std::optional<double> time_limit;
    bool flight_time = false;
    int rounds = 400;
    FlightTimeRequest request;
  };
  auto o = std::make_shared<Options>();
  app.add_option("INSTANCE", o->instance, "Instance file")->required();
  app.add_option("--delta", o->delta, "Sensing distance [m]")->check(non_negative());
  app.add_option("--limits", o->limits, "Vehicle limits vh,ah,vv,av (default 5,2,1,1) for the TTE bound");
  CLI::Option* gap = app.add_option("--gap", o->gap,
                                     "Stop once the relative gap is at most this (default 1e-6; with --flight-time "
                                     "also that search's, whose own default is 1e-3: within it the tour is proven)")
                          ->check(within(0.0, 0.999));
  app.add_option("--time-limit", o->time_limit,
                 "Wall-clock budget [s]; then the bound proven so far (both searches of a 3D instance share it)")
      ->check(positive());
  app.add_option("--order", o->order,
                 "A solution file: the certified flight-time bound of its visiting order instead (docs/bounds.md)");
  app.add_option("--out", o->out,
                 "Write the best tour as a solution here, flown stop-and-go (with --flight-time the fastest verified "
                 "tour; replaced if it exists)");
  app.add_flag("--flight-time", o->flight_time,
               "Also the certified flight-time bound over all orders (docs/bounds.md section 8), anytime under "
               "--time-limit (default 300 s)");
  app.add_option("--tour", o->request.tour,
                 "With --flight-time: a solution whose verified TTE prunes the search (default: order-search's tour "
                 "in a fifth of the time limit)");
  CLI::Option* samples =
      app.add_option("--samples", o->request.samples, "With --flight-time (default 2) or --order (default 8): steps per leg of each order's bound")
          ->check(whole_within(1, 64));
  CLI::Option* node_time = app.add_option("--node-time", o->request.node_seconds,
                                          "With --flight-time: seconds for each partial order's bound at the most "
                                          "(default 1)")
                               ->check(positive());
  CLI::Option* rounds = app.add_option("--rounds", o->rounds,
                                       "With --order: column-generation rounds at the most (default 400)")
                            ->check(whole_within(1, 100000));
  app.add_option("--history", o->request.history,
                 "With --flight-time: write how the bound rose (CSV elapsed_s,lower_s,upper_s,nodes,open) here");
  return [o, samples, node_time, rounds, gap] {
    if (gap->count() > 0) o->request.gap = o->gap;
    const auto start = std::chrono::steady_clock::now();
    refuse_same_paths({{"INSTANCE", o->instance}, {"--tour", o->request.tour}},
                      {{"--out", o->out}, {"--history", o->request.history}});
    if (!o->flight_time && (!o->request.tour.empty() || !o->request.history.empty() || node_time->count() > 0))
      throw InputError("--tour, --history and --node-time belong to --flight-time");
    if (!o->flight_time && o->order.empty() && samples->count() > 0)
      throw InputError("--samples belongs to --flight-time or --order");
    if (o->order.empty() && rounds->count() > 0) throw InputError("--rounds belongs to --order");
    if (!o->order.empty() && (o->flight_time || !o->out.empty()))
      throw InputError("--order bounds one solution's order: --flight-time and --out do not apply to it");
    Problem problem{read_instance(o->instance), o->delta,
                    o->limits.empty() ? VehicleLimits{} : VehicleLimits::parse(o->limits)};
    problem.validate();
    if (!o->order.empty())
      return order_bound(problem, o->order, o->time_limit, o->gap,
                         samples->count() > 0 ? std::optional<int>(o->request.samples) : std::nullopt,
                         rounds->count() > 0 ? std::optional<int>(o->rounds) : std::nullopt);
    // With --flight-time the length bound gets half the time limit at most: the rest is the flight-time search's.
    const std::optional<double> length_time =
        o->time_limit && o->flight_time ? std::optional<double>(0.5 * *o->time_limit) : o->time_limit;
    const ProblemBounds b = problem_bounds(problem, length_time, o->gap);
    print_cetsp(b.planar ? "close-enough TSP" : "close-enough TSP in 3D", b.tour);
    if (b.horizontal) print_cetsp("horizontal projection", *b.horizontal);
    fmt::print("TTE lower bound {:.6f} s (horizontal {:.6f} s, vertical {:.6f} s; limits {},{},{},{}), {:.3f} s\n",
               b.tte.tte_s, b.tte.horizontal_s, b.tte.vertical_s, problem.limits.v_horiz, problem.limits.a_horiz,
               problem.limits.v_vert, problem.limits.a_vert, b.seconds);
    if (o->flight_time) {
      std::optional<double> left;
      if (o->time_limit) left = std::max(1e-3, *o->time_limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      return flight_time(problem, b, o->request, left, std::chrono::steady_clock::now(), o->out);
    }
    const CetspResult& tour = b.tour;
    if (!o->out.empty()) {
      Solution s = stop_and_go_tour(problem, tour);
      if (s.path.empty()) throw InputError("--out: the best tour stays at the depot, there is no path to write");
      s.instance = o->instance;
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
