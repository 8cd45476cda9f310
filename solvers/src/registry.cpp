// Every solver of the project by name.
#include "survplan/baselines/dubins_solvers.hpp"
#include "survplan/baselines/memetic.hpp"
#include "survplan/baselines/som_dubins.hpp"
#include "survplan/solvers/solver.hpp"
#include "survplan/solvers/som_bezier.hpp"

namespace survplan {

std::unique_ptr<Solver> make_solver(const std::string& name) {
  if (name == "som-bezier") return std::make_unique<SomBezier>();
  if (name == "aa") return std::make_unique<AlternatingAlgorithm>();
  if (name == "lio") return std::make_unique<LocalIterativeOptimization>();
  if (name == "memetic") return std::make_unique<Memetic>();
  if (name == "som-dubins") return std::make_unique<SomDubins>();
  return nullptr;
}

std::vector<std::string> solver_names() { return {"som-bezier", "aa", "lio", "som-dubins", "memetic"}; }

}  // namespace survplan
