#pragma once
// The stages of one profile, in the order velocity_profiler.cpp runs them: lay the samples out and sample each
// segment (sampling.cpp), then the passes and the time (passes.cpp).
#include <cstddef>

#include "loops.hpp"
#include "survplan/model/segment.hpp"
#include "workspace.hpp"

namespace survplan::detail {

/// The loops' view of the workspace and the limits (no range, no curve yet).
profile::LoopJob loop_job(ProfileWorkspace& work, const VehicleLimits& limits);

/// Intervals for a curve: the default, or more where |dX/du| dips so sharply that the curvature peak would fall
/// between samples (a near-cusp); `dips` gets where the dips are.
std::size_t intervals_for(const CubicBezier& curve, CuspDips& dips, const ProfileOptions& options);

/// The k + 1 samples of a cubic from sample `first` on, with the cusp guard; planar: the constant-altitude kernel.
void sample_bezier(ProfileWorkspace& work, const VehicleLimits& limits, const ProfileOptions& options,
                   const CubicBezier& curve, const CuspDips& dips, std::size_t first, std::size_t k, bool planar);
/// The count + 1 samples of any other segment (lines, arcs) at the uniform parameters j / count.
void sample_segment(ProfileWorkspace& work, const VehicleLimits& limits, const Segment& segment, std::size_t first,
                    std::size_t count);
/// The intervals of one segment's samples first..first+count: arc length by the trapezoid rule on |dX/du| and the
/// coefficients of the limits at both ends (docs/tte.md, "Both ends").
void set_intervals(ProfileWorkspace& work, const VehicleLimits& limits, std::size_t first, std::size_t count,
                   bool planar);

/// The backward and forward passes over the laid-out samples of `segments` segments, from w = the caps with the
/// boundary speeds applied; returns the time.
template <bool Planar>
double run_passes(ProfileWorkspace& work, const VehicleLimits& limits, std::size_t segments);

}  // namespace survplan::detail
