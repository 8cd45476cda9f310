#pragma once
// The subcommands of `survplan`. Each registers its options on the app and returns the action to run.
#include <functional>

#include <CLI/CLI.hpp>

namespace survplan::app {

// Exit codes of every subcommand.
inline constexpr int kOk = 0;
inline constexpr int kInfeasible = 1;
inline constexpr int kBadInput = 2;

using Action = std::function<int()>;

Action add_evaluate(CLI::App& app);
Action add_verify(CLI::App& app);
Action add_chain(CLI::App& app);
Action add_solve(CLI::App& app);
Action add_generate(CLI::App& app);
Action add_sweep(CLI::App& app);
Action add_merge(CLI::App& app);
Action add_summary(CLI::App& app);

}  // namespace survplan::app
