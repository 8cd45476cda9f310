// refine's exact flight against its own finer transcription and against the certified bounds, on one small
// instance (issue #37). Three modes, each writing CSV rows to stdout:
//   orders INSTANCE DELTA LIMITS: every visiting order (a tour and its reverse fly in the same time, so one of them)
//     sketched, then refined three ways: equal pieces (the cut program alone), exact (each leg's duration freed)
//     and fine (exact with every piece cut in four); one row per order.
//   bound INSTANCE DELTA LIMITS FASTEST SECONDS: the bound over all orders (flight_time_bound, FASTEST the fastest
//     verified flight as its known tour) for SECONDS; one row.
//   order-bound INSTANCE DELTA LIMITS ORDER SECONDS: ORDER (rows joined by '-') flown exactly and bounded alone
//     (order_time_bound) at 8 and 16 steps per leg, SECONDS each; one row per count.
//   estimates INSTANCE DELTA LIMITS: every order's screening estimates as order-search has them: its sketch timed
//     by the common profile, the coarse refine (pieces of 0.9 s, 2 rounds, 1 % excess) and the point-mass estimate
//     through the sketch's visit points, each with its CPU; one row per order (issue #37 part 2).
// Run by bench/exact_flight.sh; docs/bounds.md, section 5, has the tables.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <numeric>
#include <string>

#include <fmt/format.h>

#include "survplan/baselines/flight_sketch.hpp"
#include "survplan/bounds/flight_time_bound.hpp"
#include "survplan/bounds/order_time_bound.hpp"
#include "survplan/flight/point_mass.hpp"
#include "survplan/flight/refine.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/system/error.hpp"

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Flown {
  double tte_s = 0.0, cpu_s = 0.0;
  bool verified = false;
};

Flown fly(const survplan::Problem& problem, const survplan::Solution& sketch, survplan::RefineOptions options,
          survplan::Solution* flown = nullptr) {
  const double start = cpu_seconds();
  const survplan::RefineResult r = survplan::refine(problem, sketch, options);
  Flown f{r.solution.tte_s, cpu_seconds() - start, false};
  f.verified = r.improved && survplan::verify(problem, r.solution).ok();
  if (!r.improved) std::fprintf(stderr, "order kept as sketched: %s\n", r.message.c_str());
  if (flown) *flown = r.solution;
  return f;
}

int order_bound(const survplan::Problem& problem, const std::string& name, char** argv) {
  using namespace survplan;
  // ORDER: every row of the instance once, the depot first, joined by '-'.
  std::vector<std::size_t> order;
  std::vector<bool> seen(problem.instance.size(), false);
  for (const char* c = argv[4]; *c;) {
    char* end = nullptr;
    const unsigned long long row = std::strtoull(c, &end, 10);
    if (end == c || (*end && *end != '-') || row >= seen.size() || seen[row])
      throw InputError(fmt::format("the order '{}' must name each of the instance's rows 0..{} once, joined by '-'",
                                   argv[4], seen.size() - 1));
    seen[row] = true, order.push_back(row);
    c = *end ? end + 1 : end;
  }
  if (order.size() != seen.size() || order.front() != 0)
    throw InputError(fmt::format("the order '{}' must name each of the instance's rows 0..{} once, the depot (0) first",
                                 argv[4], seen.size() - 1));
  const auto s = survplan::sketch_solution(problem, order, "sketch");
  if (!s) throw InputError("the order's sketch is no tour");
  Solution flown;
  const Flown x = fly(problem, *s, {}, &flown);
  if (!x.verified) throw InputError("the order's exact flight does not verify");
  for (const int samples : {8, 16}) {
    OrderTimeBoundOptions o;
    o.upper_s = x.tte_s;
    o.gap = 1e-4;
    o.samples = samples;
    o.deadline = Deadline::after(std::atof(argv[5]));
    const double start = cpu_seconds();
    const OrderTimeBound b = order_time_bound(problem, flown.sequence, o);
    std::printf("%s,%s,\"%s\",%s,%.6f,%d,%.6f,%.4f,%d,%.2f\n", name.c_str(), argv[2], argv[3], argv[4], x.tte_s,
                samples, b.lower_s, 100.0 * (1.0 - b.lower_s / x.tte_s), b.converged, cpu_seconds() - start);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

// Calls visit(order, its sketch, the order's rows joined by '-') for every visiting order, the depot first, one of
// each tour and its reverse (they fly in the same time), whose sketch is a tour; with ORDERS in the environment
// (orders joined by ','), only those.
template <class Visit>
void each_order(const survplan::Problem& problem, Visit&& visit) {
  const char* only = std::getenv("ORDERS");
  std::string listed(",");
  if (only) listed.append(only).push_back(',');
  std::vector<std::size_t> rest(problem.instance.size() - 1);
  std::iota(rest.begin(), rest.end(), 1);
  do {
    if (rest.size() > 1 && rest.front() > rest.back()) continue;  // its reverse is visited
    std::vector<std::size_t> order{0};
    order.insert(order.end(), rest.begin(), rest.end());
    std::string text;
    for (const std::size_t i : order) {
      if (!text.empty()) text.push_back('-');
      text.append(std::to_string(i));
    }
    std::string key(",");
    key.append(text).push_back(',');
    if (only && listed.find(key) == std::string::npos) continue;  // not listed: not sketched either
    const auto s = survplan::sketch_solution(problem, order, "sketch");
    if (!s) continue;
    visit(*s, text);
  } while (std::next_permutation(rest.begin(), rest.end()));
}

int orders(const survplan::Problem& problem, const std::string& name, char** argv) {
  using namespace survplan;
  RefineOptions equal, exact, fine;
  equal.exact = false;
  fine.split = 4;
  each_order(problem, [&](const Solution& s, const std::string& text) {
    const Flown e = fly(problem, s, equal), x = fly(problem, s, exact), f = fly(problem, s, fine);
    std::printf("%s,%s,\"%s\",%s,%.6f,%.6f,%.6f,%.4f,%.4f,%.4f,%d,%d,%d\n", name.c_str(), argv[1], argv[2],
                text.c_str(), e.tte_s, x.tte_s, f.tte_s, e.cpu_s, x.cpu_s, f.cpu_s, e.verified, x.verified,
                f.verified);
    std::fflush(stdout);
  });
  return 0;
}

int estimates(const survplan::Problem& problem, const std::string& name, char** argv) {
  using namespace survplan;
  const RefineOptions coarse{0.9, 1e-2, 2, {}, false};
  each_order(problem, [&](const Solution& s, const std::string& text) {
    Solution timed = s;  // timed as order-search times it: where the coarse flight finds nothing, it keeps that
    timed.tte_s = VelocityProfiler(problem.limits).travel_time(timed.path);
    double start = cpu_seconds();
    const double refined = refine(problem, timed, coarse).solution.tte_s;
    const double cpu_refined = cpu_seconds() - start;
    start = cpu_seconds();
    const double point_mass = point_mass_flight(timed.waypoints, problem.limits).duration_s;
    const double cpu_point_mass = cpu_seconds() - start;
    std::printf("%s,%s,\"%s\",%s,%.6f,%.6f,%.6f,%.6f,%.6f\n", name.c_str(), argv[1], argv[2], text.c_str(),
                timed.tte_s, refined, point_mass, cpu_refined, cpu_point_mass);
    std::fflush(stdout);
  });
  return 0;
}

int all_orders_bound(const survplan::Problem& problem, const std::string& name, char** argv) {
  using namespace survplan;
  FlightTimeBoundOptions o;
  o.upper_s = std::atof(argv[3]);
  o.deadline = Deadline::after(std::atof(argv[4]));
  const double start = cpu_seconds();
  const FlightTimeBoundResult b = flight_time_bound(problem, o);
  std::printf("%s,%s,\"%s\",%zu,%.6f,%.6f,%.4f,%s,%.2f\n", name.c_str(), argv[1], argv[2],
              problem.instance.size() - 1, o.upper_s, b.lower_s, 100.0 * (1.0 - b.lower_s / o.upper_s),
              b.stopped_by.c_str(), cpu_seconds() - start);
  return 0;
}

int main(int argc, char** argv) {
  using namespace survplan;
  const std::string mode = argc > 1 ? argv[1] : "";
  if (!(((mode == "orders" || mode == "estimates") && argc == 5) || (mode == "bound" && argc == 7) || (mode == "order-bound" && argc == 7))) {
    std::fprintf(stderr, "usage: survplan_bench_exact_flight orders|estimates INSTANCE DELTA LIMITS\n"
                         "       survplan_bench_exact_flight bound INSTANCE DELTA LIMITS FASTEST SECONDS\n"
                         "       survplan_bench_exact_flight order-bound INSTANCE DELTA LIMITS ORDER SECONDS\n");
    return 2;
  }
  try {
    const Problem problem{read_instance(argv[2]), std::atof(argv[3]), VehicleLimits::parse(argv[4])};
    problem.validate();
    const std::string name = std::filesystem::path(argv[2]).stem().string();
    if (mode == "orders") return orders(problem, name, argv + 2);
    if (mode == "estimates") return estimates(problem, name, argv + 2);
    if (mode == "bound") return all_orders_bound(problem, name, argv + 2);
    return order_bound(problem, name, argv + 1);
  } catch (const InputError& e) {
    std::fprintf(stderr, "survplan_bench_exact_flight: %s\n", e.what());
    return 2;
  }
}
