#include "survplan/core/solution.hpp"

#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "survplan/core/error.hpp"

namespace survplan {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

ordered_json point(const Vec3& p) { return ordered_json::array({p.x(), p.y(), p.z()}); }

ordered_json segment_json(const Segment& s) {
  if (const auto* c = std::get_if<CubicBezier>(&s)) {
    return {{"kind", "bezier"},
            {"control_points", ordered_json::array({point(c->b[0]), point(c->b[1]), point(c->b[2]), point(c->b[3])})}};
  }
  if (const auto* l = std::get_if<LineSegment>(&s)) {
    return {{"kind", "line"}, {"from", point(l->from)}, {"to", point(l->to)}};
  }
  const auto& a = std::get<ArcSegment>(s);
  return {{"kind", "arc"},
          {"center", ordered_json::array({a.center.x(), a.center.y()})},
          {"radius", a.radius},
          {"start_angle", a.start_angle},
          {"sweep", a.sweep},
          {"z", ordered_json::array({a.z0, a.z1})}};
}

// Typed access that names the offending field.
class Reader {
public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(fmt::format("{}: {}: {}", source_, where, what));
  }
  const json& field(const json& obj, const char* key, const std::string& where) const {
    if (!obj.is_object()) fail(where, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(where.empty() ? key : where + "." + key, "missing");
    return *it;
  }
  double number(const json& v, const std::string& where) const {
    if (!v.is_number()) fail(where, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where, "not finite");
    return d;
  }
  double number(const json& obj, const char* key, const std::string& where) const {
    return number(field(obj, key, where), join(where, key));
  }
  Vec3 vec3(const json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != 3) fail(where, "expected [x, y, z]");
    return {number(v[0], where + "[0]"), number(v[1], where + "[1]"), number(v[2], where + "[2]")};
  }
  static std::string join(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }

private:
  std::string source_;
};

Segment segment_from_json(const Reader& r, const json& j, const std::string& where) {
  const json& kind = r.field(j, "kind", where);
  if (!kind.is_string()) r.fail(where + ".kind", "expected a string");
  const std::string k = kind.get<std::string>();
  if (k == "bezier") {
    const json& cps = r.field(j, "control_points", where);
    if (!cps.is_array() || cps.size() != 4) r.fail(where + ".control_points", "expected 4 points");
    CubicBezier c;
    for (std::size_t i = 0; i < 4; ++i) c.b[i] = r.vec3(cps[i], fmt::format("{}.control_points[{}]", where, i));
    return c;
  }
  if (k == "line") {
    return LineSegment{r.vec3(r.field(j, "from", where), where + ".from"),
                       r.vec3(r.field(j, "to", where), where + ".to")};
  }
  if (k == "arc") {
    ArcSegment a;
    const json& c = r.field(j, "center", where);
    if (!c.is_array() || c.size() != 2) r.fail(where + ".center", "expected [x, y]");
    a.center = {r.number(c[0], where + ".center[0]"), r.number(c[1], where + ".center[1]")};
    a.radius = r.number(j, "radius", where);
    if (a.radius <= 0.0) r.fail(where + ".radius", "must be positive");
    a.start_angle = r.number(j, "start_angle", where);
    a.sweep = r.number(j, "sweep", where);
    const json& z = r.field(j, "z", where);
    if (!z.is_array() || z.size() != 2) r.fail(where + ".z", "expected [z0, z1]");
    a.z0 = r.number(z[0], where + ".z[0]");
    a.z1 = r.number(z[1], where + ".z[1]");
    return a;
  }
  r.fail(where + ".kind", "unknown segment kind '" + k + "' (bezier, line or arc)");
}

}  // namespace

ordered_json to_json(const Solution& s) {
  ordered_json j;
  j["format"] = kSolutionFormat;
  j["solver"] = s.solver;
  j["parameters"] = ordered_json::parse(s.parameters_json);
  j["instance"] = s.instance;
  j["limits"] = {{"v_horiz", s.limits.v_horiz},
                 {"a_horiz", s.limits.a_horiz},
                 {"v_vert", s.limits.v_vert},
                 {"a_vert", s.limits.a_vert}};
  j["delta"] = s.delta;
  j["rho"] = s.rho ? ordered_json(*s.rho) : ordered_json(nullptr);
  j["seed"] = s.seed;
  j["sequence"] = s.sequence;
  j["waypoints"] = ordered_json::array();
  for (const auto& w : s.waypoints) j["waypoints"].push_back(point(w));
  j["path"] = ordered_json::array();
  for (const auto& seg : s.path.segments) j["path"].push_back(segment_json(seg));
  j["tte_s"] = s.tte_s;
  j["length_m"] = s.length_m;
  j["cpu_time_s"] = s.cpu_time_s;
  return j;
}

Solution solution_from_json(const json& j, const std::string& source) {
  const Reader r(source);
  Solution s;
  const json& format = r.field(j, "format", "");
  if (!format.is_string() || format.get<std::string>() != kSolutionFormat) {
    r.fail("format", fmt::format("expected \"{}\"", kSolutionFormat));
  }
  const json& solver = r.field(j, "solver", "");
  if (!solver.is_string()) r.fail("solver", "expected a string");
  s.solver = solver.get<std::string>();
  if (const auto it = j.find("parameters"); it != j.end()) {
    if (!it->is_object()) r.fail("parameters", "expected an object");
    s.parameters_json = it->dump();
  }
  if (const auto it = j.find("instance"); it != j.end() && !it->is_null()) {
    if (!it->is_string()) r.fail("instance", "expected a string");
    s.instance = it->get<std::string>();
  }
  const json& limits = r.field(j, "limits", "");
  s.limits = {r.number(limits, "v_horiz", "limits"), r.number(limits, "a_horiz", "limits"),
              r.number(limits, "v_vert", "limits"), r.number(limits, "a_vert", "limits")};
  try {
    s.limits.validate();
  } catch (const InputError& e) {
    r.fail("limits", e.what());
  }
  s.delta = r.number(j, "delta", "");
  if (s.delta < 0.0) r.fail("delta", "must not be negative");
  if (const auto it = j.find("rho"); it != j.end() && !it->is_null()) s.rho = r.number(*it, "rho");
  if (const auto it = j.find("seed"); it != j.end() && !it->is_null()) {
    if (!it->is_number_unsigned()) r.fail("seed", "expected a non-negative whole number");
    s.seed = it->get<std::uint64_t>();
  }
  if (const auto it = j.find("sequence"); it != j.end()) {
    if (!it->is_array()) r.fail("sequence", "expected an array of indices");
    for (std::size_t i = 0; i < it->size(); ++i) {
      if (!(*it)[i].is_number_unsigned()) r.fail(fmt::format("sequence[{}]", i), "expected an index");
      s.sequence.push_back((*it)[i].get<std::size_t>());
    }
  }
  if (const auto it = j.find("waypoints"); it != j.end()) {
    if (!it->is_array()) r.fail("waypoints", "expected an array of points");
    for (std::size_t i = 0; i < it->size(); ++i) s.waypoints.push_back(r.vec3((*it)[i], fmt::format("waypoints[{}]", i)));
  }
  const json& path = r.field(j, "path", "");
  if (!path.is_array() || path.empty()) r.fail("path", "expected a non-empty array of segments");
  for (std::size_t i = 0; i < path.size(); ++i) {
    s.path.segments.push_back(segment_from_json(r, path[i], fmt::format("path[{}]", i)));
  }
  auto optional_number = [&](const char* key) {
    const auto it = j.find(key);
    return it == j.end() || it->is_null() ? 0.0 : r.number(*it, key);
  };
  s.tte_s = optional_number("tte_s");
  s.length_m = optional_number("length_m");
  s.cpu_time_s = optional_number("cpu_time_s");
  return s;
}

Solution read_solution(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot open solution file", file));
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(fmt::format("{}: not valid JSON: {}", file, e.what()));
  }
  return solution_from_json(j, file);
}

void write_solution(const Solution& solution, const std::string& file) {
  std::ofstream out(file);
  if (!out) throw InputError(fmt::format("{}: cannot open for writing", file));
  out << to_json(solution).dump(2) << '\n';
  if (!out) throw InputError(fmt::format("{}: write failed", file));
}

}  // namespace survplan
