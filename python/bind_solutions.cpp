// The Python module's solutions, their files, evaluation and verification (docs/python.md).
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
#include "survplan/model/energy.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/input_limits.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/model/smooth_chain.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/model/team.hpp"
#include "survplan/formats/team_file.hpp"
#include "survplan/model/team_verification.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/request/solve_request.hpp"
#include "survplan/team/team_solver.hpp"

namespace survplan::python {

namespace {

struct Evaluation {
  double tte_s = 0.0, length_m = 0.0;
  py::array_t<double> t, position, velocity, acceleration;
};

}  // namespace

void bind_solutions(py::module_& m) {
  py::class_<SolverStats>(m, "Stats", "What a solve measured.")
      .def_readonly("epochs", &SolverStats::epochs)
      .def_readonly("tte_evaluations", &SolverStats::tte_evaluations)
      .def_readonly("wall_s", &SolverStats::wall_s)
      .def_readonly("cpu_s", &SolverStats::cpu_s)
      .def_readonly("feasible", &SolverStats::feasible)
      .def_readonly("timed_out", &SolverStats::timed_out)
      .def_readonly("message", &SolverStats::message)
      .def("__repr__", [](const SolverStats& s) {
        return fmt::format("Stats(feasible={}, epochs={}, cpu_s={:.3f}, wall_s={:.3f}{})", s.feasible ? "True" : "False",
                           s.epochs, s.cpu_s, s.wall_s, s.message.empty() ? "" : ", message='" + s.message + "'");
      });

  py::class_<PySolution>(m, "Solution", "A tour: the path, the visiting order, and its evaluation.")
      .def(py::init([](const Path& path, std::vector<std::size_t> sequence, std::optional<Array> waypoints,
                       const VehicleLimits& limits, double delta, std::string solver, std::uint64_t seed) {
             PySolution s;
             s.solution.path = path;
             s.solution.sequence = std::move(sequence);
             if (waypoints) s.solution.waypoints = to_points(*waypoints, "waypoints");
             s.solution.limits = limits;
             s.solution.delta = delta;
             s.solution.solver = std::move(solver);
             s.solution.seed = seed;
             return s;
           }),
           py::arg("path"), py::arg("sequence") = std::vector<std::size_t>{}, py::arg("waypoints") = py::none(),
           py::arg("limits") = VehicleLimits{}, py::arg("delta") = 0.0, py::arg("solver") = "python",
           py::arg("seed") = 0,
           "A solution of your own; its tte_s and length_m are 0 until evaluate() (write() does not evaluate).")
      .def_property_readonly("solver", [](const PySolution& s) { return s.solution.solver; })
      .def_property_readonly("instance", [](const PySolution& s) { return s.solution.instance; })
      .def_property_readonly("parameters", [](const PySolution& s) {
        return py::module_::import("json").attr("loads")(s.solution.parameters_json);
      })
      .def_property_readonly("limits", [](const PySolution& s) { return s.solution.limits; })
      .def_property_readonly("delta", [](const PySolution& s) { return s.solution.delta; })
      .def_property_readonly("seed", [](const PySolution& s) { return s.solution.seed; })
      .def_property_readonly("sequence", [](const PySolution& s) { return s.solution.sequence; })
      .def_property_readonly("waypoints", [](const PySolution& s) { return to_array(s.solution.waypoints); })
      .def_property_readonly("path", [](const PySolution& s) { return s.solution.path; })
      .def_property_readonly("tte_s", [](const PySolution& s) { return s.solution.tte_s; })
      .def_property_readonly("trace", [](const PySolution& s) {
        py::list out;
        for (const auto& p : s.trace) out.append(py::make_tuple(p.cpu_s, p.wall_s, p.tte_s, p.length_m));
        return out;
      }, "With solve(trace=True): (cpu_s, wall_s, tte_s, length_m) of each improvement of the best verified tour, "
         "the last at tte_s; else empty")
      .def_property_readonly("length_m", [](const PySolution& s) { return s.solution.length_m; })
      .def_property_readonly("energy_wh", [](const PySolution& s) { return s.solution.energy_wh; },
                             "The flight's battery energy [Wh] (docs/energy.md) where computed, else None.")
      .def_property_readonly("cpu_time_s", [](const PySolution& s) { return s.solution.cpu_time_s; })
      .def_property_readonly("stats", [](const PySolution& s) { return s.stats; },
                             "The solver's statistics when solve() made it, else None.")
      .def_property_readonly("feasible", [](const PySolution& s) -> std::optional<bool> {
        if (!s.stats) return std::nullopt;
        return s.stats->feasible;
      }, "Whether it passed the verifier in solve(); None for a solution that did not come from solve().")
      .def("evaluated", [](const PySolution& s, int samples) {
             PySolution out = s;
             const Trajectory t = profile(s.solution, samples);
             out.solution.tte_s = t.duration();
             out.solution.length_m = s.solution.path.length();
             out.solution.energy_wh = joules_to_wh(trajectory_energy_j(t));
             return out;
           }, py::arg("samples") = 200, py::call_guard<py::gil_scoped_release>(),
           "A copy with tte_s, length_m and energy_wh of the common profile, as `survplan evaluate` writes them.")
      .def("write", [](const PySolution& s, const std::string& path) { write_solution(s.solution, path); },
           py::arg("path"), py::call_guard<py::gil_scoped_release>(), "Writes the solution file (atomically).")
      .def("__repr__", [](const PySolution& s) {
        return fmt::format("Solution({}, {} locations, TTE {:.3f} s, length {:.3f} m{})", s.solution.solver,
                           s.solution.sequence.size(), s.solution.tte_s, s.solution.length_m,
                           !s.stats ? "" : s.stats->feasible ? ", feasible" : ", INFEASIBLE");
      });
  m.def("read_solution", [](const std::string& path) { return PySolution{read_solution(path), std::nullopt}; },
        py::arg("path"), py::call_guard<py::gil_scoped_release>(), "Reads a solution file (survplan-solution/1).");
  m.def("write_solution", [](const PySolution& s, const std::string& path) { write_solution(s.solution, path); },
        py::arg("solution"), py::arg("path"), py::call_guard<py::gil_scoped_release>());

  py::class_<Evaluation>(m, "Evaluation", "The common profile's timing of a path, and its sampled trajectory.")
      .def_readonly("tte_s", &Evaluation::tte_s)
      .def_readonly("length_m", &Evaluation::length_m)
      .def_readonly("t", &Evaluation::t)
      .def_readonly("position", &Evaluation::position)
      .def_readonly("velocity", &Evaluation::velocity)
      .def_readonly("acceleration", &Evaluation::acceleration)
      .def("__repr__", [](const Evaluation& e) {
        return fmt::format("Evaluation(TTE {:.3f} s, length {:.3f} m, {} samples)", e.tte_s, e.length_m, e.t.size());
      });
  m.def("evaluate",
        [](const PySolution& s, double dt, int samples) {
          if (!(dt > 0.0)) throw InputError("dt: expected a positive number of seconds");
          std::vector<TrajectoryState> states;
          Evaluation e;
          {
            py::gil_scoped_release release;
            const Trajectory trajectory = profile(s.solution, samples);
            e.tte_s = trajectory.duration();
            e.length_m = s.solution.path.length();
            if (e.tte_s / dt > static_cast<double>(kMaxTrajectorySamples))
              throw InputError(fmt::format("dt {} s: a {} s trajectory would take more than {} samples", dt, e.tte_s,
                                           kMaxTrajectorySamples));
            states = trajectory.sample(dt);
          }
          std::vector<double> t;
          std::vector<Vec3> p, v, a;
          for (const auto& st : states) {
            t.push_back(st.t);
            p.push_back(st.position);
            v.push_back(st.velocity);
            a.push_back(st.acceleration);
          }
          e.t = py::array_t<double>(static_cast<py::ssize_t>(t.size()), t.data());
          e.position = to_array(p);
          e.velocity = to_array(v);
          e.acceleration = to_array(a);
          return e;
        },
        py::arg("solution"), py::arg("dt") = 0.01, py::arg("samples") = 200,
        "Times the solution's path with the common velocity profile (as `survplan evaluate`) and samples it every "
        "dt seconds.");
  m.def("verify",
        [](const py::object& instance, const PySolution& s, std::optional<double> delta,
           std::optional<VehicleLimits> limits, double dt) {
          Problem problem{instance_from(instance), delta.value_or(s.solution.delta), limits.value_or(s.solution.limits)};
          py::gil_scoped_release release;
          problem.validate();
          return verify(problem, s.solution, nullptr, dt).violations;
        },
        py::arg("instance"), py::arg("solution"), py::arg("delta") = py::none(), py::arg("limits") = py::none(),
        py::arg("dt") = 0.01,
        "The violations `survplan verify` reports (an empty list: feasible). Times the path itself: a file's own "
        "tte_s must match it.");
}

}  // namespace survplan::python
