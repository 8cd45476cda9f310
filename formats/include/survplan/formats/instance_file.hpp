#pragma once
// The instance files: survplan's text format, TSPLIB, the CETSP benchmark's, and the maps of geo_instance.hpp.
#include <string>

#include "survplan/model/instance.hpp"

namespace survplan {

/// Reads the text format (`x y [z [radius]]` per line, `#` comments, depot first) or, when the file holds a
/// NODE_COORD_SECTION, TSPLIB (EUC_2D, EUC_3D); when it holds a "//Depot is X, Y, Z" or "//Depot: X, Y, Z" line, the CETSP benchmark
/// format (`x y z radius demand`, `//` comments; the depot becomes location 0 with radius 0); GeoJSON and lat,lon CSV
/// (geo_instance.hpp). The text format keeps a geodetic origin in a `# geodetic origin: LAT LON HEIGHT` comment.
/// Throws InputError naming file, line and what is wrong.
Instance read_instance(const std::string& path);
/// Parses the text format from a string; `source` names it in error messages.
Instance parse_instance(const std::string& text, const std::string& source);
/// Writes the text format; a location's radius is written only where it has its own, the origin as its comment.
void write_instance(const Instance& instance, const std::string& path, const std::string& comment = {});

}  // namespace survplan
