// libFuzzer target: the solution reader, then what evaluate and verify do with what it read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "survplan/core/error.hpp"
#include "survplan/core/json_fields.hpp"
#include "survplan/core/solution.hpp"
#include "survplan/core/verification.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const survplan::Solution s = survplan::solution_from_json(survplan::JsonFields("fuzz.json").parse(text), "fuzz.json");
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
