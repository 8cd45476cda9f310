#pragma once
// A closed Dubins tour: one pose per waypoint in visiting order, consecutive poses joined by shortest Dubins paths.
// What AA and LIO optimise, and how they turn into a solution of the common file.
#include <string>
#include <vector>

#include "survplan/baselines/dubins.hpp"
#include "survplan/core/instance.hpp"
#include "survplan/core/solution.hpp"

namespace survplan {

struct DubinsTour {
  std::vector<std::size_t> order;  ///< location indices, depot first
  std::vector<Pose2> poses;        ///< where and with which heading each location is seen
  std::vector<double> altitude;    ///< z of each waypoint
};

/// Length of the closed tour (horizontal, i.e. of the Dubins paths).
double tour_length(const DubinsGeometry& g, const DubinsTour& tour);
/// The tour from the depot back to it as arc and line segments climbing linearly between waypoints.
Path tour_path(const DubinsGeometry& g, const DubinsTour& tour);

/// Waypoints inside the neighbourhoods that shorten the Euclidean tour in the given order (the ETSP with
/// neighbourhoods of AA): each waypoint in turn moves to the point of its disk (horizontal, at the location's
/// altitude) closest to the polyline through its neighbours, until no move shortens the tour by 1e-9 m.
std::vector<Vec3> shorten_in_neighbourhoods(const Problem& problem, const std::vector<std::size_t>& order);

/// The common solution file for a Dubins tour; TTE by the common profile, length of the path.
Solution dubins_solution(const Problem& problem, const DubinsGeometry& g, const DubinsTour& tour,
                         const std::string& solver, const std::string& parameters_json, std::uint64_t seed);

}  // namespace survplan
