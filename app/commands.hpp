#pragma once
// The subcommands of `survplan`. Each registers its options on the app and returns the action to run.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "survplan/model/geo_origin.hpp"

namespace survplan::app {

// Exit codes of every subcommand (docs/reliability.md).
inline constexpr int kOk = 0;
inline constexpr int kInfeasible = 1;  ///< infeasible, a regression, or no tour within the time limit
inline constexpr int kBadInput = 2;    ///< bad input: files, flags, parameters; the message names what and where
inline constexpr int kInternalError = 3;  ///< a bug of the program, never the input's fault

/// Throws InputError (exit 2) when an output path is one of the inputs or another output: `--out inst.txt` must not
/// replace the instance it reads. Empty paths are ignored. Each pair is (flag or argument name, path).
void refuse_same_paths(const std::vector<std::pair<std::string, std::string>>& inputs,
                       const std::vector<std::pair<std::string, std::string>>& outputs);

/// Range checks of numeric flags (checks.cpp): "expected a number >= 0, got '-1'". Each refuses what is not a
/// finite number.
CLI::Validator non_negative();
CLI::Validator positive();
CLI::Validator within(double lo, double hi);
CLI::Validator whole_within(long long lo, long long hi);

/// `--origin` "LAT,LON" or "LAT,LON,HEIGHT": where the depot (row 0) lies, HEIGHT its height above the WGS84
/// ellipsoid; each value range-checked (InputError naming --origin).
GeoOrigin parse_origin(const std::string& text);

/// Instance rows "i,j,...", each a whole number >= 0 (InputError naming `what` otherwise); the caller checks them
/// against its instance.
std::vector<std::size_t> parse_rows(const std::string& text, const std::string& what);

/// The instance a solution file was solved on: `given` when not empty, else the path written in the solution, as
/// it is or relative to the solution's folder. Throws InputError when the solution names none.
std::string solution_instance(const std::string& given, const std::string& solution_file, const std::string& written);

using Action = std::function<int()>;

Action add_evaluate(CLI::App& app);
Action add_export(CLI::App& app);
Action add_verify(CLI::App& app);
Action add_chain(CLI::App& app);
Action add_solve(CLI::App& app);
Action add_generate(CLI::App& app);
Action add_sweep(CLI::App& app);
Action add_merge(CLI::App& app);
Action add_summary(CLI::App& app);
Action add_bound(CLI::App& app);
Action add_refine(CLI::App& app);
Action add_replay(CLI::App& app);

}  // namespace survplan::app
