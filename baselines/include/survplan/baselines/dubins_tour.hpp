#pragma once
// A closed Dubins tour: one pose per waypoint in visiting order, consecutive poses joined by shortest Dubins paths.
// What AA and LIO optimise, and how they turn into a solution of the common file.
#include <string>
#include <vector>

#include "survplan/baselines/dubins.hpp"
#include "survplan/system/deadline.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/solvers/solver.hpp"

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
std::vector<Vec3> shorten_in_neighbourhoods(const Problem& problem, const std::vector<std::size_t>& order,
                                            const Deadline& deadline = {});

/// The Euclidean TSP order of the locations by horizontal distance, depot first: exact up to kExactMax locations
/// when the deadline allows (solve_tsp), else the best local search tour by then.
std::vector<std::size_t> etsp_order(const Problem& problem, const Deadline& deadline = {});
/// AA (Savla, Frazzoli, Bullo) through waypoints w in `order`: every other edge flown straight, both headings along
/// it; the edges between are Dubins paths; with an odd count the closing edge too, its start heading at the depot.
DubinsTour alternating_tour(const std::vector<std::size_t>& order, const std::vector<Vec3>& w);

/// The first-pass scan `lio` runs with by default (its parameter `scan`), and the memetic algorithm's seed with it.
inline constexpr int kLioScan = 16;

struct LocalSteps {
  double heading = 0.5;   ///< first step of a heading [rad]
  double position = 0.5;  ///< first step of a waypoint's angle on its disk [rad]
  double minimum = 1e-3;  ///< a variable is done when its step falls below this
  int max_passes = 200;
  int scan = 0;  ///< in the first pass, before climbing an angle, try this many values evenly around it; 0: none
};

/// LIO's hill climbing on a tour (Vana, Faigl, IROS 2015): each waypoint's heading and, inside a neighbourhood,
/// its angle on the disk and share of the radius; one variable at a time, a step up, else down; the step doubles
/// after a success (up to pi) and halves after a failure; each move judged by the two Dubins paths it touches.
/// With `scan`, in the first pass an angle first jumps to the best of `scan` evenly spaced values (out of a loop a
/// small step cannot leave). Later climbs of a variable start from twice its largest successful step; a waypoint
/// that did not move, between neighbours that did not, is skipped. Passes until one gains less than 1e-9 of the
/// length, `max_passes`, or the deadline. Returns the passes.
int local_optimise(const Problem& problem, const DubinsGeometry& g, DubinsTour& tour, const LocalSteps& steps,
                   const Deadline& deadline = {});

/// LIO's tour: AA on the ETSP(N) order in both directions, each locally optimised; the shorter. Adds the passes
/// made to `passes` when given. At the deadline the best tour so far (at worst the AA tour).
DubinsTour lio_tour(const Problem& problem, const DubinsGeometry& g, const LocalSteps& steps,
                    const Deadline& deadline = {}, int* passes = nullptr);

struct GradientSteps {
  double initial = 0.5;       ///< first step along the normalised negative gradient
  double difference = 1e-4;   ///< central-difference step of the gradient estimate
  double minimum = 1e-4;      ///< backtracking gives up below this step
  int max_passes = 200;
};

/// The memetic algorithm's local search (Zhang et al. 2014): per waypoint, the gradient of the length of its two
/// Dubins paths with respect to its heading and its place in the disk, estimated by central differences, and a
/// backtracking step along its negative; passes until one gains less than 1e-9 of the length, `max_passes`, or
/// the deadline. Returns the passes made.
int gradient_optimise(const Problem& problem, const DubinsGeometry& g, DubinsTour& tour, const GradientSteps& steps,
                      const Deadline& deadline = {});

/// The plan of a Dubins tour: its waypoints and path, for the common solve flow to evaluate and verify.
Plan dubins_plan(const DubinsGeometry& g, const DubinsTour& tour, int iterations);

/// The largest turning radius the Dubins solvers take [m] (docs/reliability.md: the model's coordinate range).
inline constexpr double kMaxRho = 1e5;
/// The parameter "rho" every Dubins solver declares: a number in (0, kMaxRho].
ParameterSpec rho_spec();

}  // namespace survplan
