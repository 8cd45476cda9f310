#pragma once
// The solution file: JSON, "format": "survplan-solution/1". What a solver returns and what evaluate/verify read.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "survplan/core/geodesy.hpp"
#include "survplan/core/limits.hpp"
#include "survplan/core/path.hpp"

namespace survplan {

inline constexpr const char* kSolutionFormat = "survplan-solution/1";

struct Solution {
  std::string solver;
  std::string parameters_json = "{}";  ///< the solver's parameters (rho among them), a JSON object kept as text
  std::string instance;                ///< the instance file it was solved on
  VehicleLimits limits;
  double delta = 0.0;
  std::uint64_t seed = 0;
  std::optional<GeoOrigin> origin;    ///< the instance's, when it was read from a map: the frame's place on Earth
  std::vector<std::size_t> sequence;  ///< visiting order, indices into the instance, depot first
  std::vector<Vec3> waypoints;        ///< where each location of `sequence` is seen
  Path path;
  double tte_s = 0.0;
  double length_m = 0.0;
  /// The flight's battery energy by the default power model (energy.hpp), where it was computed.
  std::optional<double> energy_wh;
  double cpu_time_s = 0.0;
};

class JsonFields;
/// The parts of a solution object that a team file's header and its vehicles share: solver, parameters, instance,
/// limits, delta and seed; and the route (sequence, waypoints, path, tte_s, length_m) of the object at `where`.
void write_header(const Solution& solution, nlohmann::ordered_json& j);
void write_route(const Solution& solution, nlohmann::ordered_json& j);
void read_header(const JsonFields& r, const nlohmann::json& j, Solution& solution);
void read_route(const JsonFields& r, const nlohmann::json& j, const std::string& where, Solution& solution,
                bool allow_empty_path);
/// The non-negative number at `key` (a time, a length), 0 when absent or null; InputError naming it when negative.
double optional_number(const JsonFields& r, const nlohmann::json& j, const std::string& where, const char* key);

/// The file's JSON, fields in the documented order.
nlohmann::ordered_json to_json(const Solution& solution);
/// Throws InputError naming the field (as a JSON path) that is missing or malformed; `source` prefixes the message.
Solution solution_from_json(const nlohmann::json& j, const std::string& source);

Solution read_solution(const std::string& file);
void write_solution(const Solution& solution, const std::string& file);

}  // namespace survplan
