// The Python module's certified bounds and refine (docs/python.md).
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
#include "survplan/request/solve_request.hpp"
#include "survplan/team/team_solver.hpp"

namespace survplan::python {

void bind_bounds(py::module_& m) {
  py::class_<ProblemBounds>(m, "Bounds", "Certified lower bounds of a problem (docs/bounds.md).")
      .def_property_readonly("length_lb_m", [](const ProblemBounds& b) { return b.tour.lower_bound; })
      .def_property_readonly("length_ub_m", [](const ProblemBounds& b) { return b.tour.upper_bound; })
      .def_property_readonly("horizontal_lb_m", &ProblemBounds::horizontal_lb_m)
      .def_property_readonly("tte_lb_s", [](const ProblemBounds& b) { return b.tte.tte_s; })
      .def_property_readonly("tte_horizontal_lb_s", [](const ProblemBounds& b) { return b.tte.horizontal_s; })
      .def_property_readonly("tte_vertical_lb_s", [](const ProblemBounds& b) { return b.tte.vertical_s; })
      .def_property_readonly("proven", &ProblemBounds::proven)
      .def_property_readonly("nodes", [](const ProblemBounds& b) {
        return b.tour.nodes + (b.horizontal ? b.horizontal->nodes : 0);
      })
      .def_property_readonly("order", [](const ProblemBounds& b) { return b.tour.order; },
                             "instance rows of the best tour's vertices, the depot first")
      .def_readonly("seconds", &ProblemBounds::seconds)
      .def("__repr__", [](const ProblemBounds& b) {
        return fmt::format("<survplan.Bounds length >= {:.6f} m (best {:.6f} m), TTE >= {:.6f} s, {}>",
                           b.tour.lower_bound, b.tour.upper_bound, b.tte.tte_s, b.proven() ? "proven" : "not proven");
      });

  m.def("bound",
        [](const py::object& instance, double delta, std::optional<VehicleLimits> limits,
           std::optional<double> time_limit, double gap) {
          Problem problem{instance_from(instance), delta, limits.value_or(VehicleLimits{})};
          problem.validate();
          if (time_limit && !(*time_limit > 0.0)) throw InputError("time_limit: expected a positive number of seconds");
          py::gil_scoped_release release;
          return problem_bounds(problem, time_limit, gap);
        },
        py::arg("instance"), py::arg("delta") = 0.0, py::arg("limits") = py::none(), py::arg("time_limit") = py::none(),
        py::arg("gap") = 1e-6, "What `survplan bound` prints: the close-enough TSP's certified bound and the TTE bound.");

  m.def("refine",
        [](const py::object& instance, const PySolution& s, std::optional<double> delta, double step, double tolerance,
           int rounds, std::optional<double> time_limit, bool equal_pieces, int split) {
          Problem problem{instance_from(instance), delta.value_or(s.solution.delta), s.solution.limits};
          problem.validate();
          RefineOptions options{step, tolerance, rounds, time_limit ? Deadline::after(*time_limit) : Deadline{},
                                !equal_pieces, split};
          py::gil_scoped_release release;
          RefineResult r = refine(problem, s.solution, options);
          return PySolution{std::move(r.solution), std::nullopt};
        },
        py::arg("instance"), py::arg("solution"), py::arg("delta") = py::none(), py::arg("step") = 0.3,
        py::arg("tolerance") = 1e-3, py::arg("rounds") = 5, py::arg("time_limit") = py::none(),
        py::arg("equal_pieces") = false, py::arg("split") = 1,
        "What `survplan refine` writes: the fastest point-mass flight in the solution's order (the input when "
        "nothing faster is found).");
}

}  // namespace survplan::python
