// survplan: surveillance planning for multi-rotor UAVs. Exit codes: 0 ok, 1 infeasible, 2 bad input.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <new>

#include "commands.hpp"
#include "survplan/system/child_process.hpp"
#include "survplan/system/error.hpp"

int main(int argc, char** argv) {
  using namespace survplan::app;
  survplan::install_termination_handlers();  // an external program's group goes with a signal that ends us
  CLI::App app{"survplan: fast, flyable surveillance tours for multi-rotor UAVs"};
  app.set_version_flag("--version", SURVPLAN_VERSION);
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, Action>> actions;
  auto add = [&](const char* name, const char* help, Action (*registrar)(CLI::App&)) {
    CLI::App* sub = app.add_subcommand(name, help);
    actions.emplace_back(sub, registrar(*sub));
  };
  add("solve", "Plan a tour with a solver and write its solution", add_solve);
  add("evaluate", "Recompute TTE and length of a solution's path and write them back", add_evaluate);
  add("export", "Write a solution's trajectory and sampled path beside it (replaced if they exist), as the sweep does",
      add_export);
  add("verify", "Check a solution (and optionally its trajectory CSV) against an instance", add_verify);
  add("bound", "Certified lower bounds of the tour length and the TTE: the close-enough TSP by branch-and-bound",
      add_bound);
  add("refine", "Keep a solution's visiting order and find the fastest point-mass trajectory through it (LP)",
      add_refine);
  add("replay", "Fly a waypoint mission (.plan, .waypoints) by a model of PX4's or ArduPilot's mission logic, against "
      "an instance", add_replay);
  add("generate", "Write a random instance, or new altitudes for an instance's locations", add_generate);
  add("chain", "Build a smooth Catmull-Rom Bezier tour through the locations and evaluate it", add_chain);
  add("sweep", "Run an experiment's trials in parallel into a tidy CSV (resumable, shardable)", add_sweep);
  add("merge", "Join results files, e.g. the shards of one sweep", add_merge);
  add("summary", "Per-setting table of results files; check them against thresholds", add_summary);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const survplan::InputError& e) {
    std::cerr << "survplan: error: " << e.what() << '\n';
    return kBadInput;
  } catch (const survplan::Terminated&) {
    survplan::end_by_termination_signal();  // what the run made is gone: die as the signal asked
    return kInternalError;
  } catch (const std::filesystem::filesystem_error& e) {
    // The environment, not a bug: a folder that is not there, a device or a folder where a file belongs, a full
    // disk (issue #24, finding 8). The message names the path.
    std::cerr << "survplan: error: " << e.what() << '\n';
    return kBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "survplan: error: out of memory: the problem or the experiment's grid is too large for this "
                 "machine\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "survplan: internal error: " << e.what() << '\n';
    return kInternalError;
  }
  return kBadInput;
}
