#pragma once
// The travel time estimate (TTE, paper Sec. II-A) as a time-optimal parameterisation of a path under the four
// limits. docs/tte.md derives the model: the passes run on the squared speed w along arc length, and every limit,
// the horizontal tangent/radial split of eqs. 8-9 and the vertical ones, becomes a bound on w or on dw/ds.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "survplan/core/bezier.hpp"
#include "survplan/core/limits.hpp"
#include "survplan/core/path.hpp"
#include "survplan/core/trajectory.hpp"

namespace survplan {
namespace detail {
struct PathJob;  // velocity_profile.cpp: the one-path vector loops' arguments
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

/// One independent piece of path for the batched call: consecutive curves and their boundary speeds.
struct ProfileWindow {
  std::span<const CubicBezier> curves;
  BoundarySpeeds speeds;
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
  /// The TTEs of many independent windows: times[i] equals travel_time(windows[i].curves, windows[i].speeds) bit
  /// for bit. Planar windows of the same shape (curve count and near-cusp refinement of each curve) are timed up to
  /// eight at a time, one per SIMD lane (AVX-512 or AVX2 where the processor has them); the others one by one.
  void travel_times(std::span<const ProfileWindow> windows, std::span<double> times);
  /// The instruction set of the batched engine and of the one-path profile's vector loops on this processor:
  /// "avx512", "avx2" or "baseline". The environment variable SURVPLAN_SIMD=avx2 or =baseline picks a narrower
  /// one (for benchmarks); the times are the same bits on each.
  static const char* lane_instruction_set();
  /// The full time parameterisation of a tour that starts and ends at rest.
  Trajectory trajectory(const Path& path);

  const VehicleLimits& limits() const { return limits_; }
  const ProfileOptions& options() const { return options_; }

private:
  template <class SegmentAt>
  double run(std::size_t segments, SegmentAt&& segment_at, BoundarySpeeds speeds);
  void resize(std::size_t samples, std::size_t segments);
  std::size_t intervals_for(const CubicBezier& curve, CuspDips& dips) const;
  void sample_bezier(const CubicBezier& curve, const CuspDips& dips, std::size_t first, std::size_t intervals,
                     bool planar);
  void sample_generic(const Segment& segment, std::size_t first);
  void set_sample(std::size_t i, const Vec3& d1, const Vec3& d2);
  void set_intervals(std::size_t first, std::size_t count, bool planar);
  template <bool Planar>
  double passes(std::size_t segments);
  bool fits_lanes(std::span<const CubicBezier> curves);
  detail::PathJob path_job();  // the workspace's arrays and the limits, for the vector loops

  VehicleLimits limits_;
  ProfileOptions options_;
  std::vector<double> w0_, w1_, w2_, tau_;  // Bernstein weights of the derivative at the sample parameters
  // Per sample (structure of arrays, docs/tte.md): a = alpha T + w kappa with alpha = dw/ds / 2, and
  std::vector<double> cap_;           // the largest w the speed and acceleration limits allow
  std::vector<double> hp_, hq_, hr_;  // horizontal: alpha in -w hp -+ sqrt(hq - w^2 hr)
  std::vector<double> zp_, zq_;       // vertical:   alpha in -w zp -+ zq
  std::vector<double> speed_;         // |dX/du|, for the arc length of the intervals
  // Per interval i (samples i, i+1):
  std::vector<double> ds_, c_;              // arc length ds and c = 1 / (2 ds)
  std::vector<double> fkq_, fkinv_, fzinv_;  // the limits at sample i+1, for accelerating from sample i
  std::vector<double> bkq_, bkinv_, bzinv_;  // the limits at sample i, for braking to sample i+1
  std::vector<Vec3> tangent_;               // dX/du at the segment ends, for the G1 test at joints
  std::vector<double> w_;                   // the profile: squared speed per sample
  std::vector<double> wb_;                  // the backward pass's result
  std::vector<std::uint8_t> joint_;         // per sample: 1 where the step to the next is a joint of two curves
  std::vector<double> ahead_;               // per interval: a pass's step computed ahead of its chain; its time
  std::vector<double> root_;                // per sample: sqrt(w), the speed
  std::vector<double> special_;             // per sample: 1 where sample_limits' branches decide its limits, 2
                                            // where its coupled bound lies below the cap
  std::vector<double> coupled_;             // those samples' limits, packed, and their coupled bounds
  std::vector<std::size_t> coupled_index_;  // and where they are in the curve
  std::vector<double> weights_;             // the Bernstein weights of a refined curve's samples
  std::vector<std::size_t> first_, intervals_;  // per segment: index of its first sample, its interval count
  std::vector<CuspDips> dips_;                  // per curve: where |dX/du| has its minima (the cusp guard)
  struct SampledCurve {  // what was sampled last at a position of the path, so that it can be reused
    CubicBezier curve;
    std::size_t first = 0, count = 0;
    bool planar = false, valid = false;
    double cap_start = 0.0, cap_end = 0.0;  // end caps before corners were applied
  };
  std::vector<SampledCurve> sampled_;
  // The batched engine's workspace: the windows it times in lanes, their dips, and the lane arrays.
  struct Pending {
    std::size_t m = 0, window = 0, first = 0;  // curves, index of the window, of its first curve's dips
    bool planar = false;                        // at one altitude: the planar kernels, as run() chooses them
  };
  std::vector<Pending> batch_;
  std::vector<CuspDips> lane_dips_;
  std::vector<std::size_t> lane_intervals_, lane_first_;
  std::vector<double> lanes_;
  std::vector<double> lane_scratch_;  // 3D lanes: one curve's weights, one lane's samples, the packed climbing ones
  std::vector<std::size_t> lane_index_;
};

}  // namespace survplan
