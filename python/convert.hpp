#pragma once
// What the bindings share: conversions between numpy arrays, Python values and the library's types, and the
// Python-side solution types (a solution with the statistics of the solve that made it).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "survplan/model/instance.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/model/team.hpp"
#include "survplan/model/trajectory.hpp"
#include "survplan/request/solve_request.hpp"
#include "survplan/solvers/solver.hpp"

namespace survplan::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A solution with, when it came from solve(), the solver's statistics.
struct PySolution {
  Solution solution;
  std::optional<SolverStats> stats;
  std::vector<TracePoint> trace;  ///< from solve(trace=True)
};

/// A team's plan with, when it came from solve_team(), the statistics.
struct PyTeamSolution {
  TeamSolution solution;
  std::optional<SolverStats> stats;
};

Vec3 to_vec3(const std::vector<double>& v, const std::string& what);
/// An n x 2 or n x 3 array as points (z = 0 for two columns).
std::vector<Vec3> to_points(const Array& a, const std::string& what);
py::array_t<double> to_array(const std::vector<Vec3>& points);
/// A survplan.Instance, or the path of an instance file (read without the GIL).
Instance instance_from(const py::object& o);
/// What a solution's `instance` says: the file given, or the Instance's name.
std::string label_of(const py::object& given, const Instance& instance);
/// The seed, time limit and parameters of a solve, the parameters' values as the text the typed parameters read.
SolverOptions solver_options(std::uint64_t seed, std::optional<double> time_limit, const std::optional<py::dict>& params);
/// Checks the request, reads `instance` into it (a survplan.Instance or a file path) and runs it without the GIL.
SolveOutcome run_from_python(SolveRequest& request, const py::object& instance);

/// The common profile of the solution's path, as `survplan evaluate` computes it; throws InputError for a bad sample
/// count, an empty path, or a TTE or length that is not finite.
Trajectory profile(const Solution& s, int samples);

// One function per topic, called by the module in this order (a class before the functions that take it).
void bind_geometry(py::module_& m);   // Limits, Instance, Path, tours through points
void bind_solutions(py::module_& m);  // Stats, Solution and its file, evaluate, verify
void bind_solvers(py::module_& m);    // Parameter, the registry, solve
void bind_bounds(py::module_& m);     // Bounds, bound, refine
void bind_team(py::module_& m);       // TeamSolution and its file, solve_team, verify_team

}  // namespace survplan::python
