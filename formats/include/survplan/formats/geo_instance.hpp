#pragma once
// Instances on a map (docs/field.md): GeoJSON (a FeatureCollection of Points, one with "depot": true, optional
// "radius" [m] and "altitude" [m above the take-off point] properties, or the altitude as a Point's third
// coordinate) and CSV with a header `lat,lon[,alt[,radius]]`, the depot first. Both are converted into the local
// frame at the depot (geodesy.hpp) and keep that origin. read_instance() recognises them; these parse the text.
#include <string>

#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"

namespace survplan {

/// True when `text` looks like a GeoJSON object, or like a CSV whose first line is a lat,lon header.
bool is_geojson(const std::string& text);
bool is_geo_csv(const std::string& text);

/// Throw InputError naming `source`, the feature (GeoJSON, counted from 1) or the line (CSV), and what is wrong:
/// a coordinate out of range or not a number, no depot or two, a geometry that is not a Point, a CRS other than
/// WGS84's.
Instance parse_geojson(const std::string& text, const std::string& source);
Instance parse_geo_csv(const std::string& text, const std::string& source);

}  // namespace survplan
