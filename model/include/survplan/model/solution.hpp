#pragma once
// A solution: what a solver returns and what evaluate and verify read (its file: formats/solution_file.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "survplan/model/geo_origin.hpp"
#include "survplan/model/limits.hpp"
#include "survplan/model/path.hpp"

namespace survplan {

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

}  // namespace survplan
