#pragma once
// Every method of the project by name: the one place that knows both SOM-Bézier (solvers/) and the Dubins
// baselines (baselines/). The command line, the sweep and the tests find solvers here.
#include <memory>
#include <string>
#include <vector>

#include "survplan/solvers/external.hpp"
#include "survplan/solvers/solver.hpp"

namespace survplan {

/// The solver called `name` ("som-bezier", "aa", "lio", "som-dubins", "memetic", "stop-and-go", "refine",
/// "order-search");
/// nullptr for an unknown name (solver_names() lists them; "external" is made by require_solver).
std::unique_ptr<Solver> make_solver(const std::string& name);
/// Every name, in the order tables list them.
std::vector<std::string> solver_names();
/// The names joined by ", " (for help texts and messages).
std::string solver_list();
/// The solver called `name`; throws InputError naming `what` (a flag or field) and the known names otherwise.
/// "external" is a program run by the harness (solvers/external.hpp): it needs `command`, which no other solver
/// takes.
std::unique_ptr<Solver> require_solver(const std::string& name, const std::string& what,
                                       const ExternalCommand& command = {});

}  // namespace survplan
