#pragma once
// Visiting orders of the locations (the combinatorial part of the problem).
#include <vector>

#include "survplan/baselines/etsp.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

/// Length of the closed tour through points in `order`.
double tour_length(const std::vector<Vec3>& points, const std::vector<std::size_t>& order);
double tour_length(const DistanceMatrix& dist, const std::vector<std::size_t>& order);

/// A good, not proven optimal, tour: nearest neighbour from location 0, then 2-opt and Or-opt moves until
/// none shortens it or the deadline passes. Starts at 0. Deterministic without a deadline.
std::vector<std::size_t> local_search_tour(const DistanceMatrix& dist, const Deadline& deadline = {});
std::vector<std::size_t> local_search_tour(const std::vector<Vec3>& points, const Deadline& deadline = {});

}  // namespace survplan
