#pragma once
// The travel time estimate (TTE, paper Sec. II-A) as a time-optimal parameterisation of a path under the four
// limits. docs/tte.md derives the model: the passes run on the squared speed w along arc length, and every limit,
// the horizontal tangent/radial split of eqs. 8-9 and the vertical ones, becomes a bound on w or on dw/ds.
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "survplan/model/bezier.hpp"
#include "survplan/model/limits.hpp"
#include "survplan/model/path.hpp"
#include "survplan/model/trajectory.hpp"

namespace survplan {
namespace detail {
struct ProfileWorkspace;  // model/profile/workspace.hpp
}

/// The interior minima of |dX/du| of a cubic Bézier curve (at most two), where near-cusps hide.
struct CuspDips {
  int count = 0;
  double tau[2] = {0.0, 0.0};
  double speed[2] = {0.0, 0.0};  ///< |dX/du| there
};
CuspDips find_dips(const CubicBezier& curve);

/// The most samples one profile holds (about 140 bytes each): beyond, near-cusp refinement is reduced (halved
/// until the path fits), which only makes the TTE more pessimistic.
inline constexpr std::size_t kMaxProfileSamples = std::size_t{1} << 20;
/// Beyond kMaxProfileSamples, lines and arcs keep at least this many intervals each (docs/tte.md, "Near-cusps").
inline constexpr std::size_t kFewestStraight = 8;

struct ProfileOptions {
  int samples_per_segment = 200;  ///< uniform intervals of u per segment (the paper's 200 per Bézier curve)
  /// Near-cusp curves get up to this many times the samples (docs/tte.md, "Near-cusps"). Less refinement is
  /// pessimistic there, never optimistic: the samples around the dip keep the bound of its sharpest point.
  int max_refinement = 256;
};

/// Speeds at the two ends of an open piece of path. The passes clamp them to what the path allows there, so
/// kFreeSpeed means "as fast as the limits allow at that point".
struct BoundarySpeeds {
  static constexpr double kFreeSpeed = std::numeric_limits<double>::infinity();
  double entry = 0.0;  ///< 3D speed at the start [m/s]
  double exit = 0.0;   ///< 3D speed at the end [m/s]
};

/// Computes profiles; holds its workspace (model/profile/workspace.hpp), so reuse one per thread: repeated
/// evaluations allocate nothing once the workspace has grown to the largest path seen.
class VelocityProfiler {
public:
  explicit VelocityProfiler(const VehicleLimits& limits, const ProfileOptions& options = {});
  ~VelocityProfiler();
  VelocityProfiler(VelocityProfiler&&) noexcept;
  VelocityProfiler& operator=(VelocityProfiler&&) noexcept;

  /// TTE of a tour that starts and ends at rest.
  double travel_time(const Path& path);
  /// TTE of consecutive curves with the given boundary speeds: the window that local optimisation re-evaluates.
  double travel_time(std::span<const CubicBezier> curves, BoundarySpeeds speeds);
  /// The full time parameterisation of a tour that starts and ends at rest.
  Trajectory trajectory(const Path& path);
  /// The instruction set the profile's vector loops run on, on this processor: "avx512", "avx2" or "baseline".
  /// The environment variable SURVPLAN_SIMD=avx2 or =baseline picks a narrower one (for benchmarks and tests);
  /// the times are the same bits on each.
  static const char* instruction_set();

  const VehicleLimits& limits() const { return limits_; }
  const ProfileOptions& options() const { return options_; }

private:
  template <class SegmentAt>
  double run(std::size_t segments, SegmentAt&& segment_at, BoundarySpeeds speeds);

  VehicleLimits limits_;
  ProfileOptions options_;
  std::unique_ptr<detail::ProfileWorkspace> work_;
};

}  // namespace survplan
