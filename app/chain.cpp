#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <sstream>

#include "commands.hpp"
#include "survplan/baselines/sequencing.hpp"
#include "survplan/system/error.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/smooth_chain.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/formats/trajectory_csv.hpp"

namespace survplan::app {
namespace {

std::vector<std::size_t> parse_order(const std::string& text, std::size_t n) {
  std::vector<std::size_t> order;
  std::vector<bool> seen(n, false);
  std::stringstream in(text);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    const auto v = static_cast<std::size_t>(parse_unsigned(cell, "--order"));
    if (v >= n) throw InputError(fmt::format("--order: index {} is out of range 0..{}", v, n - 1));
    if (seen[v]) throw InputError(fmt::format("--order: index {} appears twice", v));
    seen[v] = true;
    order.push_back(v);
  }
  if (order.size() != n || order.front() != 0) {
    throw InputError(fmt::format("--order must list all {} indices, starting with the depot 0", n));
  }
  return order;
}

}  // namespace

Action add_chain(CLI::App& app) {
  struct Options {
    std::string instance, out, order, trajectory, limits;
    double scale = 1.0, dt = 0.01;
  };
  auto o = std::make_shared<Options>();
  app.add_option("INSTANCE", o->instance, "Instance file")->required();
  app.add_option("--out", o->out, "Write the solution file here (replaced if it exists)");
  app.add_option("--order", o->order, "Visiting order, comma-separated indices from 0 (default: 2-opt/Or-opt tour)");
  app.add_option("--scale", o->scale, "Tangent length as a multiple of a third of the chord")
      ->check(within(0.01, 3.0));
  app.add_option("--limits", o->limits, "Vehicle limits vh,ah,vv,av");
  app.add_option("--trajectory", o->trajectory, "Write the time-sampled trajectory CSV here (replaced if it exists)");
  app.add_option("--dt", o->dt, "Time step of the trajectory CSV [s]")->check(positive());
  return [o] {
    refuse_same_paths({{"INSTANCE", o->instance}}, {{"--out", o->out}, {"--trajectory", o->trajectory}});
    const auto start = std::clock();
    const Instance instance = read_instance(o->instance);
    const VehicleLimits limits = o->limits.empty() ? VehicleLimits{} : VehicleLimits::parse(o->limits);
    std::vector<Vec3> points;
    for (const auto& l : instance.locations) points.push_back(l.position);
    Solution s;
    s.solver = "catmull-rom";
    s.parameters_json = fmt::format("{{\"scale\": {}}}", o->scale);
    s.instance = o->instance;
    s.limits = limits;
    s.sequence = o->order.empty() ? local_search_tour(points) : parse_order(o->order, points.size());
    for (const auto i : s.sequence) s.waypoints.push_back(points[i]);
    s.path = catmull_rom_tour(s.waypoints, o->scale);
    VelocityProfiler profiler(limits);
    const Trajectory trajectory = profiler.trajectory(s.path);
    s.tte_s = trajectory.duration();
    s.length_m = s.path.length();
    s.cpu_time_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    if (!o->out.empty()) write_solution(s, o->out);
    if (!o->trajectory.empty()) write_trajectory_csv(trajectory.sample(o->dt), o->trajectory);
    // The same verdict as `survplan verify` on what was written (delta 0: the chain passes through the centres).
    const Problem problem{instance, 0.0, limits};
    const VerificationReport report = verify(problem, s, trajectory);
    fmt::print("{}: catmull-rom tour, TTE {:.3f} s, length {:.3f} m, {} curves, {}\n", o->instance, s.tte_s,
               s.length_m, s.path.size(), report.ok() ? "feasible" : "INFEASIBLE");
    if (!report.ok()) {
      fmt::print("reason: {} violations; first: {}\n", report.violations.size(), report.violations.front());
      return kInfeasible;
    }
    return kOk;
  };
}

}  // namespace survplan::app
