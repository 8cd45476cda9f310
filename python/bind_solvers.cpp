// The Python module's solver registry, typed parameters and solve (docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "convert.hpp"
#include "survplan/baselines/etsp.hpp"
#include "survplan/bounds/problem_bounds.hpp"
#include "survplan/flight/refine.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/input_limits.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/model/smooth_chain.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/model/team.hpp"
#include "survplan/formats/team_file.hpp"
#include "survplan/model/team_verification.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/team/team_solver.hpp"

namespace survplan::python {

namespace {

const char* type_name(ParameterSpec::Type t) {
  switch (t) {
    case ParameterSpec::Type::Integer: return "integer";
    case ParameterSpec::Type::Real: return "real";
    case ParameterSpec::Type::Boolean: return "boolean";
    case ParameterSpec::Type::Choice: return "choice";
  }
  return "?";
}

}  // namespace

void bind_solvers(py::module_& m) {
  py::class_<ParameterSpec>(m, "Parameter", "A solver's typed parameter: its default and allowed range.")
      .def_readonly("name", &ParameterSpec::name)
      .def_property_readonly("type", [](const ParameterSpec& p) { return type_name(p.type); })
      .def_readonly("default", &ParameterSpec::default_value)
      .def_readonly("description", &ParameterSpec::description)
      .def_readonly("choices", &ParameterSpec::choices)
      .def_property_readonly("range", &ParameterSpec::range)
      .def("__repr__", [](const ParameterSpec& p) {
        return fmt::format("Parameter('{}', {}, default {}, {})", p.name, type_name(p.type), p.default_value, p.range());
      });
  m.def("solvers", &solver_names, "The built-in solvers' names (and 'external', which needs a command).");
  m.def("parameters", [](const std::string& solver) { return require_solver(solver, "solver")->parameters(); },
        py::arg("solver"));

  m.def("solve",
        [](const py::object& instance, const std::string& solver, double delta, std::uint64_t seed,
           std::optional<py::dict> params, std::optional<double> time_limit, std::optional<VehicleLimits> limits,
           std::optional<std::vector<std::string>> command, int restarts, int threads, bool trace) {
          SolveRequest request;
          request.solver = solver;
          if (command) request.command.argv = *command;
          request.options = solver_options(seed, time_limit, params);
          request.delta = delta;
          request.limits = limits.value_or(VehicleLimits{});
          request.restarts = restarts, request.threads = threads;
          request.options.trace = trace;
          SolverResult r = std::move(*run_from_python(request, instance).single);
          return PySolution{std::move(r.solution), r.stats, std::move(r.trace)};
        },
        py::arg("instance"), py::arg("solver") = "som-bezier", py::arg("delta") = 0.0, py::arg("seed") = 1,
        py::arg("params") = py::none(), py::arg("time_limit") = py::none(), py::arg("limits") = py::none(),
        py::arg("command") = py::none(), py::arg("restarts") = 1, py::arg("threads") = 1, py::arg("trace") = false,
        "Plans a tour with the one solve flow of the command line (same result for the same arguments); "
        "instance: a survplan.Instance or a file path; command: the external solver's program and arguments; "
        "restarts: the best of that many seeds from seed on, run on `threads` threads; trace: record each "
        "improvement of the best verified tour (Solution.trace), as solve --trace does.");
}

}  // namespace survplan::python
