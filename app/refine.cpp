#include <fmt/format.h>

#include "commands.hpp"
#include "survplan/flight/refine.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/solvers/solver.hpp"

namespace survplan::app {

Action add_refine(CLI::App& app) {
  struct Options {
    std::string solution, out, instance;
    std::optional<double> delta, time_limit;
    double step = 0.3;
    double tolerance = 1e-3;
    int rounds = 5;
    bool equal_pieces = false;
    int split = 1;
  };
  auto o = std::make_shared<Options>();
  app.add_option("SOLUTION", o->solution, "Solution file whose visiting order is kept")->required();
  app.add_option("--out", o->out, "Write the refined solution here (replaced if it exists)")->required();
  app.add_option("--instance", o->instance,
                 "Instance file (default: the solution's, as written in it or relative to the solution's folder)");
  app.add_option("--delta", o->delta, "Sensing distance [m] (default: the solution's)")->check(non_negative());
  app.add_option("--step", o->step, "Duration of each constant-acceleration piece [s] (default 0.3)")
      ->check(within(0.01, 10.0));
  app.add_option("--tolerance", o->tolerance,
                 "Relative excess of the limits at which the cuts stop; the flight is then slowed by it (default 0.001)")
      ->check(within(kMinRefineTolerance, kMaxRefineTolerance));
  app.add_option("--rounds", o->rounds, "Re-timings of the visits (default 5)")->check(whole_within(1, 100));
  app.add_option("--time-limit", o->time_limit, "Wall-clock budget [s]")->check(positive());
  app.add_flag("--equal-pieces", o->equal_pieces,
               "Keep one duration for every piece (the cut program's flight) instead of freeing each leg's (Ipopt)");
  app.add_option("--split", o->split,
                 "Cut each piece into this many before freeing the legs' durations: a finer exact flight (default 1)")
      ->check(whole_within(1, kMaxRefineSplit));
  return [o] {
    const Solution s = read_solution(o->solution);
    const std::string instance = solution_instance(o->instance, o->solution, s.instance);
    // The instance it reads, named or not, is an input too (issue #35, finding 4).
    refuse_same_paths({{"SOLUTION", o->solution}, {"instance", instance}}, {{"--out", o->out}});
    const Problem problem{read_instance(instance), o->delta.value_or(s.delta), s.limits};
    RefineOptions options{o->step, o->tolerance, o->rounds, {}, !o->equal_pieces, o->split};
    if (o->time_limit) options.deadline = Deadline::after(*o->time_limit);
    const double cpu = thread_cpu_seconds();
    const RefineResult r = refine(problem, s, options);
    write_solution(r.solution, o->out);
    fmt::print("refine {}: TTE {:.3f} s -> {:.3f} s ({:+.2f} %), length {:.3f} m, {} simplex runs, {} Ipopt iterations, "
               "{:.3f} s CPU{}\n",
               o->solution, r.input_tte_s, r.solution.tte_s,
               r.input_tte_s > 0.0 ? 100.0 * (r.solution.tte_s / r.input_tte_s - 1.0) : 0.0,
               r.solution.length_m, r.linear_programs, r.exact_iterations, thread_cpu_seconds() - cpu,
               r.improved ? "" : "; kept the input: " + r.message);
    return kOk;
  };
}

}  // namespace survplan::app
