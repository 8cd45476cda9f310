#pragma once
// The project's verifier: is a solution a closed, smooth tour through every neighbourhood, and can its trajectory
// be flown within the limits? Used by the tests, by `survplan verify` and by every solver before it returns.
#include <string>
#include <vector>

#include "survplan/model/instance.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/model/trajectory.hpp"

namespace survplan {

struct VerificationTolerances {
  double position_m = 1e-6;        ///< closure at the depot, waypoints on the path, radii
  double gap_m = 1e-5;             ///< between consecutive segments (Dubins geometry is exact to about 1e-6 m)
  double g1_rad = 1e-6;            ///< tangent angle at Bézier joints
  double speed = 0.01;             ///< relative excess of a speed limit
  double acceleration = 0.05;      ///< relative excess of an acceleration limit
  double duration = 0.005;         ///< relative difference between trajectory duration and tte_s
  double rest_speed = 1e-6;        ///< [m/s] at the first and the last row
  double trajectory_reach_m = 1e-4;  ///< slack of a location's radius against the sampled trajectory polyline
};

struct VerificationReport {
  std::vector<std::string> violations;  ///< one line each: what, where, by how much
  double max_speed_horiz = 0.0, max_speed_vert = 0.0;  ///< finite-difference maxima of the trajectory [m/s]
  double max_accel_horiz = 0.0, max_accel_vert = 0.0;  ///< [m/s^2]
  bool ok() const { return violations.empty(); }
};

/// Geometry of the path: continuity, closure at the depot (within the depot's own radius where the instance gives
/// it one), G1 at Bézier joints, every location within its radius, a valid sequence and waypoints on the path
/// within their radii.
void verify_path(const Problem& problem, const Solution& solution, VerificationReport& report,
                 const VerificationTolerances& tol = {});
/// A sampled trajectory: at rest at the depot at both ends, the four limits by finite differences of positions,
/// duration equal to the solution's tte_s, and every location reached by the sampled polyline.
void verify_trajectory(const Problem& problem, const Solution& solution, const std::vector<TrajectoryState>& states,
                       VerificationReport& report, const VerificationTolerances& tol = {});
/// The most samples verify() takes of a trajectory it exports itself: a longer tour is sampled coarser than `dt`
/// (every 0.2 s for a 10 000-s tour), so that verification costs at most about 0.05 s.
inline constexpr std::size_t kMaxVerifySamples = 50'000;

/// What a solution file claims about its path, against the project's own evaluation (issue #35, finding 11): its
/// tte_s (the common profile's time, within `tol.duration`; a flight of a non-empty path claiming 0 s too), its
/// length_m (the path's length within 1e-6 relative) and, where it carries one, its energy_wh (energy.hpp's model
/// within 0.5 %). `name` prefixes each violation ("vehicle 2: ").
void verify_claims(const Solution& solution, VerificationReport& report, const VerificationTolerances& tol = {},
                   const std::string& name = "");

/// The step at which verify() samples a trajectory of `duration` seconds: max(dt, duration / kMaxVerifySamples).
double verification_dt(double duration, double dt = 0.01);

/// Both, on `trajectory` (the profile of the solution's path) sampled at verification_dt(its duration, dt).
VerificationReport verify(const Problem& problem, const Solution& solution, const Trajectory& trajectory,
                          double dt = 0.01, const VerificationTolerances& tol = {});
/// Both; the trajectory is the profile of the solution's path (as above) when no samples are given.
VerificationReport verify(const Problem& problem, const Solution& solution,
                          const std::vector<TrajectoryState>* states = nullptr, double dt = 0.01,
                          const VerificationTolerances& tol = {});

}  // namespace survplan
