#pragma once
// A certified lower bound on the flight time of every tour of a problem, over all visiting orders (docs/bounds.md
// section 8): branch-and-bound over partial orders as the close-enough TSP's search (cetsp_bound.hpp), with the
// flight-time bound of a partial order (order_time_bound.hpp) as a node's value. Leaving balls out is a relaxation,
// so a partial order's bound holds for every tour whose order restricted to it is that order. Anytime.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "survplan/system/deadline.hpp"
#include "survplan/model/instance.hpp"

namespace survplan {

/// One point of the search's progress.
struct FlightTimeProgress {
  double elapsed_s = 0.0;
  double lower_s = 0.0;    ///< certified at that moment
  double upper_s = 0.0;    ///< the fastest verified tour known to the search
  std::int64_t nodes = 0;  ///< partial orders whose flight-time bound was computed
  std::size_t open = 0;    ///< partial orders waiting
};

struct FlightTimeBoundOptions {
  /// The TTE of the fastest verified tour known (every tour is at least as slow as the optimum): partial orders
  /// whose bound reaches it are pruned. Infinite: nothing is pruned, the bound only rises with time.
  double upper_s = std::numeric_limits<double>::infinity();
  double floor_s = 0.0;       ///< a certified bound from elsewhere (the length bound's TTE): the result is at least it
  double node_seconds = 1.0;  ///< each partial order's flight-time bound at the most (a full order's again: 4x each time)
  int samples = 2;            ///< steps per leg of those bounds (order_time_bound.hpp)
  /// Their column generation's gap: looser than one order's own default (1e-3), since a node's bound need only
  /// rank it; at 3 % the search's bound rose fastest on paper22-2d (docs/bounds.md section 8).
  double node_gap = 0.03;
  double gap = 1e-3;          ///< stop once (upper - lower) / upper is at most this
  Deadline deadline;
  std::size_t max_open_nodes = 1'000'000;
  /// Called after every partial order's flight-time bound (the command line prints a line every few seconds).
  std::function<void(const FlightTimeProgress&)> progress;
};

struct FlightTimeBoundResult {
  double lower_s = 0.0;  ///< certified: no trajectory within the limits that meets every ball is faster
  double upper_s = 0.0;  ///< options.upper_s
  std::int64_t nodes = 0;          ///< partial orders bounded by their flight time
  std::int64_t children = 0;       ///< partial orders bounded by their length only (every child, first)
  std::size_t open = 0;            ///< left when the search stopped
  std::size_t implied = 0;         ///< locations left out because another ball or the depot implies them
  std::size_t depth = 0;           ///< the most locations of a partial order bounded by its flight time
  std::string stopped_by;          ///< "gap", "deadline", "node limit" or "exhausted"
  std::vector<FlightTimeProgress> history;  ///< every rise of the bound by 0.1 % or more, and the last point
  std::vector<std::size_t> weakest;         ///< instance rows of the open partial order with the least bound
  bool proven = false;                      ///< the gap to upper_s was reached
};

/// Throws InputError for options out of range (samples outside 1..64, node_seconds not positive, gap or node_gap
/// outside [0, 1), upper_s not positive).
FlightTimeBoundResult flight_time_bound(const Problem& problem, const FlightTimeBoundOptions& options = {});

}  // namespace survplan
