#pragma once
// The time-optimal reference for a given visiting order (docs/bounds.md, section 5): the fastest point-mass
// trajectory that keeps a solution's order. In time-scaled variables the transcription is a convex program; it is
// solved as a linear program by cutting planes (CLP), and the flight it gives is slowed by the limits' last excess,
// so the result is feasible for the true limits.
#include <string>

#include "survplan/system/deadline.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/model/solution.hpp"

namespace survplan {

/// The range of RefineOptions::tolerance and ::split, which every front end checks.
inline constexpr double kMinRefineTolerance = 1e-6, kMaxRefineTolerance = 0.1;
inline constexpr int kMaxRefineSplit = 16;

struct RefineOptions {
  double step_s = 0.3;       ///< about this long each constant-acceleration piece (its count is fixed from the input)
  double tolerance = 1e-3;   ///< the limits' relative excess at which the cuts stop (the flight is then slowed by it)
  int rounds = 5;            ///< re-timings of the visits (the first round keeps the input's timing)
  Deadline deadline;
  bool exact = true;  ///< then free each leg's duration (Ipopt): the fastest flight with these visits' pieces
  int split = 1;      ///< the exact flight's pieces: each of the cut program's cut into this many
};

struct RefineResult {
  Solution solution;     ///< the refined solution, or the input itself when refining found nothing faster
  bool improved = false;
  double input_tte_s = 0.0;  ///< the input's TTE (under a deadline, of a coarse profile unless a flight was found)
  int linear_programs = 0;   ///< simplex runs, each from the last one's basis
  int exact_iterations = 0;  ///< Ipopt's iterations freeing the legs' durations
  std::string message;   ///< why the input was kept
};

/// Keeps `input`'s sequence; its path becomes a chain of cubic Bézier curves, each an exact parabola of constant
/// acceleration, timed by the common profile like any path. Never slower than the input: when nothing faster is
/// found, or the refined solution fails the verifier, the input is returned unchanged. Throws InputError for a
/// solution without a sequence or a path, or options out of range.
RefineResult refine(const Problem& problem, const Solution& input, const RefineOptions& options = {});

}  // namespace survplan
