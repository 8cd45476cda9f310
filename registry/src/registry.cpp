#include "survplan/registry/registry.hpp"

#include <fmt/format.h>

#include "survplan/baselines/cetsp_search.hpp"
#include "survplan/baselines/dubins_solvers.hpp"
#include "survplan/baselines/memetic.hpp"
#include "survplan/baselines/som_dubins.hpp"
#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/system/error.hpp"
#include "survplan/registry/order_search.hpp"
#include "survplan/registry/refined_solver.hpp"
#include "survplan/solvers/external.hpp"
#include "survplan/solvers/som_bezier.hpp"

namespace survplan {

std::unique_ptr<Solver> make_solver(const std::string& name) {
  if (name == "som-bezier") return std::make_unique<SomBezier>();
  if (name == "aa") return std::make_unique<AlternatingAlgorithm>();
  if (name == "lio") return std::make_unique<LocalIterativeOptimization>();
  if (name == "som-dubins") return std::make_unique<SomDubins>();
  if (name == "memetic") return std::make_unique<Memetic>();
  if (name == "stop-and-go") return std::make_unique<StopAndGo>();
  if (name == "cetsp") return std::make_unique<CetspSolver>();
  if (name == "refine") return std::make_unique<RefinedSolver>();
  if (name == "order-search") return std::make_unique<OrderSearch>();
  return nullptr;
}

std::vector<std::string> solver_names() { return {"som-bezier", "aa", "lio", "som-dubins", "memetic", "stop-and-go", "cetsp",
                                                      "refine", "order-search"}; }

std::string solver_list() {
  std::string names;
  for (const auto& n : solver_names()) names += (names.empty() ? "" : ", ") + n;
  return names;
}

std::unique_ptr<Solver> require_solver(const std::string& name, const std::string& what,
                                       const ExternalCommand& command) {
  if (name == "external") {
    if (command.empty()) throw InputError(fmt::format("{}: the external solver needs a command", what));
    return std::make_unique<ExternalSolver>(command);
  }
  auto solver = make_solver(name);
  if (!solver)
    throw InputError(fmt::format("{}: unknown solver '{}' (known: {}, external)", what, name, solver_list()));
  if (!command.empty())
    throw InputError(fmt::format("{}: a command is for the external solver only, not for '{}'", what, name));
  return solver;
}

}  // namespace survplan
