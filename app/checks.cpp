// The command line's range checks, with messages that state the range as a user would write it.
#include <fmt/format.h>

#include "commands.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/geo_origin.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan::app {
namespace {

CLI::Validator number_check(std::string description, std::function<bool(double)> ok) {
  return CLI::Validator(
      [description, ok](std::string& text) -> std::string {
        double v = 0.0;
        try {
          v = parse_number(text, "value");
        } catch (const InputError&) {
          return fmt::format("expected {}, got '{}'", description, text);
        }
        return ok(v) ? std::string() : fmt::format("expected {}, got '{}'", description, text);
      },
      description);
}

}  // namespace

CLI::Validator non_negative() {
  return number_check("a number >= 0", [](double v) { return v >= 0.0; });
}

CLI::Validator positive() {
  return number_check("a number > 0", [](double v) { return v > 0.0; });
}

CLI::Validator within(double lo, double hi) {
  return number_check(fmt::format("a number in [{}, {}]", format_number(lo), format_number(hi)),
                      [lo, hi](double v) { return v >= lo && v <= hi; });
}

CLI::Validator whole_within(long long lo, long long hi) {
  return number_check(fmt::format("a whole number in [{}, {}]", lo, hi), [lo, hi](double v) {
    return v == static_cast<double>(static_cast<long long>(v)) && v >= static_cast<double>(lo) &&
           v <= static_cast<double>(hi);
  });
}

std::vector<std::size_t> parse_rows(const std::string& text, const std::string& what) {
  std::vector<std::size_t> rows;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    rows.push_back(static_cast<std::size_t>(parse_unsigned(item, what)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return rows;
}

// "LAT,LON" or "LAT,LON,HEIGHT": the depot's position, HEIGHT its height above the WGS84 ellipsoid.
GeoOrigin parse_origin(const std::string& text) {
  std::vector<double> v;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    v.push_back(parse_number(text.substr(start, comma - start), "--origin"));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != 2 && v.size() != 3) throw InputError(fmt::format("--origin '{}': expected LAT,LON[,HEIGHT]", text));
  check_geo_point(v[0], v[1], "--origin");
  if (v.size() == 3) check_height(v[2], "--origin");
  return {v[0], v[1], v.size() == 3 ? std::optional<double>(v[2]) : std::nullopt};
}

}  // namespace survplan::app
