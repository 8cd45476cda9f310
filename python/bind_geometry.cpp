// The Python module's limits, instances, paths and tours through points (docs/python.md).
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
#include "survplan/formats/instance_file.hpp"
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

namespace {

std::string limits_repr(const VehicleLimits& l) {
  return fmt::format("Limits(v_horiz={}, a_horiz={}, v_vert={}, a_vert={})", format_number(l.v_horiz),
                     format_number(l.a_horiz), format_number(l.v_vert), format_number(l.a_vert));
}

}  // namespace

void bind_geometry(py::module_& m) {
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
}

}  // namespace survplan::python
