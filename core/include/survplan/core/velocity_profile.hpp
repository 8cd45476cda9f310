#pragma once
// The travel time estimate (TTE, paper Sec. II-A) as a time-optimal parameterisation of a path under the four
// limits. docs/tte.md derives the model: the passes run on x = (du/dt)^2 of each segment's parameter u, and every
// limit, the horizontal tangent/radial split of eqs. 8-9 and the vertical ones, becomes a bound on x or on du2/dt2.
#include <limits>
#include <span>
#include <vector>

#include "survplan/core/bezier.hpp"
#include "survplan/core/limits.hpp"
#include "survplan/core/path.hpp"
#include "survplan/core/trajectory.hpp"

namespace survplan {

struct ProfileOptions {
  int samples_per_segment = 200;  ///< uniform intervals of u per segment (the paper's 200 per Bézier curve)
};

/// Speeds at the two ends of an open piece of path. The passes clamp them to what the path allows there, so
/// kFreeSpeed means "as fast as the limits allow at that point".
struct BoundarySpeeds {
  static constexpr double kFreeSpeed = std::numeric_limits<double>::infinity();
  double entry = 0.0;  ///< 3D speed at the start [m/s]
  double exit = 0.0;   ///< 3D speed at the end [m/s]
};

/// Computes profiles; holds its workspace, so reuse one per thread: repeated evaluations allocate nothing once
/// the workspace has grown to the largest path seen.
class VelocityProfiler {
public:
  explicit VelocityProfiler(const VehicleLimits& limits, const ProfileOptions& options = {});

  /// TTE of a tour that starts and ends at rest.
  double travel_time(const Path& path);
  /// TTE of consecutive curves with the given boundary speeds: the window that local optimisation re-evaluates.
  double travel_time(std::span<const CubicBezier> curves, BoundarySpeeds speeds);
  /// The full time parameterisation of a tour that starts and ends at rest.
  Trajectory trajectory(const Path& path);

  const VehicleLimits& limits() const { return limits_; }
  const ProfileOptions& options() const { return options_; }

private:
  template <class SegmentAt>
  double run(std::size_t segments, SegmentAt&& segment_at, BoundarySpeeds speeds);
  void resize(std::size_t segments);
  void sample_bezier(const CubicBezier& curve, std::size_t first);
  void sample_generic(const Segment& segment, std::size_t first);
  void set_sample(std::size_t i, const Vec3& d1, const Vec3& d2);

  VehicleLimits limits_;
  ProfileOptions options_;
  std::vector<double> w0_, w1_, w2_, tau_;  // Bernstein weights of the derivative at the sample parameters
  // Per-sample coefficients (structure of arrays), see docs/tte.md:
  std::vector<double> mvc_;    // upper bound of x from the speed and acceleration limits
  std::vector<double> hp_, hq_, hr_;  // horizontal: b in -x hp -+ sqrt(hq - x^2 hr)
  std::vector<double> zp_, zq_;       // vertical:   b in -x zp -+ zq
  std::vector<double> fk_, fkq_, fkinv_, zfinv_;  // the limits at the end of an accelerating interval
  std::vector<double> bk_, bkq_, bkinv_, zbinv_;  // the limits at the start of a braking interval
  std::vector<double> speed2_;        // |dX/du|^2, to carry the speed across joints
  std::vector<Vec3> tangent_;         // dX/du at the segment ends, for the G1 test at joints
  std::vector<double> x_;             // the profile
};

}  // namespace survplan
