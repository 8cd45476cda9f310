#pragma once
// The practitioner's baseline the paper lacks: what waypoint missions of commercial autopilots fly. The shortest
// polygon sequencing finds (the close-enough TSP by length, no dynamics), flown leg by leg in straight lines,
// stopping wherever the heading changes; timed by the common profile like any other path.
#include <vector>

#include "survplan/system/deadline.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/solvers/solver.hpp"

namespace survplan {

/// A closed polygon from the depot: its vertices in order, each inside the ball of its row.
struct NeighbourhoodPolygon {
  std::vector<std::size_t> rows;  ///< instance rows of the vertices, the depot first
  std::vector<Vec3> points;
  double length = 0.0;
};

/// Sequencing by length: the ETSP order of the locations (etsp_order), the shortest closed polygon meeting their
/// balls in that order (ordered_tour.hpp), then, location by location, the shorter polygon without it while the
/// polygon of the others still meets its ball. Every location's ball is met.
NeighbourhoodPolygon neighbourhood_polygon(const Problem& problem, const Deadline& deadline = {});

/// The plan of flying `polygon` with straight legs: the sequence holds every location, a location that is not a
/// vertex at the point of the polygon closest to it (on a leg, where the vehicle does not stop).
Plan polygon_plan(const Problem& problem, const NeighbourhoodPolygon& polygon);

class StopAndGo : public Solver {
public:
  std::string name() const override { return "stop-and-go"; }
  std::vector<ParameterSpec> parameters() const override { return {}; }

protected:
  Plan plan(const PlanContext& context) const override;
};

}  // namespace survplan
