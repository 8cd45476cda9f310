#include <fmt/format.h>

#include <cmath>

#include "commands.hpp"
#include "survplan/model/energy.hpp"
#include "survplan/model/team.hpp"
#include "survplan/formats/team_file.hpp"
#include "survplan/model/team_verification.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/sweep/trial_runner.hpp"
#include "survplan/formats/trajectory_csv.hpp"

namespace survplan::app {

Action add_evaluate(CLI::App& app) {
  struct Options {
    std::string solution, out, trajectory;
    double dt = 0.01;
    int samples = 200;
  };
  auto o = std::make_shared<Options>();
  app.add_option("SOLUTION", o->solution, "Solution file (survplan-solution/1 JSON)")->required();
  app.add_option("--out", o->out,
                 "Write the evaluated solution here instead of back into SOLUTION (replaced if it exists)");
  app.add_option("--trajectory", o->trajectory, "Write the time-sampled trajectory CSV here (replaced if it exists)");
  app.add_option("--dt", o->dt, "Time step of the trajectory CSV [s]")->check(positive());
  app.add_option("--samples", o->samples, "Profile samples per segment")->check(whole_within(2, 1000000));
  return [o] {
    const std::string out = o->out.empty() ? o->solution : o->out;
    refuse_same_paths({{"SOLUTION", o->solution}}, {{"--trajectory", o->trajectory}});
    refuse_same_paths({}, {{"--out", out}, {"--trajectory", o->trajectory}});
    if (solution_format(o->solution) == kTeamSolutionFormat) {
      if (o->samples != 200) throw InputError("--samples: a team is evaluated with the common profile's 200");
      TeamSolution t = read_team_solution(o->solution);
      evaluate_team(t);
      write_team_solution(t, out);
      if (!o->trajectory.empty()) write_team_trajectory_csv(t, o->dt, o->trajectory);
      fmt::print("{}: mission time {:.3f} s, total {:.3f} s, length {:.3f} m, {} vehicles{}\n", o->solution, t.tte_s,
                 t.total_tte_s, t.length_m(), t.vehicles.size(),
                 out != o->solution ? fmt::format(" (written to {})", out) : "");
      return kOk;
    }
    Solution s = read_solution(o->solution);
    VelocityProfiler profiler(s.limits, {o->samples});
    const Trajectory trajectory = profiler.trajectory(s.path);
    s.tte_s = trajectory.duration();
    s.length_m = s.path.length();
    if (!std::isfinite(s.tte_s) || !std::isfinite(s.length_m))
      throw InputError(fmt::format("{}: the path's {} is not finite (TTE {} s, length {} m)", o->solution,
                                   std::isfinite(s.length_m) ? "travel time" : "length", s.tte_s, s.length_m));
    s.energy_wh = joules_to_wh(trajectory_energy_j(trajectory));
    write_solution(s, out);
    if (!o->trajectory.empty()) write_trajectory_csv(trajectory.sample(o->dt), o->trajectory);
    fmt::print("{}: TTE {:.3f} s, length {:.3f} m, {} segments, energy {:.3f} Wh{}\n", o->solution, s.tte_s,
               s.length_m, s.path.size(), *s.energy_wh, out != o->solution ? fmt::format(" (written to {})", out) : "");
    return kOk;
  };
}

}  // namespace survplan::app
