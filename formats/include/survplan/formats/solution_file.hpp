#pragma once
// The solution file: JSON, "format": "survplan-solution/1".
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "survplan/model/solution.hpp"

namespace survplan {

inline constexpr const char* kSolutionFormat = "survplan-solution/1";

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
