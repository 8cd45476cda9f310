// libFuzzer target: the solution reader (single-vehicle and team files), then what evaluate and verify do with what
// it read.
#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>

#include "survplan/system/error.hpp"
#include "survplan/formats/json_fields.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/model/team.hpp"
#include "survplan/formats/team_file.hpp"
#include "survplan/model/team_verification.hpp"
#include "survplan/model/verification.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json j = survplan::JsonFields("fuzz.json").parse(text);
    const auto format = j.is_object() ? j.find("format") : j.end();
    if (format != j.end() && format->is_string() && format->get<std::string>() == survplan::kTeamSolutionFormat) {
      // A team: the depots and the vehicles' waypoints as the instance (a problem the file could belong to).
      survplan::TeamSolution t = survplan::team_solution_from_json(j, "fuzz.json");
      survplan::TeamProblem problem;
      std::size_t rows = 0;
      for (const auto d : t.depots) rows = std::max(rows, d + 1);
      problem.instance.locations.assign(rows, {survplan::Vec3::Zero(), std::nullopt});
      for (std::size_t k = 0; k < t.vehicles.size(); ++k) {
        if (!t.vehicles[k].path.empty()) problem.instance.locations[t.depots[k]].position = t.vehicles[k].path.start();
        for (const auto& w : t.vehicles[k].waypoints) problem.instance.locations.push_back({w, std::nullopt});
      }
      problem.delta = t.delta;
      problem.limits = t.limits;
      problem.depots = t.depots;
      survplan::evaluate_team(t);
      (void)survplan::verify_team(problem, t);
      return 0;
    }
    const survplan::Solution s = survplan::solution_from_json(j, "fuzz.json");
    // verify() times the path with the common profile, as evaluate does, and checks the trajectory.
    // The problem the file claims: its waypoints as the locations, the start of its path as the depot.
    survplan::Problem problem;
    problem.instance.locations.push_back({s.path.start(), std::nullopt});
    for (const auto& w : s.waypoints) problem.instance.locations.push_back({w, std::nullopt});
    problem.delta = s.delta;
    problem.limits = s.limits;
    (void)survplan::verify(problem, s);
  } catch (const survplan::InputError&) {
  }
  return 0;
}
