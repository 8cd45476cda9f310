#include <fmt/format.h>

#include "commands.hpp"
#include "survplan/core/solution.hpp"
#include "survplan/core/velocity_profile.hpp"

namespace survplan::app {

Action add_evaluate(CLI::App& app) {
  struct Options {
    std::string solution, trajectory;
    double dt = 0.01;
    int samples = 200;
  };
  auto o = std::make_shared<Options>();
  app.add_option("SOLUTION", o->solution, "Solution file (survplan-solution/1 JSON)")->required();
  app.add_option("--trajectory", o->trajectory, "Write the time-sampled trajectory CSV here");
  app.add_option("--dt", o->dt, "Time step of the trajectory CSV [s]")->check(CLI::PositiveNumber);
  app.add_option("--samples", o->samples, "Profile samples per segment")->check(CLI::Range(2, 1000000));
  return [o] {
    Solution s = read_solution(o->solution);
    VelocityProfiler profiler(s.limits, {o->samples});
    const Trajectory trajectory = profiler.trajectory(s.path);
    s.tte_s = trajectory.duration();
    s.length_m = s.path.length();
    write_solution(s, o->solution);
    if (!o->trajectory.empty()) write_trajectory_csv(trajectory.sample(o->dt), o->trajectory);
    fmt::print("{}: TTE {:.3f} s, length {:.3f} m, {} segments\n", o->solution, s.tte_s, s.length_m, s.path.size());
    return kOk;
  };
}

}  // namespace survplan::app
