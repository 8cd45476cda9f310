#include "survplan/core/geo_instance.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "survplan/core/error.hpp"
#include "survplan/core/geodesy.hpp"
#include "survplan/core/numbers.hpp"

namespace survplan {
namespace {

using nlohmann::json;

std::string lower_trimmed(std::string s) {
  const auto hash = s.find('#');
  if (hash != std::string::npos) s.erase(hash);
  s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); }), s.end());
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::vector<std::string> split(const std::string& line, char by) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, by)) out.push_back(field);
  if (!line.empty() && line.back() == by) out.emplace_back();
  return out;
}

// The points as read: geographic positions, radii where given; the depot first.
struct GeoRows {
  std::vector<GeoPoint> points;
  std::vector<std::optional<double>> radii;
};

Instance to_instance(const GeoRows& rows, const std::string& source) {
  Instance instance;
  instance.name = std::filesystem::path(source).stem().string();
  const GeoOrigin origin{rows.points.front().latitude, rows.points.front().longitude, 0.0};
  const LocalFrame frame(origin);
  for (std::size_t i = 0; i < rows.points.size(); ++i)
    instance.locations.push_back({frame.to_local(rows.points[i]), rows.radii[i]});
  instance.origin = origin;
  return instance;
}

double finite(const json& v, const std::string& where, const char* what) {
  if (!v.is_number()) throw InputError(fmt::format("{}: {} must be a number", where, what));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw InputError(fmt::format("{}: {} is not a finite number", where, what));
  return x;
}

}  // namespace

bool is_geojson(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  return first != std::string::npos && text[first] == '{' && text.find("FeatureCollection") != std::string::npos;
}

bool is_geo_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::string t = lower_trimmed(line);
    if (t.empty()) continue;
    return t.rfind("lat,", 0) == 0 || t.rfind("latitude,", 0) == 0;
  }
  return false;
}

Instance parse_geojson(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text, nullptr, true, false);
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}: not valid JSON: {}", source, e.what()));
  }
  if (!doc.is_object() || doc.value("type", json()) != "FeatureCollection")
    throw InputError(fmt::format("{}: expected a GeoJSON FeatureCollection", source));
  if (const auto crs = doc.find("crs"); crs != doc.end() && !crs->is_null()) {
    const std::string name = crs->contains("properties") ? (*crs)["properties"].value("name", std::string()) : "";
    if (name.find("CRS84") == std::string::npos && name.find("4326") == std::string::npos)
      throw InputError(fmt::format("{}: its \"crs\" is not WGS84 longitude/latitude (found '{}'); survplan reads "
                                   "WGS84 positions only",
                                   source, name));
  }
  const auto features = doc.find("features");
  if (features == doc.end() || !features->is_array() || features->empty())
    throw InputError(fmt::format("{}: the FeatureCollection has no \"features\"", source));
  GeoRows depot, others;
  std::size_t depot_feature = 0;
  for (std::size_t i = 0; i < features->size(); ++i) {
    const json& f = (*features)[i];
    const std::string where = fmt::format("{}: feature {}", source, i + 1);
    if (!f.is_object()) throw InputError(fmt::format("{}: expected an object", where));
    const json& geometry = f.value("geometry", json());
    if (!geometry.is_object() || geometry.value("type", json()) != "Point")
      throw InputError(fmt::format("{}: its geometry must be a Point", where));
    const json& c = geometry.value("coordinates", json());
    if (!c.is_array() || c.size() < 2 || c.size() > 3)
      throw InputError(fmt::format("{}: a Point's coordinates are [longitude, latitude] or [longitude, latitude, "
                                   "altitude]",
                                   where));
    GeoPoint p{finite(c[1], where, "the latitude"), finite(c[0], where, "the longitude"),
               c.size() == 3 ? finite(c[2], where, "the altitude") : 0.0};
    check_geo_point(p.latitude, p.longitude, where);
    const json& props = f.value("properties", json::object());
    if (!props.is_object() && !props.is_null()) throw InputError(fmt::format("{}: \"properties\" must be an object", where));
    std::optional<double> radius;
    bool is_depot = false;
    if (props.is_object()) {
      if (const auto a = props.find("altitude"); a != props.end() && !a->is_null()) {
        const double alt = finite(*a, where, "\"altitude\"");
        if (c.size() == 3 && alt != p.altitude)
          throw InputError(fmt::format("{}: its \"altitude\" {} differs from its third coordinate {}", where, alt,
                                       p.altitude));
        p.altitude = alt;
      }
      if (const auto r = props.find("radius"); r != props.end() && !r->is_null()) {
        radius = finite(*r, where, "\"radius\"");
        if (*radius < 0.0) throw InputError(fmt::format("{}: negative \"radius\" {}", where, *radius));
      }
      if (const auto d = props.find("depot"); d != props.end() && !d->is_null()) {
        if (!d->is_boolean()) throw InputError(fmt::format("{}: \"depot\" must be true or false", where));
        is_depot = d->get<bool>();
      }
    }
    if (is_depot) {
      if (depot_feature)
        throw InputError(fmt::format("{}: a second depot (feature {} is one already)", where, depot_feature));
      depot_feature = i + 1;
      depot.points.push_back(p), depot.radii.push_back(radius);
    } else {
      others.points.push_back(p), others.radii.push_back(radius);
    }
  }
  if (!depot_feature)
    throw InputError(fmt::format("{}: no feature is the depot; mark one with \"depot\": true in its properties", source));
  depot.points.insert(depot.points.end(), others.points.begin(), others.points.end());
  depot.radii.insert(depot.radii.end(), others.radii.begin(), others.radii.end());
  return to_instance(depot, source);
}

Instance parse_geo_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0, columns = 0;
  GeoRows rows;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = lower_trimmed(line);
    if (t.empty()) continue;
    const std::string where = fmt::format("{}:{}", source, number);
    const std::vector<std::string> fields = split(t, ',');
    if (columns == 0) {  // the header
      static const std::vector<std::vector<std::string>> names{
          {"lat", "latitude"}, {"lon", "lng", "longitude"}, {"alt", "altitude"}, {"radius"}};
      if (fields.size() < 2 || fields.size() > 4)
        throw InputError(fmt::format("{}: expected the header lat,lon[,alt[,radius]]", where));
      for (std::size_t k = 0; k < fields.size(); ++k)
        if (std::find(names[k].begin(), names[k].end(), fields[k]) == names[k].end())
          throw InputError(fmt::format("{}: column {} of the header is '{}', expected '{}'", where, k + 1, fields[k],
                                       names[k].front()));
      columns = fields.size();
      continue;
    }
    if (fields.size() != columns)
      throw InputError(fmt::format("{}: {} values, the header has {} columns", where, fields.size(), columns));
    std::vector<double> v;
    for (const std::string& f : fields) v.push_back(parse_number(f, where));
    check_geo_point(v[0], v[1], where);
    rows.points.push_back({v[0], v[1], columns >= 3 ? v[2] : 0.0});
    std::optional<double> radius;
    if (columns == 4) {
      if (v[3] < 0.0) throw InputError(fmt::format("{}: negative sensing radius {}", where, v[3]));
      radius = v[3];
    }
    rows.radii.push_back(radius);
  }
  if (rows.points.empty()) throw InputError(fmt::format("{}: a header and no locations", source));
  return to_instance(rows, source);
}

}  // namespace survplan
