#pragma once
// A solver in any language: a program the harness runs, that writes a solution file. The harness keeps only the
// program's path (and its sequence and waypoints); the one solve flow times that path with the common profile and
// verifies it, so the program's own TTE is never trusted. Documented in docs/python.md.
#include <string>
#include <vector>

#include "survplan/solvers/solver.hpp"

namespace survplan {

/// Placeholders replaced in every argument of the command (anywhere in it):
///   {instance}   the problem's instance, written in the text format (depot first, every radius explicit)
///   {delta}      the global sensing distance [m]
///   {limits}     vh,ah,vv,av
///   {seed}       the seed
///   {time_limit} the seconds the program may use (its share of the solve's limit), or "none"
///   {out}        where the program writes its solution file (JSON, survplan-solution/1)
///   {request}    a JSON file holding all of the above (also given on standard input)
inline constexpr const char* kExternalPlaceholders[] = {"instance", "delta", "limits", "seed",
                                                        "time_limit", "out", "request"};

/// The program and its arguments, and the folder it runs in (the current one when empty; an experiment's own
/// folder in a sweep, as its instance paths).
struct ExternalCommand {
  std::vector<std::string> argv;
  std::string folder;
  bool empty() const { return argv.empty(); }
};

class ExternalSolver final : public Solver {
public:
  /// Throws InputError for an empty command or an unknown placeholder.
  explicit ExternalSolver(ExternalCommand command);
  std::string name() const override { return "external"; }
  std::vector<ParameterSpec> parameters() const override { return {}; }
  const ExternalCommand& command() const { return command_; }

protected:
  /// Runs the program in a fresh temporary folder and process group; kills the group at the deadline. Its exit
  /// status, a missing or malformed solution file, and a kill become an empty plan with the reason.
  Plan plan(const PlanContext& context) const override;

private:
  ExternalCommand command_;
};

/// Splits a command line at white space (no quoting): what `survplan solve --command` takes.
std::vector<std::string> split_command(const std::string& text);

}  // namespace survplan
