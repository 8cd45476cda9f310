#include "survplan/formats/geo_instance.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "survplan/system/error.hpp"
#include "survplan/geodesy/geodesy.hpp"
#include "survplan/geodesy/geoid.hpp"
#include "survplan/formats/json_fields.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan {
namespace {

using nlohmann::json;

constexpr std::string_view kBom = "\xEF\xBB\xBF";  // what spreadsheets write before a UTF-8 CSV

std::string without_bom(const std::string& text) {
  return text.rfind(kBom, 0) == 0 ? text.substr(kBom.size()) : text;
}

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// A line without its comment, trimmed.
std::string content(const std::string& line) { return trimmed(line.substr(0, line.find('#'))); }

std::vector<std::string> split(const std::string& line, char by) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, by)) out.push_back(trimmed(field));
  if (!line.empty() && line.back() == by) out.emplace_back();
  return out;
}

// How a row gives its height: above the take-off point (survplan's altitude), above the WGS84 ellipsoid (RFC 7946's
// third coordinate, a CSV `height`), or above mean sea level (a CSV `amsl`, through the geoid).
enum class Datum { takeoff, ellipsoid, sea_level };

// The points as read, the depot first: geographic position, height in its datum, radius where given, and where
// each came from (for messages).
struct GeoRows {
  std::vector<GeoPoint> points;  // altitude: the height in `datum` (0 when none was given)
  std::vector<std::optional<double>> radii;
  std::vector<std::string> where;
  std::vector<std::optional<double>> altitudes;  // GeoJSON's "altitude" properties [m above the take-off point]
  Datum datum = Datum::takeoff;
  double depot_altitude = 0.0;  // where the tour starts above the take-off point (heights: the ground is below it)
};

// Converts the rows into the local frame at the depot (geodesy.hpp): z above the take-off point. An ellipsoidal or
// sea-level height becomes the origin's ellipsoidal height, every altitude relative to it.
Instance to_instance(GeoRows rows, const std::string& source) {
  Instance instance;
  instance.name = std::filesystem::path(source).stem().string();
  GeoOrigin origin{rows.points.front().latitude, rows.points.front().longitude, std::nullopt};
  if (rows.datum == Datum::sea_level)
    for (std::size_t i = 0; i < rows.points.size(); ++i)
      rows.points[i].altitude = ellipsoidal_height_of_amsl(rows.points[i].latitude, rows.points[i].longitude,
                                                           rows.points[i].altitude, rows.where[i] + "'s amsl");
  if (rows.datum != Datum::takeoff) {  // the take-off point is the ground below the depot
    const double h0 = rows.points.front().altitude - rows.depot_altitude;
    check_height(h0, rows.where.front() + " (the depot's take-off point)");
    origin.height = h0;
    for (GeoPoint& p : rows.points) p.altitude -= h0;
  }
  const LocalFrame frame(origin);
  for (std::size_t i = 0; i < rows.points.size(); ++i)
    instance.locations.push_back({frame.to_local(rows.points[i], rows.where[i]), rows.radii[i]});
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
  const std::string t = without_bom(text);
  const auto first = t.find_first_not_of(" \t\r\n");
  return first != std::string::npos && (t[first] == '{' || t[first] == '[');
}

bool is_geo_csv(const std::string& text) {
  std::istringstream in(without_bom(text));
  std::string line;
  while (std::getline(in, line)) {
    const std::string t = lower(content(line));
    if (t.empty()) continue;
    const std::vector<std::string> names = split(t, ',');
    const auto named = [&](std::initializer_list<const char*> words) {
      return std::any_of(names.begin(), names.end(), [&](const std::string& n) {
        return std::any_of(words.begin(), words.end(), [&](const char* w) { return n == w; });
      });
    };
    return names.size() >= 2 && named({"lat", "latitude"}) && named({"lon", "lng", "longitude"});
  }
  return false;
}

Instance parse_geojson(const std::string& text, const std::string& source) {
  // JsonFields caps the size and the nesting before the document is built (a deep "properties" crashed it).
  const json doc = JsonFields(source).parse(without_bom(text));
  if (!doc.is_object())
    throw InputError(fmt::format("{}: a GeoJSON text is an object (a FeatureCollection or a Feature), not {}", source,
                                 doc.type_name()));
  const json type = doc.value("type", json());
  if (!type.is_string())
    throw InputError(fmt::format("{}: a GeoJSON object needs a \"type\" (\"FeatureCollection\")", source));
  const std::string kind = type.get<std::string>();
  if (kind != "FeatureCollection" && kind != "Feature")
    throw InputError(fmt::format("{}: \"type\" is \"{}\"; survplan reads a \"FeatureCollection\" of Points (GeoJSON's "
                                 "type names are case-sensitive, RFC 7946 section 7)",
                                 source, kind));
  if (const auto crs = doc.find("crs"); crs != doc.end() && !crs->is_null()) {
    const json* props = crs->is_object() && crs->contains("properties") ? &(*crs)["properties"] : nullptr;
    const json name = props && props->is_object() ? props->value("name", json()) : json();
    const std::string text_name = name.is_string() ? name.get<std::string>() : std::string();
    if (text_name.find("CRS84") == std::string::npos && text_name.find("4326") == std::string::npos)
      throw InputError(fmt::format("{}: its \"crs\" is not WGS84 longitude/latitude (found '{}'); survplan reads "
                                   "WGS84 positions only",
                                   source, text_name.empty() ? crs->dump().substr(0, 60) : text_name));
  }
  json features;
  if (kind == "Feature") {
    features = json::array({doc});
  } else {
    const auto f = doc.find("features");
    if (f == doc.end() || !f->is_array() || f->empty())
      throw InputError(fmt::format("{}: the FeatureCollection has no \"features\"", source));
    features = *f;
  }
  GeoRows depot, others;
  depot.datum = others.datum = Datum::ellipsoid;
  std::size_t depot_feature = 0, with_height = 0;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const json& f = features[i];
    const std::string where = fmt::format("{}: feature {}", source, i + 1);
    if (!f.is_object() || f.value("type", json()) != "Feature")
      throw InputError(fmt::format("{}: expected an object of \"type\": \"Feature\"", where));
    const json& geometry = f.value("geometry", json());
    if (!geometry.is_object() || geometry.value("type", json()) != "Point")
      throw InputError(fmt::format("{}: its geometry must be a Point", where));
    const json& c = geometry.value("coordinates", json());
    if (!c.is_array() || c.size() < 2 || c.size() > 3)
      throw InputError(fmt::format("{}: a Point's coordinates are [longitude, latitude] or [longitude, latitude, "
                                   "height above the WGS84 ellipsoid]",
                                   where));
    GeoPoint p{finite(c[1], where, "the latitude"), finite(c[0], where, "the longitude"),
               c.size() == 3 ? finite(c[2], where, "the height") : 0.0};
    check_geo_point(p.latitude, p.longitude, where);
    with_height += c.size() == 3;
    const json& props = f.value("properties", json::object());
    if (!props.is_object() && !props.is_null()) throw InputError(fmt::format("{}: \"properties\" must be an object", where));
    std::optional<double> radius, altitude;
    bool is_depot = false;
    if (props.is_object()) {
      if (const auto a = props.find("altitude"); a != props.end() && !a->is_null())
        altitude = finite(*a, where, "\"altitude\"");
      if (const auto r = props.find("radius"); r != props.end() && !r->is_null()) {
        radius = finite(*r, where, "\"radius\"");
        if (*radius < 0.0) throw InputError(fmt::format("{}: negative \"radius\" {}", where, *radius));
      }
      if (const auto d = props.find("depot"); d != props.end() && !d->is_null()) {
        if (!d->is_boolean()) throw InputError(fmt::format("{}: \"depot\" must be true or false", where));
        is_depot = d->get<bool>();
      }
    }
    GeoRows& to = is_depot ? depot : others;
    if (is_depot) {
      if (depot_feature)
        throw InputError(fmt::format("{}: a second depot (feature {} is one already)", where, depot_feature));
      depot_feature = i + 1;
    }
    to.points.push_back(p), to.radii.push_back(radius), to.where.push_back(where), to.altitudes.push_back(altitude);
  }
  if (!depot_feature)
    throw InputError(fmt::format("{}: no feature is the depot; mark one with \"depot\": true in its properties", source));
  if (with_height != 0 && with_height != features.size())
    throw InputError(fmt::format("{}: {} of {} Points have a height (a third coordinate): give all or none; GeoJSON "
                                 "heights are above the WGS84 ellipsoid (RFC 7946 section 3.1.1)",
                                 source, with_height, features.size()));
  depot.points.insert(depot.points.end(), others.points.begin(), others.points.end());
  depot.radii.insert(depot.radii.end(), others.radii.begin(), others.radii.end());
  depot.where.insert(depot.where.end(), others.where.begin(), others.where.end());
  depot.altitudes.insert(depot.altitudes.end(), others.altitudes.begin(), others.altitudes.end());
  // The "altitude" properties: above the take-off point. Without heights they are the altitudes; with them they
  // must agree with the height above the depot's.
  const std::vector<std::optional<double>>& altitudes = depot.altitudes;
  if (with_height == 0) {
    depot.datum = Datum::takeoff;
    for (std::size_t i = 0; i < altitudes.size(); ++i) depot.points[i].altitude = altitudes[i].value_or(0.0);
  } else {
    // The depot's "altitude" says how far above its take-off point (the ground) it is; its height is its own.
    depot.depot_altitude = altitudes.front().value_or(0.0);
    const double ground = depot.points.front().altitude - depot.depot_altitude;
    for (std::size_t i = 0; i < altitudes.size(); ++i) {
      const double above = depot.points[i].altitude - ground;
      if (altitudes[i] && std::abs(*altitudes[i] - above) > 1e-3)
        throw InputError(fmt::format("{}: its \"altitude\" {} m above the take-off point differs from its height's "
                                     "{} m above the take-off point's",
                                     depot.where[i], *altitudes[i], above));
    }
  }
  return to_instance(depot, source);
}

Instance parse_geo_csv(const std::string& text, const std::string& source) {
  std::istringstream in(without_bom(text));
  std::string line;
  std::size_t number = 0;
  GeoRows rows;
  // The columns by name, in any order: lat, lon, and optionally one height (alt: above the take-off point; height:
  // above the WGS84 ellipsoid; amsl: above mean sea level) and radius.
  int lat = -1, lon = -1, height = -1, radius = -1;
  std::size_t columns = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = content(line);
    if (t.empty()) continue;
    const std::string where = fmt::format("{}:{}", source, number);
    const std::vector<std::string> fields = split(t, ',');
    if (columns == 0) {  // the header
      for (std::size_t k = 0; k < fields.size(); ++k) {
        const std::string n = lower(fields[k]);
        const auto take = [&](int& column, Datum datum, bool is_height) {
          if (column >= 0)
            throw InputError(fmt::format("{}: column {} '{}' repeats column {}", where, k + 1, fields[k], column + 1));
          column = static_cast<int>(k);
          if (is_height) rows.datum = datum;
        };
        if (n == "lat" || n == "latitude") take(lat, Datum::takeoff, false);
        else if (n == "lon" || n == "lng" || n == "longitude") take(lon, Datum::takeoff, false);
        else if (n == "alt" || n == "altitude") take(height, Datum::takeoff, true);
        else if (n == "height" || n == "ellipsoidal_height") take(height, Datum::ellipsoid, true);
        else if (n == "amsl" || n == "msl") take(height, Datum::sea_level, true);
        else if (n == "radius") take(radius, Datum::takeoff, false);
        else
          throw InputError(fmt::format("{}: column {} of the header is '{}'; the columns are lat, lon and optionally "
                                       "one of alt (m above the take-off point), height (m above the WGS84 "
                                       "ellipsoid) or amsl (m above mean sea level), and radius",
                                       where, k + 1, fields[k]));
      }
      if (lat < 0 || lon < 0) throw InputError(fmt::format("{}: the header needs a lat and a lon column", where));
      columns = fields.size();
      continue;
    }
    if (fields.size() != columns)
      throw InputError(fmt::format("{}: {} values, the header has {} columns", where, fields.size(), columns));
    std::vector<double> v;
    for (std::size_t k = 0; k < fields.size(); ++k) v.push_back(parse_number(fields[k], fmt::format("{} column {}", where, k + 1)));
    const auto col = [&](int c) { return v[static_cast<std::size_t>(c)]; };
    check_geo_point(col(lat), col(lon), where);
    rows.points.push_back({col(lat), col(lon), height >= 0 ? col(height) : 0.0});
    std::optional<double> r;
    if (radius >= 0) {
      if (col(radius) < 0.0) throw InputError(fmt::format("{}: negative sensing radius {}", where, col(radius)));
      r = col(radius);
    }
    rows.radii.push_back(r);
    rows.where.push_back(where);
  }
  if (rows.points.empty()) throw InputError(fmt::format("{}: a header and no locations", source));
  return to_instance(rows, source);
}

}  // namespace survplan
