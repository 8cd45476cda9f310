// Solution quality and time of a solver over seeds: mean, best and worst TTE, median CPU time, feasibility.
// Run: build/release/bench/survplan_bench_solver INSTANCE [--solver NAME] [--deltas 0,1,2.5,5] [--seeds 20]
//      [--time-limit S] [--param key=value ...]
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "survplan/core/error.hpp"
#include "survplan/core/instance.hpp"
#include "survplan/solvers/solver.hpp"

int main(int argc, char** argv) {
  using namespace survplan;
  CLI::App app{"Solver quality and time over seeds"};
  std::string instance, solver_name = "som-bezier";
  std::vector<double> deltas{0.0, 1.0, 2.5, 5.0};
  int seeds = 20;
  std::vector<std::string> params;
  std::optional<double> time_limit;
  app.add_option("INSTANCE", instance)->required();
  app.add_option("--time-limit", time_limit, "time limit per run [s]");
  app.add_option("--solver", solver_name);
  app.add_option("--deltas", deltas)->delimiter(',');
  app.add_option("--seeds", seeds)->check(CLI::Range(1, 10000));
  app.add_option("--param", params);
  CLI11_PARSE(app, argc, argv);
  try {
    const Instance inst = read_instance(instance);
    SolverOptions options;
    for (const auto& p : params) parse_parameter(p, options.params);
    options.time_limit_s = time_limit;
    fmt::print("{:<12} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>10} {:>10} {:>8}\n", "instance", "delta", "runs",
               "mean_tte", "best_tte", "worst_tte", "mean_len", "best_len", "median_cpu", "max_cpu", "feasible");
    for (const double delta : deltas) {
      const Problem problem{inst, delta, {}};
      std::vector<double> tte, cpu, len;
      int feasible = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        auto solver = make_solver(solver_name);
        if (!solver) throw InputError("unknown solver " + solver_name);
        options.seed = static_cast<std::uint64_t>(seed);
        const SolverResult r = solver->solve(problem, options);
        tte.push_back(r.solution.tte_s);
        len.push_back(r.solution.length_m);
        cpu.push_back(r.stats.cpu_s);
        feasible += r.stats.feasible ? 1 : 0;
      }
      std::vector<double> sorted = cpu;
      std::sort(sorted.begin(), sorted.end());
      const double median = sorted.size() % 2 ? sorted[sorted.size() / 2]
                                              : 0.5 * (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]);
      auto mean = [](const std::vector<double>& v) {
        return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
      };
      fmt::print("{:<12} {:>6.2f} {:>6} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>10.3f} {:>10.3f} {:>5}/{}\n",
                 inst.name, delta, seeds, mean(tte), *std::min_element(tte.begin(), tte.end()),
                 *std::max_element(tte.begin(), tte.end()), mean(len), *std::min_element(len.begin(), len.end()),
                 median, sorted.back(), feasible, seeds);
      std::fflush(stdout);
    }
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  return 0;
}
