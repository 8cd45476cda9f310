#pragma once
// The exact (symmetric) traveling salesman problem for sequencing: Held-Karp dynamic programming for small n, a
// branch-and-cut on GLPK with subtour elimination beyond.
#include <cmath>
#include <vector>

#include "survplan/system/deadline.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

/// A symmetric distance matrix, row-major n x n.
/// The distances between n points: a dense table up to kDenseDistances points, beyond that computed from the points
/// when asked (issue #35, finding 7: the table of 20 000 points took 3.2 GB, of 10^5 points 80 GB).
struct DistanceMatrix {
  std::size_t n = 0;
  std::vector<double> d;     ///< n * n, or empty: computed from `points`
  std::vector<Vec3> points;  ///< the points, where d is empty
  bool tsplib = false;       ///< TSPLIB's rounded planar distance instead of the straight line
  double operator()(std::size_t i, std::size_t j) const {
    if (!d.empty()) return d[i * n + j];
    const Vec3 u = points[i] - points[j];
    return tsplib ? std::floor(std::hypot(u.x(), u.y()) + 0.5) : u.norm();
  }
};
inline constexpr std::size_t kDenseDistances = 4000;  ///< 128 MB of table

/// Straight-line distances between the points (3D).
DistanceMatrix euclidean_distances(const std::vector<Vec3>& points);
/// TSPLIB's EUC_2D distance, nint(sqrt(dx^2 + dy^2)), so that tours compare with published optima.
DistanceMatrix tsplib_distances(const std::vector<Vec3>& points);

struct TspTour {
  std::vector<std::size_t> order;  ///< starts at 0
  double length = 0.0;
  bool optimal = false;  ///< proven optimal (false only when the time limit stopped the search)
  int cuts = 0;          ///< subtour cuts the branch-and-cut added
};

inline constexpr std::size_t kHeldKarpMax = 12;
/// Beyond this many points the branch-and-cut is not tried (its LP has n(n-1)/2 columns); the local search's tour
/// is the answer, `optimal` false.
inline constexpr std::size_t kExactMax = 300;

/// The shortest closed tour through all n points. Held-Karp up to kHeldKarpMax points, branch-and-cut up to
/// kExactMax: degree constraints, subtour cuts from connected components and minimum cuts of every LP solution,
/// GLPK's branching, and the 2-opt/Or-opt tour of local_search_tour (sequencing.hpp, given half the time left) as
/// the first incumbent. At the deadline the best tour found so far, `optimal` false.
TspTour solve_tsp(const DistanceMatrix& dist, const Deadline& deadline = {});
TspTour held_karp(const DistanceMatrix& dist);

}  // namespace survplan
