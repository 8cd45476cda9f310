#include "survplan/formats/solution_file.hpp"

#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "survplan/system/files.hpp"
#include "survplan/model/input_limits.hpp"
#include "survplan/system/error.hpp"
#include "survplan/formats/json_fields.hpp"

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

// A point within the coordinate range the model supports (input_limits.hpp).
void check_point(const JsonFields& r, const Vec3& p, const std::string& where) {
  if (p.cwiseAbs().maxCoeff() > kMaxCoordinate)
    r.fail(where, fmt::format("a coordinate beyond +-{:g} m, the range the model supports", kMaxCoordinate));
}

void check_segment(const JsonFields& r, const Segment& s, const std::string& where) {
  if (const auto* c = std::get_if<CubicBezier>(&s)) {
    for (std::size_t i = 0; i < 4; ++i) check_point(r, c->b[i], fmt::format("{}.control_points[{}]", where, i));
  } else if (const auto* l = std::get_if<LineSegment>(&s)) {
    check_point(r, l->from, where + ".from");
    check_point(r, l->to, where + ".to");
  } else {
    const auto& a = std::get<ArcSegment>(s);
    check_point(r, Vec3(a.center.x(), a.center.y(), a.z0), where + ".center");
    check_point(r, Vec3(a.radius, 0.0, a.z1), where + ".radius");
    if (std::abs(a.sweep) > kMaxArcSweep)
      r.fail(where + ".sweep", fmt::format("|sweep| {} beyond the {:g} rad the model supports", a.sweep, kMaxArcSweep));
  }
}

Segment segment_from_json(const JsonFields& r, const json& j, const std::string& where) {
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
    a.radius = r.number(r.field(j, "radius", where), where + ".radius");
    if (a.radius <= 0.0) r.fail(where + ".radius", "must be positive");
    a.start_angle = r.number(r.field(j, "start_angle", where), where + ".start_angle");
    a.sweep = r.number(r.field(j, "sweep", where), where + ".sweep");
    const json& z = r.field(j, "z", where);
    if (!z.is_array() || z.size() != 2) r.fail(where + ".z", "expected [z0, z1]");
    a.z0 = r.number(z[0], where + ".z[0]");
    a.z1 = r.number(z[1], where + ".z[1]");
    return a;
  }
  r.fail(where + ".kind", "unknown segment kind '" + k + "' (bezier, line or arc)");
}

}  // namespace

void write_header(const Solution& s, ordered_json& j) {
  // What the reader refuses is never written: a file every command would then reject.
  if (!(s.delta >= 0.0 && s.delta <= kMaxRadius))
    throw InputError(fmt::format("a solution's delta must lie within [0, {:g}] m, got {}", kMaxRadius, s.delta));
  s.limits.validate();
  j["solver"] = s.solver;
  j["parameters"] = ordered_json::parse(s.parameters_json);
  j["instance"] = s.instance;
  j["limits"] = {{"v_horiz", s.limits.v_horiz},
                 {"a_horiz", s.limits.a_horiz},
                 {"v_vert", s.limits.v_vert},
                 {"a_vert", s.limits.a_vert}};
  j["delta"] = s.delta;
  j["seed"] = s.seed;
  if (s.origin)
    j["origin"] = {{"latitude", s.origin->latitude}, {"longitude", s.origin->longitude}, {"height_m", s.origin->height ? ordered_json(*s.origin->height) : ordered_json(nullptr)}};
}

void write_route(const Solution& s, ordered_json& j) {
  for (const auto& [name, value] : {std::pair{"tte_s", s.tte_s}, std::pair{"length_m", s.length_m}})
    if (!(value >= 0.0 && std::isfinite(value)))
      throw InputError(fmt::format("a solution's {} must be a finite number >= 0, got {}", name, value));
  j["sequence"] = s.sequence;
  j["waypoints"] = ordered_json::array();
  for (const auto& w : s.waypoints) j["waypoints"].push_back(point(w));
  j["path"] = ordered_json::array();
  for (const auto& seg : s.path.segments) j["path"].push_back(segment_json(seg));
  j["tte_s"] = s.tte_s;
  j["length_m"] = s.length_m;
  if (s.energy_wh) {
    if (!(*s.energy_wh >= 0.0 && std::isfinite(*s.energy_wh)))
      throw InputError(fmt::format("a solution's energy_wh must be a finite number >= 0, got {}", *s.energy_wh));
    j["energy_wh"] = *s.energy_wh;
  }
}

ordered_json to_json(const Solution& s) {
  ordered_json j;
  j["format"] = kSolutionFormat;
  write_header(s, j);
  write_route(s, j);
  j["cpu_time_s"] = s.cpu_time_s;
  return j;
}

void read_header(const JsonFields& r, const json& j, Solution& s) {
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
  const auto limit = [&](const char* key) { return r.number(r.field(limits, key, "limits"), JsonFields::join("limits", key)); };
  s.limits = {limit("v_horiz"), limit("a_horiz"), limit("v_vert"), limit("a_vert")};
  try {
    s.limits.validate();
  } catch (const InputError& e) {
    r.fail("limits", e.what());
  }
  s.delta = r.number(r.field(j, "delta", ""), "delta");
  if (s.delta < 0.0) r.fail("delta", "must not be negative");
  if (s.delta > kMaxRadius) r.fail("delta", fmt::format("beyond the {:g} m the model supports", kMaxRadius));
  // Files before rho became an ordinary parameter held it twice, also as a field of its own: fold it in.
  if (const auto it = j.find("rho"); it != j.end() && !it->is_null()) {
    const double rho = r.positive(*it, "rho");
    json params = json::parse(s.parameters_json);
    if (!params.contains("rho")) params["rho"] = rho;
    s.parameters_json = params.dump();
  }
  if (const auto it = j.find("seed"); it != j.end() && !it->is_null()) {
    if (!it->is_number_unsigned()) r.fail("seed", "expected a non-negative whole number");
    s.seed = it->get<std::uint64_t>();
  }
  if (const auto it = j.find("origin"); it != j.end() && !it->is_null()) {
    const auto part = [&](const char* key) { return r.number(r.field(*it, key, "origin"), JsonFields::join("origin", key)); };
    GeoOrigin o{part("latitude"), part("longitude"), std::nullopt};
    if (const auto h = it->find("height_m"); it->is_object() && h != it->end() && !h->is_null())
      o.height = r.number(*h, "origin.height_m");
    try {
      check_geo_point(o.latitude, o.longitude, "origin");
      if (o.height) check_height(*o.height, "origin.height_m");
    } catch (const InputError& e) {
      r.fail("origin", e.what());
    }
    s.origin = o;
  }
}

double optional_number(const JsonFields& r, const json& j, const std::string& where, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return 0.0;
  const double value = r.number(*it, JsonFields::join(where, key));
  if (value < 0.0) r.fail(JsonFields::join(where, key), fmt::format("expected a number >= 0, got {}", value));
  return value;
}

void read_route(const JsonFields& r, const json& j, const std::string& where, Solution& s, bool allow_empty_path) {
  const auto at = [&](const std::string& key) { return JsonFields::join(where, key); };
  if (const auto it = j.find("sequence"); it != j.end()) {
    if (!it->is_array()) r.fail(at("sequence"), "expected an array of indices");
    for (std::size_t i = 0; i < it->size(); ++i) {
      if (!(*it)[i].is_number_unsigned()) r.fail(fmt::format("{}[{}]", at("sequence"), i), "expected an index");
      s.sequence.push_back((*it)[i].get<std::size_t>());
    }
  }
  if (const auto it = j.find("waypoints"); it != j.end()) {
    if (!it->is_array()) r.fail(at("waypoints"), "expected an array of points");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string w = fmt::format("{}[{}]", at("waypoints"), i);
      s.waypoints.push_back(r.vec3((*it)[i], w));
      check_point(r, s.waypoints.back(), w);
    }
  }
  const json& path = r.field(j, "path", where);
  if (!path.is_array() || (path.empty() && !allow_empty_path))
    r.fail(at("path"), allow_empty_path ? "expected an array of segments" : "expected a non-empty array of segments");
  if (path.size() > kMaxSegments)
    r.fail(at("path"), fmt::format("{} segments, more than the {} the model supports", path.size(), kMaxSegments));
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string w = fmt::format("{}[{}]", at("path"), i);
    s.path.segments.push_back(segment_from_json(r, path[i], w));
    check_segment(r, s.path.segments.back(), w);
  }
  s.tte_s = optional_number(r, j, where, "tte_s");
  s.length_m = optional_number(r, j, where, "length_m");
  if (j.contains("energy_wh") && !j["energy_wh"].is_null()) s.energy_wh = optional_number(r, j, where, "energy_wh");
}

Solution solution_from_json(const json& j, const std::string& source) {
  const JsonFields r(source);
  Solution s;
  const json& format = r.field(j, "format", "");
  if (!format.is_string() || format.get<std::string>() != kSolutionFormat) {
    r.fail("format", fmt::format("expected \"{}\"", kSolutionFormat));
  }
  read_header(r, j, s);
  read_route(r, j, "", s, false);
  s.cpu_time_s = optional_number(r, j, "", "cpu_time_s");
  return s;
}

Solution read_solution(const std::string& file) {
  return solution_from_json(JsonFields(file).parse(read_text_file(file, "the solution file")), file);
}

void write_solution(const Solution& solution, const std::string& file) {
  // What read_solution refuses is never written (issue #35: Solution(Path()) from Python wrote such a file).
  if (solution.path.empty()) throw InputError(fmt::format("{}: a solution without a path is not written", file));
  write_file_atomically(file, to_json(solution).dump(2) + "\n");
}

}  // namespace survplan
