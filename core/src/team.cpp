#include "survplan/core/team.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "survplan/core/error.hpp"
#include "survplan/core/files.hpp"
#include "survplan/core/input_limits.hpp"
#include "survplan/core/json_fields.hpp"
#include "survplan/core/velocity_profile.hpp"

namespace survplan {
using nlohmann::json;
using nlohmann::ordered_json;

TeamObjective parse_objective(const std::string& text, const std::string& what) {
  if (text == "min-max") return TeamObjective::MinMax;
  if (text == "min-sum") return TeamObjective::MinSum;
  throw InputError(fmt::format("{}: '{}' is not an objective (min-max or min-sum)", what, text));
}

std::string objective_name(TeamObjective objective) {
  return objective == TeamObjective::MinMax ? "min-max" : "min-sum";
}

TeamProblem TeamProblem::from_first_row(Instance instance, double delta, VehicleLimits limits, std::size_t m) {
  TeamProblem p;
  p.instance = std::move(instance);
  p.delta = delta;
  p.limits = limits;
  p.depots.assign(m, 0);
  return p;
}

std::vector<std::size_t> TeamProblem::locations() const {
  std::vector<bool> depot(instance.size(), false);
  for (const auto d : depots)
    if (d < depot.size()) depot[d] = true;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < instance.size(); ++i)
    if (!depot[i]) out.push_back(i);
  return out;
}

double TeamProblem::radius(std::size_t row) const {
  const auto& own = instance.locations.at(row).radius;
  if (own) return *own;
  return std::find(depots.begin(), depots.end(), row) != depots.end() ? 0.0 : delta;
}

Problem TeamProblem::vehicle_problem(std::size_t k, const std::vector<std::size_t>& rows) const {
  // Locations are copied as they are: a row without its own radius gets 0 as the vehicle's depot (index 0) and
  // delta elsewhere, as in the team problem. With one vehicle at row 0 this is the instance itself.
  Problem p;
  p.instance.name = instance.name;
  p.instance.locations.push_back(instance.locations.at(depots.at(k)));
  for (const auto r : rows) p.instance.locations.push_back(instance.locations.at(r));
  p.delta = delta;
  p.limits = limits;
  return p;
}

void TeamProblem::validate() const {
  Problem{instance, delta, limits}.validate();
  if (depots.empty()) throw InputError("a team needs at least one vehicle");
  if (depots.size() > kMaxVehicles)
    throw InputError(fmt::format("{} vehicles, more than the {} supported", depots.size(), kMaxVehicles));
  for (const auto d : depots)
    if (d >= instance.size())
      throw InputError(fmt::format("depot row {} is beyond the instance's {} rows", d, instance.size()));
  if (locations().empty()) throw InputError("every row of the instance is a depot: no location is left to see");
}

double TeamSolution::length_m() const {
  double sum = 0.0;
  for (const auto& v : vehicles) sum += v.length_m;
  return sum;
}

void evaluate_team(TeamSolution& s) {
  s.tte_s = s.total_tte_s = 0.0;
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    Solution& v = s.vehicles[k];
    v.tte_s = v.length_m = 0.0;
    if (v.path.empty()) continue;
    v.tte_s = VelocityProfiler(s.limits).trajectory(v.path).duration();
    v.length_m = v.path.length();
    if (!std::isfinite(v.tte_s) || !std::isfinite(v.length_m))
      throw InputError(fmt::format("vehicle {}: the path's TTE ({} s) or length ({} m) is not finite", k, v.tte_s,
                                   v.length_m));
    s.tte_s = std::max(s.tte_s, v.tte_s);
    s.total_tte_s += v.tte_s;
  }
}

VerificationReport verify_team(const TeamProblem& problem, const TeamSolution& s, double dt) {
  VerificationReport report;
  auto& out = report.violations;
  if (s.vehicles.size() != problem.depots.size()) {
    out.push_back(fmt::format("{} vehicles for {} depots", s.vehicles.size(), problem.depots.size()));
    return report;
  }
  const std::vector<std::size_t> locations = problem.locations();
  std::vector<bool> is_location(problem.instance.size(), false);
  for (const auto r : locations) is_location[r] = true;
  double longest = 0.0;
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    const Solution& v = s.vehicles[k];
    const std::string who = fmt::format("vehicle {}: ", k);
    std::vector<std::size_t> rows;
    bool valid_sequence = true;
    if (!v.sequence.empty()) {
      if (v.sequence.front() != problem.depots[k]) {
        out.push_back(fmt::format("{}sequence starts at row {}, not at its depot row {}", who, v.sequence.front(),
                                  problem.depots[k]));
        valid_sequence = false;
      }
      for (std::size_t i = 1; i < v.sequence.size(); ++i) {
        const auto r = v.sequence[i];
        if (r >= is_location.size() || !is_location[r]) {
          out.push_back(fmt::format("{}sequence[{}] = {} is not a location row", who, i, r));
          valid_sequence = false;
        } else {
          rows.push_back(r);
        }
      }
    }
    if (v.path.empty()) {
      if (!rows.empty()) out.push_back(fmt::format("{}{} locations in its sequence but no path", who, rows.size()));
      if (v.tte_s != 0.0) out.push_back(fmt::format("{}no path but a TTE of {} s", who, v.tte_s));
      continue;
    }
    longest = std::max(longest, v.tte_s);
    Solution own = v;
    own.limits = s.limits;
    own.delta = s.delta;
    own.sequence.clear();
    if (valid_sequence && !v.sequence.empty())
      for (std::size_t i = 0; i <= rows.size(); ++i) own.sequence.push_back(i);
    else
      own.waypoints.clear();
    const VerificationReport r = verify(problem.vehicle_problem(k, rows), own, nullptr, dt);
    for (const auto& line : r.violations) out.push_back(who + line);
    report.max_speed_horiz = std::max(report.max_speed_horiz, r.max_speed_horiz);
    report.max_speed_vert = std::max(report.max_speed_vert, r.max_speed_vert);
    report.max_accel_horiz = std::max(report.max_accel_horiz, r.max_accel_horiz);
    report.max_accel_vert = std::max(report.max_accel_vert, r.max_accel_vert);
  }
  // Every location seen by some vehicle, whichever sequence names it.
  const VerificationTolerances tol;
  for (const auto row : locations) {
    const Vec3& p = problem.instance.locations[row].position;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& v : s.vehicles)
      if (!v.path.empty()) nearest = std::min(nearest, v.path.closest_point(p).closest.distance);
    const double r = problem.radius(row);
    if (!(nearest <= r + tol.position_m))
      out.push_back(fmt::format("location {} at ({:.6g}, {:.6g}, {:.6g}) is {:.6g} m from the nearest vehicle's path, "
                                "beyond its radius {:.6g} m",
                                row, p.x(), p.y(), p.z(), nearest, r));
  }
  if (std::abs(s.tte_s - longest) > 1e-9 * std::max(1.0, longest))
    out.push_back(fmt::format("mission tte_s {} s is not the longest vehicle's TTE {} s", s.tte_s, longest));
  return report;
}

Solution vehicle_header(const TeamSolution& s) {
  Solution h;
  h.solver = s.solver;
  h.parameters_json = s.parameters_json;
  h.instance = s.instance;
  h.limits = s.limits;
  h.delta = s.delta;
  h.seed = s.seed;
  return h;
}

namespace {

void take_header(TeamSolution& t, const Solution& h) {
  t.solver = h.solver;
  t.parameters_json = h.parameters_json;
  t.instance = h.instance;
  t.limits = h.limits;
  t.delta = h.delta;
  t.seed = h.seed;
}

}  // namespace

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
    take_header(t, one);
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
  take_header(t, header);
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

TeamProblem team_problem_of(const TeamSolution& s, Instance instance) {
  TeamProblem p;
  p.instance = std::move(instance);
  p.delta = s.delta;
  p.limits = s.limits;
  p.depots = s.depots;
  p.objective = s.objective;
  return p;
}

}  // namespace survplan
