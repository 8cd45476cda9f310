// The team solution file (survplan-solution/2) and a team's trajectory and path CSVs.
#include "survplan/formats/team_file.hpp"

#include "survplan/formats/path_csv.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/formats/trajectory_csv.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/model/input_limits.hpp"
#include "survplan/formats/json_fields.hpp"
#include "survplan/model/velocity_profile.hpp"

namespace survplan {
using nlohmann::json;
using nlohmann::ordered_json;


ordered_json to_json(const TeamSolution& s) {
  ordered_json j;
  j["format"] = kTeamSolutionFormat;
  write_header(vehicle_header(s), j);
  j["objective"] = objective_name(s.objective);
  j["depots"] = s.depots;
  j["tte_s"] = s.tte_s;
  j["total_tte_s"] = s.total_tte_s;
  j["length_m"] = s.length_m();
  j["cpu_time_s"] = s.cpu_time_s;
  j["vehicles"] = ordered_json::array();
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    ordered_json v;
    v["depot"] = k < s.depots.size() ? s.depots[k] : 0;
    write_route(s.vehicles[k], v);
    j["vehicles"].push_back(std::move(v));
  }
  return j;
}

TeamSolution team_solution_from_json(const json& j, const std::string& source) {
  const JsonFields r(source);
  const json& format = r.field(j, "format", "");
  if (format.is_string() && format.get<std::string>() == kSolutionFormat) {
    // A single-vehicle file: a team of one at its sequence's first row (row 0 without a sequence).
    Solution one = solution_from_json(j, source);
    TeamSolution t;
    copy_header(one, t);
    t.depots = {one.sequence.empty() ? 0 : one.sequence.front()};
    t.tte_s = t.total_tte_s = one.tte_s;
    t.cpu_time_s = one.cpu_time_s;
    t.vehicles.push_back(std::move(one));
    return t;
  }
  if (!format.is_string() || format.get<std::string>() != kTeamSolutionFormat)
    r.fail("format", fmt::format("expected \"{}\" or \"{}\"", kTeamSolutionFormat, kSolutionFormat));
  Solution header;
  read_header(r, j, header);
  TeamSolution t;
  copy_header(header, t);
  const json& objective = r.field(j, "objective", "");
  if (!objective.is_string()) r.fail("objective", "expected \"min-max\" or \"min-sum\"");
  try {
    t.objective = parse_objective(objective.get<std::string>(), "objective");
  } catch (const InputError& e) {
    r.fail("objective", e.what());
  }
  const json& depots = r.field(j, "depots", "");
  if (!depots.is_array() || depots.empty() || depots.size() > kMaxVehicles)
    r.fail("depots", fmt::format("expected 1 to {} row indices", kMaxVehicles));
  for (std::size_t k = 0; k < depots.size(); ++k) {
    if (!depots[k].is_number_unsigned()) r.fail(fmt::format("depots[{}]", k), "expected a row index");
    t.depots.push_back(depots[k].get<std::size_t>());
  }
  const json& vehicles = r.field(j, "vehicles", "");
  if (!vehicles.is_array() || vehicles.size() != t.depots.size())
    r.fail("vehicles", fmt::format("expected one entry per depot ({})", t.depots.size()));
  for (std::size_t k = 0; k < vehicles.size(); ++k) {
    const std::string where = fmt::format("vehicles[{}]", k);
    if (!vehicles[k].is_object()) r.fail(where, "expected an object");
    const json& depot = r.field(vehicles[k], "depot", where);
    if (!depot.is_number_unsigned() || depot.get<std::size_t>() != t.depots[k])
      r.fail(where + ".depot", fmt::format("expected {}, as depots[{}]", t.depots[k], k));
    Solution v = header;
    read_route(r, vehicles[k], where, v, true);
    t.vehicles.push_back(std::move(v));
  }
  t.tte_s = optional_number(r, j, "", "tte_s");
  t.total_tte_s = optional_number(r, j, "", "total_tte_s");
  t.cpu_time_s = optional_number(r, j, "", "cpu_time_s");
  return t;
}

TeamSolution read_team_solution(const std::string& file) {
  return team_solution_from_json(JsonFields(file).parse(read_text_file(file, "the solution file")), file);
}

void write_team_solution(const TeamSolution& solution, const std::string& file) {
  write_file_atomically(file, to_json(solution).dump(2) + "\n");
}

std::string solution_format(const std::string& file) {
  const json j = JsonFields(file).parse(read_text_file(file, "the solution file"));
  const auto it = j.is_object() ? j.find("format") : j.end();
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

namespace {

// Each line of a CSV after its header, prefixed with "k,".
void append_rows(std::string& out, const std::string& csv, std::size_t k) {
  std::size_t start = csv.find('\n');
  while (start != std::string::npos && start + 1 < csv.size()) {
    const std::size_t end = csv.find('\n', start + 1);
    out += fmt::format("{},", k) + csv.substr(start + 1, end == std::string::npos ? std::string::npos : end - start);
    start = end;
  }
}

}  // namespace

std::string team_trajectory_csv(const TeamSolution& s, double dt, int digits) {
  std::string out = "vehicle,t,x,y,z,vx,vy,vz,ax,ay,az\n";
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    if (s.vehicles[k].path.empty()) continue;
    const Trajectory trajectory = VelocityProfiler(s.limits).trajectory(s.vehicles[k].path);
    if (trajectory.duration() / dt > static_cast<double>(kMaxTrajectorySamples))
      throw InputError(fmt::format("vehicle {}: a {} s trajectory sampled every {} s is more than {} samples", k,
                                   trajectory.duration(), dt, kMaxTrajectorySamples));
    append_rows(out, trajectory_csv(trajectory.sample(dt), digits), k);
  }
  return out;
}

void write_team_trajectory_csv(const TeamSolution& s, double dt, const std::string& file, int digits) {
  write_file_atomically(file, team_trajectory_csv(s, dt, digits));
}

void write_team_path_csv(const TeamSolution& s, int per_segment, const std::string& file) {
  std::string out = "vehicle,segment,u,x,y,z\n";
  for (std::size_t k = 0; k < s.vehicles.size(); ++k)
    if (!s.vehicles[k].path.empty()) append_rows(out, path_csv(s.vehicles[k].path, per_segment), k);
  write_file_atomically(file, out);
}

}  // namespace survplan
