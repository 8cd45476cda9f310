// The Python module's teams (docs/python.md).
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

void bind_team(py::module_& m) {
  py::class_<PyTeamSolution>(m, "TeamSolution", "A team's plan (survplan-solution/2): one Solution per vehicle.")
      .def_property_readonly("tte_s", [](const PyTeamSolution& t) { return t.solution.tte_s; },
                             "The mission time: the longest vehicle's TTE.")
      .def_property_readonly("total_tte_s", [](const PyTeamSolution& t) { return t.solution.total_tte_s; })
      .def_property_readonly("length_m", [](const PyTeamSolution& t) { return t.solution.length_m(); })
      .def_property_readonly("depots", [](const PyTeamSolution& t) { return t.solution.depots; })
      .def_property_readonly("objective", [](const PyTeamSolution& t) { return objective_name(t.solution.objective); })
      .def_property_readonly("vehicles", [](const PyTeamSolution& t) {
        std::vector<PySolution> out;
        for (const auto& v : t.solution.vehicles) out.push_back(PySolution{v, std::nullopt});
        return out;
      }, "Each vehicle's Solution, its sequence in instance rows (an empty path: it stays at its depot).")
      .def_property_readonly("stats", [](const PyTeamSolution& t) { return t.stats; })
      .def_property_readonly("feasible", [](const PyTeamSolution& t) -> std::optional<bool> {
        if (!t.stats) return std::nullopt;
        return t.stats->feasible;
      })
      .def("write", [](const PyTeamSolution& t, const std::string& path) { write_team_solution(t.solution, path); },
           py::arg("path"), py::call_guard<py::gil_scoped_release>())
      .def("__repr__", [](const PyTeamSolution& t) {
        return fmt::format("TeamSolution({}, {} vehicles, mission time {:.3f} s, total {:.3f} s{})", t.solution.solver,
                           t.solution.vehicles.size(), t.solution.tte_s, t.solution.total_tte_s,
                           !t.stats ? "" : t.stats->feasible ? ", feasible" : ", INFEASIBLE");
      });
  m.def("read_team_solution", [](const std::string& path) { return PyTeamSolution{read_team_solution(path), std::nullopt}; },
        py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Reads a team file (survplan-solution/2), or a single-vehicle file as a team of one.");
  m.def("solve_team",
        [](const py::object& instance, const std::string& solver, std::optional<std::size_t> vehicles,
           std::optional<std::vector<std::size_t>> depots, double delta, std::uint64_t seed,
           std::optional<py::dict> params, std::optional<double> time_limit, std::optional<VehicleLimits> limits,
           const std::string& objective, const std::string& method, double balance, const std::string& nesting) {
          if (vehicles.has_value() == depots.has_value())
            throw InputError("solve_team: give vehicles (m at row 0) or depots (one vehicle per row), one of them");
          SolveRequest request;
          request.solver = solver;
          request.options = solver_options(seed, time_limit, params);
          request.delta = delta;
          request.limits = limits.value_or(VehicleLimits{});
          request.vehicles = vehicles;
          if (depots) request.depots = *depots;
          request.objective = parse_objective(objective, "objective");
          request.team = {parse_nesting(nesting, "nesting"), parse_team_method(method, "method"), balance};
          TeamResult r = std::move(*run_from_python(request, instance).team);
          return PyTeamSolution{std::move(r.solution), r.stats};
        },
        py::arg("instance"), py::arg("solver") = "som-bezier", py::arg("vehicles") = py::none(),
        py::arg("depots") = py::none(), py::arg("delta") = 0.0, py::arg("seed") = 1, py::arg("params") = py::none(),
        py::arg("time_limit") = py::none(), py::arg("limits") = py::none(), py::arg("objective") = "min-max",
        py::arg("method") = "partition", py::arg("balance") = 0.05, py::arg("nesting") = "auto",
        "Plans for a team as `survplan solve --vehicles/--depots` does (docs/team.md).");
  m.def("verify_team",
        [](const py::object& instance, const PyTeamSolution& t) {
          const TeamProblem problem = team_problem_of(t.solution, instance_from(instance));
          py::gil_scoped_release release;
          problem.validate();
          return verify_team(problem, t.solution).violations;
        },
        py::arg("instance"), py::arg("solution"), "The violations `survplan verify` reports for a team file.");
}

}  // namespace survplan::python
