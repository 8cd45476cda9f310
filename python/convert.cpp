#include "convert.hpp"

#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cmath>

#include "survplan/system/error.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/formats/instance_file.hpp"

namespace survplan::python {
namespace {

// A parameter value from Python as the text the typed parameters read.
std::string parameter_text(const py::handle& v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) return format_number(v.cast<double>());
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  throw InputError(fmt::format("params['{}']: expected a number, a boolean or a string", key));
}

}  // namespace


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





Instance instance_from(const py::object& o) {
  if (py::isinstance<Instance>(o)) return o.cast<Instance>();
  if (py::isinstance<py::str>(o)) {
    const std::string path = o.cast<std::string>();
    py::gil_scoped_release release;
    return read_instance(path);
  }
  throw InputError("instance: expected a survplan.Instance or the path of an instance file");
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

// What a solution's `instance` says: the file given, or the Instance's name.
std::string label_of(const py::object& given, const Instance& instance) {
  return py::isinstance<py::str>(given) ? given.cast<std::string>() : instance.name;
}

// The common profile of the solution's path, as `survplan evaluate` computes it; throws InputError for a bad sample
// count, an empty path, or a TTE or length that is not finite.
SolveOutcome run_from_python(SolveRequest& request, const py::object& instance) {
  check_request(request);  // bad values are refused before the instance is read
  request.instance = instance_from(instance);
  request.instance_label = label_of(instance, request.instance);
  py::gil_scoped_release release;
  return run_request(request);
}

Trajectory profile(const Solution& s, int samples) {
  if (samples < 2 || samples > 1'000'000) throw InputError("samples: expected an integer in [2, 1000000]");
  if (s.path.empty()) throw InputError("the solution's path is empty");
  Trajectory trajectory = VelocityProfiler(s.limits, {samples}).trajectory(s.path);
  const double tte = trajectory.duration(), length = s.path.length();
  if (!std::isfinite(tte) || !std::isfinite(length))
    throw InputError(fmt::format("the path's TTE ({} s) or length ({} m) is not finite", tte, length));
  return trajectory;
}

}  // namespace survplan::python
