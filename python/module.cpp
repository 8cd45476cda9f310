// The Python module `survplan` (pybind11): instances, limits, paths, the solver registry with typed parameters,
// solve, evaluate, verify and solution files, the same library the command line runs. Input errors raise
// survplan.InputError, a ValueError, with the command line's message; C++ runs without the GIL. docs/python.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "survplan/baselines/etsp.hpp"
#include "survplan/bounds/problem_bounds.hpp"
#include "survplan/bounds/refine.hpp"
#include "survplan/core/error.hpp"
#include "survplan/core/input_limits.hpp"
#include "survplan/core/instance.hpp"
#include "survplan/core/numbers.hpp"
#include "survplan/core/smooth_chain.hpp"
#include "survplan/core/solution.hpp"
#include "survplan/core/velocity_profile.hpp"
#include "survplan/core/verification.hpp"
#include "survplan/core/team.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/team/team_solver.hpp"

namespace py = pybind11;
using namespace survplan;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

Vec3 to_vec3(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 2 && v.size() != 3) throw InputError(fmt::format("{}: expected 2 or 3 coordinates, got {}", what, v.size()));
  const Vec3 p(v[0], v[1], v.size() == 3 ? v[2] : 0.0);
  if (!p.allFinite()) throw InputError(fmt::format("{}: coordinates must be finite", what));
  return p;
}

// An n x 2 or n x 3 array as points (z = 0 for two columns).
std::vector<Vec3> to_points(const Array& a, const std::string& what) {
  if (a.ndim() != 2 || (a.shape(1) != 2 && a.shape(1) != 3))
    throw InputError(fmt::format("{}: expected an array of shape (n, 2) or (n, 3)", what));
  std::vector<Vec3> out;
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const Vec3 p(r(i, 0), r(i, 1), a.shape(1) == 3 ? r(i, 2) : 0.0);
    if (!p.allFinite()) throw InputError(fmt::format("{}: row {} is not finite", what, i));
    out.push_back(p);
  }
  return out;
}

py::array_t<double> to_array(const std::vector<Vec3>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) w(static_cast<py::ssize_t>(i), k) = points[i][k];
  return a;
}

// A parameter value from Python as the text the typed parameters read.
std::string parameter_text(const py::handle& v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) return format_number(v.cast<double>());
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  throw InputError(fmt::format("params['{}']: expected a number, a boolean or a string", key));
}

// A solution with, when it came from solve(), the solver's statistics.
struct PySolution {
  Solution solution;
  std::optional<SolverStats> stats;
};

// A team's plan with, when it came from solve_team(), the statistics.
struct PyTeamSolution {
  TeamSolution solution;
  std::optional<SolverStats> stats;
};

struct Evaluation {
  double tte_s = 0.0, length_m = 0.0;
  py::array_t<double> t, position, velocity, acceleration;
};

Instance instance_from(const py::object& o) {
  if (py::isinstance<Instance>(o)) return o.cast<Instance>();
  if (py::isinstance<py::str>(o)) {
    const std::string path = o.cast<std::string>();
    py::gil_scoped_release release;
    return read_instance(path);
  }
  throw InputError("instance: expected a survplan.Instance or the path of an instance file");
}

std::string limits_repr(const VehicleLimits& l) {
  return fmt::format("Limits(v_horiz={}, a_horiz={}, v_vert={}, a_vert={})", format_number(l.v_horiz),
                     format_number(l.a_horiz), format_number(l.v_vert), format_number(l.a_vert));
}

const char* type_name(ParameterSpec::Type t) {
  switch (t) {
    case ParameterSpec::Type::Integer: return "integer";
    case ParameterSpec::Type::Real: return "real";
    case ParameterSpec::Type::Boolean: return "boolean";
    case ParameterSpec::Type::Choice: return "choice";
  }
  return "?";
}

// The seed, time limit and parameters of a solve, the parameters' values as their text.
SolverOptions solver_options(std::uint64_t seed, std::optional<double> time_limit, const std::optional<py::dict>& params) {
  SolverOptions options;
  options.seed = seed;
  options.time_limit_s = time_limit;
  if (params)
    for (const auto& [k, v] : *params) {
      const std::string key = py::str(k).cast<std::string>();
      options.params[key] = parameter_text(v, key);
    }
  return options;
}

// The common profile of the solution's path, as `survplan evaluate` computes it; throws InputError for a bad sample
// count, an empty path, or a TTE or length that is not finite.
Trajectory profile(const Solution& s, int samples) {
  if (samples < 2 || samples > 1'000'000) throw InputError("samples: expected an integer in [2, 1000000]");
  if (s.path.empty()) throw InputError("the solution's path is empty");
  Trajectory trajectory = VelocityProfiler(s.limits, {samples}).trajectory(s.path);
  const double tte = trajectory.duration(), length = s.path.length();
  if (!std::isfinite(tte) || !std::isfinite(length))
    throw InputError(fmt::format("the path's TTE ({} s) or length ({} m) is not finite", tte, length));
  return trajectory;
}

}  // namespace

PYBIND11_MODULE(survplan, m) {
  m.doc() = "Surveillance planning for multi-rotor UAVs: instances, solvers, the common travel time estimate and the "
            "verifier of the survplan C++ library.";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<VehicleLimits>(m, "Limits", "Horizontal and vertical speed [m/s] and acceleration [m/s^2] limits.")
      .def(py::init([](double vh, double ah, double vv, double av) {
             VehicleLimits l{vh, ah, vv, av};
             l.validate();
             return l;
           }),
           py::arg("v_horiz") = 5.0, py::arg("a_horiz") = 2.0, py::arg("v_vert") = 1.0, py::arg("a_vert") = 1.0)
      .def_static("parse", &VehicleLimits::parse, py::arg("text"), "From 'vh,ah,vv,av'.")
      .def_readonly("v_horiz", &VehicleLimits::v_horiz)
      .def_readonly("a_horiz", &VehicleLimits::a_horiz)
      .def_readonly("v_vert", &VehicleLimits::v_vert)
      .def_readonly("a_vert", &VehicleLimits::a_vert)
      .def("__repr__", &limits_repr);

  py::class_<Instance>(m, "Instance", "The depot (row 0) and the locations to see.")
      .def(py::init([](const Array& positions, std::optional<std::vector<std::optional<double>>> radii,
                       std::string name) {
             Instance inst;
             inst.name = std::move(name);
             for (const Vec3& p : to_points(positions, "positions")) inst.locations.push_back({p, std::nullopt});
             if (radii) {
               if (radii->size() != inst.size())
                 throw InputError(fmt::format("radii: {} values for {} locations", radii->size(), inst.size()));
               for (std::size_t i = 0; i < inst.size(); ++i) inst.locations[i].radius = (*radii)[i];
             }
             check_instance(inst, inst.name.empty() ? "instance" : inst.name);
             return inst;
           }),
           py::arg("positions"), py::arg("radii") = py::none(), py::arg("name") = "",
           "positions: (n, 2) or (n, 3), the depot first; radii: a radius or None (the global delta) per row.")
      .def_readonly("name", &Instance::name)
      .def_property_readonly("positions", [](const Instance& i) {
        std::vector<Vec3> p;
        for (const auto& l : i.locations) p.push_back(l.position);
        return to_array(p);
      })
      .def_property_readonly("radii", [](const Instance& i) {
        std::vector<std::optional<double>> r;
        for (const auto& l : i.locations) r.push_back(l.radius);
        return r;
      })
      .def_property_readonly("depot", [](const Instance& i) { return to_array({i.depot()}).attr("reshape")(3); })
      .def_property_readonly("planar", &Instance::planar)
      .def("__len__", &Instance::size)
      .def("write", &write_instance, py::arg("path"), py::arg("comment") = "", "Writes the text format.")
      .def("__repr__", [](const Instance& i) {
        return fmt::format("Instance('{}', {} locations, {})", i.name, i.size(), i.planar() ? "2D" : "3D");
      });
  m.def("read_instance", &read_instance, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Reads the text format, TSPLIB (EUC_2D, EUC_3D) or a CETSP benchmark file.");

  py::class_<Path>(m, "Path", "The segments the vehicle flies: cubic Bezier curves, lines and helical arcs.")
      .def(py::init<>())
      .def("add_bezier", [](Path& p, const std::vector<double>& a, const std::vector<double>& b,
                            const std::vector<double>& c, const std::vector<double>& d) {
             p.segments.emplace_back(CubicBezier({to_vec3(a, "p0"), to_vec3(b, "p1"), to_vec3(c, "p2"), to_vec3(d, "p3")}));
             if (p.size() > kMaxSegments) throw InputError(fmt::format("more than {} segments", kMaxSegments));
           }, py::arg("p0"), py::arg("p1"), py::arg("p2"), py::arg("p3"), "Appends a cubic Bezier curve.")
      .def("add_line", [](Path& p, const std::vector<double>& a, const std::vector<double>& b) {
             p.segments.emplace_back(LineSegment{to_vec3(a, "from"), to_vec3(b, "to")});
             if (p.size() > kMaxSegments) throw InputError(fmt::format("more than {} segments", kMaxSegments));
           }, py::arg("start"), py::arg("end"), "Appends a straight line.")
      .def("__len__", &Path::size)
      .def_property_readonly("length", &Path::length)
      .def("points", [](const Path& p, int per_segment) {
             if (per_segment < 1) throw InputError("per_segment: expected at least 1");
             std::vector<Vec3> out;
             for (const auto& s : p.segments)
               for (int k = 0; k <= per_segment; ++k) out.push_back(position(s, static_cast<double>(k) / per_segment));
             return to_array(out);
           }, py::arg("per_segment") = 12, "Points along each segment at evenly spaced parameters, (k, 3).")
      .def("__repr__", [](const Path& p) {
        return fmt::format("Path({} segments, {:.3f} m)", p.size(), p.empty() ? 0.0 : p.length());
      });
  m.def("catmull_rom_tour", [](const Array& points, double scale) { return catmull_rom_tour(to_points(points, "points"), scale); },
        py::arg("points"), py::arg("scale") = 1.0,
        "A closed G1 chain of cubic Bezier curves through the points in their order (Catmull-Rom tangents).");
  m.def("etsp_order", [](const Array& points, std::optional<double> time_limit) {
          const auto p = to_points(points, "points");
          if (p.size() < 2) throw InputError("points: at least 2 are needed");
          if (time_limit && !(*time_limit > 0.0)) throw InputError("time_limit: expected a positive number of seconds");
          py::gil_scoped_release release;
          return solve_tsp(euclidean_distances(p), time_limit ? Deadline::after(*time_limit) : Deadline{}).order;
        }, py::arg("points"), py::arg("time_limit") = py::none(),
        "The shortest closed tour through the points (exact up to 300, then a local search), starting at 0.");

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
      .def_property_readonly("length_m", [](const PySolution& s) { return s.solution.length_m; })
      .def_property_readonly("cpu_time_s", [](const PySolution& s) { return s.solution.cpu_time_s; })
      .def_property_readonly("stats", [](const PySolution& s) { return s.stats; },
                             "The solver's statistics when solve() made it, else None.")
      .def_property_readonly("feasible", [](const PySolution& s) -> std::optional<bool> {
        if (!s.stats) return std::nullopt;
        return s.stats->feasible;
      }, "Whether it passed the verifier in solve(); None for a solution that did not come from solve().")
      .def("evaluated", [](const PySolution& s, int samples) {
             PySolution out = s;
             out.solution.tte_s = profile(s.solution, samples).duration();
             out.solution.length_m = s.solution.path.length();
             return out;
           }, py::arg("samples") = 200, py::call_guard<py::gil_scoped_release>(),
           "A copy with tte_s and length_m of the common profile, as `survplan evaluate` writes them.")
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
           std::optional<std::vector<std::string>> command, int restarts, int threads) {
          ExternalCommand external;
          if (command) external.argv = *command;
          const auto method = require_solver(solver, "solver", external);
          const SolverOptions options = solver_options(seed, time_limit, params);
          Problem problem{instance_from(instance), delta, limits.value_or(VehicleLimits{})};
          PySolution out;
          {
            py::gil_scoped_release release;
            SolverResult r = restarts > 1 || threads > 1 ? solve_restarts(*method, problem, options, restarts, threads)
                                                         : method->solve(problem, options);
            out.solution = std::move(r.solution);
            out.stats = r.stats;
          }
          out.solution.instance =
              py::isinstance<py::str>(instance) ? instance.cast<std::string>() : problem.instance.name;
          return out;
        },
        py::arg("instance"), py::arg("solver") = "som-bezier", py::arg("delta") = 0.0, py::arg("seed") = 1,
        py::arg("params") = py::none(), py::arg("time_limit") = py::none(), py::arg("limits") = py::none(),
        py::arg("command") = py::none(), py::arg("restarts") = 1, py::arg("threads") = 1,
        "Plans a tour with the one solve flow of the command line (same result for the same arguments); "
        "instance: a survplan.Instance or a file path; command: the external solver's program and arguments; "
        "restarts: the best of that many seeds from seed on, run on `threads` threads.");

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
        [](const py::object& instance, const PySolution& s, std::optional<double> delta, double step, int sides,
           int rounds, std::optional<double> time_limit) {
          Problem problem{instance_from(instance), delta.value_or(s.solution.delta), s.solution.limits};
          problem.validate();
          RefineOptions options{step, sides, rounds, time_limit ? Deadline::after(*time_limit) : Deadline{}};
          py::gil_scoped_release release;
          RefineResult r = refine(problem, s.solution, options);
          return PySolution{std::move(r.solution), std::nullopt};
        },
        py::arg("instance"), py::arg("solution"), py::arg("delta") = py::none(), py::arg("step") = 0.3,
        py::arg("sides") = 24, py::arg("rounds") = 5, py::arg("time_limit") = py::none(),
        "What `survplan refine` writes: the fastest point-mass flight in the solution's order (the input when "
        "nothing faster is found).");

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
          const auto planner = require_solver(solver, "solver");
          const SolverOptions options = solver_options(seed, time_limit, params);
          TeamProblem problem;
          if (vehicles) {
            if (*vehicles < 1 || *vehicles > kMaxVehicles)
              throw InputError(fmt::format("vehicles: expected 1 to {}", kMaxVehicles));
            problem = TeamProblem::from_first_row(instance_from(instance), delta, limits.value_or(VehicleLimits{}),
                                                  *vehicles);
          } else {
            problem.instance = instance_from(instance);
            problem.delta = delta;
            problem.limits = limits.value_or(VehicleLimits{});
            problem.depots = *depots;
          }
          problem.objective = parse_objective(objective, "objective");
          const TeamOptions team{parse_nesting(nesting, "nesting"), parse_team_method(method, "method"), balance};
          PyTeamSolution out;
          {
            py::gil_scoped_release release;
            TeamResult r = survplan::solve_team(*planner, problem, options, team);
            out.solution = std::move(r.solution);
            out.stats = r.stats;
          }
          out.solution.instance =
              py::isinstance<py::str>(instance) ? instance.cast<std::string>() : problem.instance.name;
          return out;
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
