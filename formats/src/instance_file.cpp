#include "survplan/formats/instance_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/formats/geo_instance.hpp"
#include "survplan/model/input_limits.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// Whitespace-separated finite numbers of one line; names the bad token.
std::vector<double> numbers(const std::string& line, const std::string& where) {
  std::vector<double> out;
  std::istringstream in(line);
  std::string token;
  while (in >> token) {
    out.push_back(parse_number(token, where));
  }
  return out;
}

bool is_tsplib(const std::string& text) { return text.find("NODE_COORD_SECTION") != std::string::npos; }

// The CETSP benchmark files (Mennell 2009) carry their depot in a comment line: "//Depot is X, Y, Z" in the 2D
// files, "//Depot: X, Y, Z" in the team and bonus ones.
constexpr const char* kCetspDepots[] = {"//Depot is", "//Depot:"};
bool is_cetsp(const std::string& text) {
  for (const char* d : kCetspDepots)
    if (text.find(d) != std::string::npos) return true;
  return false;
}
// The length of the depot comment's prefix `t` starts with, or 0.
std::size_t cetsp_depot_prefix(const std::string& t) {
  for (const char* d : kCetspDepots)
    if (t.rfind(d, 0) == 0) return std::string(d).size();
  return 0;
}

// `//` comments, `x y z radius demand` per location (the demand ignored), the depot in its comment; the depot
// becomes location 0 with radius 0.
Instance parse_cetsp(const std::string& text, const std::string& source) {
  Instance instance;
  instance.name = std::filesystem::path(source).stem().string();
  instance.locations.push_back({Vec3::Zero(), 0.0});
  bool depot = false;
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    const std::string where = fmt::format("{}:{}", source, number);
    if (const std::size_t prefix = cetsp_depot_prefix(t); prefix > 0) {
      if (depot) throw InputError(fmt::format("{}: a second depot line", where));
      std::string coords = t.substr(prefix);
      for (char& c : coords)
        if (c == ',') c = ' ';
      const auto v = numbers(coords, where);
      if (v.size() != 3) throw InputError(fmt::format("{}: expected the depot as 'X, Y, Z', found {} numbers", where, v.size()));
      instance.locations.front().position = Vec3(v[0], v[1], v[2]);
      depot = true;
      continue;
    }
    if (t.empty() || t.rfind("//", 0) == 0) continue;
    const auto v = numbers(t, where);
    if (v.size() != 5)
      throw InputError(fmt::format("{}: expected 5 columns (x y z radius demand), found {}", where, v.size()));
    if (v[3] < 0.0) throw InputError(fmt::format("{}: negative radius {}", where, v[3]));
    instance.locations.push_back({Vec3(v[0], v[1], v[2]), v[3]});
  }
  return instance;
}

Instance parse_tsplib(const std::string& text, const std::string& source) {
  Instance instance;
  instance.name = std::filesystem::path(source).stem().string();
  std::istringstream in(text);
  std::string line, type;
  std::size_t number = 0, dimension = 0;
  bool coords = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    const std::string where = fmt::format("{}:{}", source, number);
    if (t.empty()) continue;
    if (t == "EOF") break;
    if (!coords) {
      if (t == "NODE_COORD_SECTION") {
        if (type != "EUC_2D" && type != "EUC_3D") {
          throw InputError(fmt::format("{}: EDGE_WEIGHT_TYPE '{}' is not supported (EUC_2D or EUC_3D)", where, type));
        }
        coords = true;
        continue;
      }
      const auto colon = t.find(':');
      if (colon == std::string::npos) continue;
      const std::string key = trim(t.substr(0, colon)), value = trim(t.substr(colon + 1));
      if (key == "NAME") instance.name = value;
      if (key == "EDGE_WEIGHT_TYPE") type = value;
      if (key == "DIMENSION") {
        const auto v = numbers(value, where);
        if (v.size() != 1 || v[0] < 1 || v[0] != std::floor(v[0]) || v[0] > static_cast<double>(kMaxLocations)) {
          throw InputError(fmt::format("{}: DIMENSION must be a whole number from 1 to {}", where, kMaxLocations));
        }
        dimension = static_cast<std::size_t>(v[0]);
      }
      continue;
    }
    const auto v = numbers(t, where);
    const std::size_t expected = type == "EUC_3D" ? 4 : 3;
    if (v.size() != expected) {
      throw InputError(fmt::format("{}: expected {} columns (index x y{}), found {}", where, expected,
                                   expected == 4 ? " z" : "", v.size()));
    }
    instance.locations.push_back({Vec3(v[1], v[2], expected == 4 ? v[3] : 0.0), std::nullopt});
  }
  if (!coords) throw InputError(fmt::format("{}: no NODE_COORD_SECTION", source));
  if (dimension != 0 && dimension != instance.size()) {
    throw InputError(fmt::format("{}: DIMENSION is {} but {} nodes are listed", source, dimension, instance.size()));
  }
  return instance;
}

constexpr const char* kOriginComment = "geodetic origin:";

Instance parse_text(const std::string& text, const std::string& source) {
  Instance instance;
  instance.name = std::filesystem::path(source).stem().string();
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    const std::string where = fmt::format("{}:{}", source, number);
    if (hash != std::string::npos) {
      const std::string comment = trim(line.substr(hash + 1));
      if (comment.rfind(kOriginComment, 0) == 0) {
        const auto v = numbers(comment.substr(std::string(kOriginComment).size()), where);
        if (v.size() != 2 && v.size() != 3)
          throw InputError(fmt::format("{}: expected '# {} LAT LON [HEIGHT]'", where, kOriginComment));
        check_geo_point(v[0], v[1], where);
        if (v.size() == 3) check_height(v[2], where);
        if (instance.origin) throw InputError(fmt::format("{}: a second geodetic origin", where));
        instance.origin = GeoOrigin{v[0], v[1], v.size() == 3 ? std::optional<double>(v[2]) : std::nullopt};
      }
    }
    const std::string t = trim(hash == std::string::npos ? line : line.substr(0, hash));
    if (t.empty()) continue;
    const auto v = numbers(t, where);
    if (v.size() < 2 || v.size() > 4) {
      throw InputError(fmt::format("{}: expected 2 to 4 columns (x y [z [radius]]), found {}", where, v.size()));
    }
    Location loc{Vec3(v[0], v[1], v.size() >= 3 ? v[2] : 0.0), std::nullopt};
    if (v.size() == 4) {
      if (v[3] < 0.0) throw InputError(fmt::format("{}: negative sensing radius {}", where, v[3]));
      loc.radius = v[3];
    }
    instance.locations.push_back(loc);
  }
  return instance;
}

}  // namespace

Instance parse_instance(const std::string& file_text, const std::string& source) {
  // A UTF-8 byte order mark (what some Windows editors put first) is no part of any format: "got '\xEF\xBB\xBF0'".
  const bool bom = file_text.starts_with("\xEF\xBB\xBF");
  const std::string stripped = bom ? file_text.substr(3) : std::string();
  const std::string& text = bom ? stripped : file_text;
  // GeoJSON first: a JSON object never is one of the text formats, but its strings may hold their keywords.
  Instance instance = is_geojson(text)   ? parse_geojson(text, source)
                      : is_tsplib(text)  ? parse_tsplib(text, source)
                      : is_cetsp(text)   ? parse_cetsp(text, source)
                      : is_geo_csv(text) ? parse_geo_csv(text, source)
                                         : parse_text(text, source);
  check_instance(instance, source);
  return instance;
}

Instance read_instance(const std::string& path) {
  return parse_instance(read_text_file(path, "the instance file"), path);
}

void write_instance(const Instance& instance, const std::string& path, const std::string& comment) {
  std::string out;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    std::string line;
    while (std::getline(lines, line)) out += "# " + line + '\n';
  }
  if (instance.origin)
    out += fmt::format("# {} {:.10f} {:.10f}{}\n", kOriginComment, instance.origin->latitude, instance.origin->longitude,
                       instance.origin->height ? fmt::format(" {:.4f}", *instance.origin->height) : "");
  for (const auto& l : instance.locations) {
    out += fmt::format("{:.10g} {:.10g} {:.10g}", l.position.x(), l.position.y(), l.position.z());
    if (l.radius) out += fmt::format(" {:.10g}", *l.radius);
    out += '\n';
  }
  write_file_atomically(path, out);
}

}  // namespace survplan
