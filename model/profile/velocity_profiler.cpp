// VelocityProfiler: lays a path out in samples, samples it, runs the passes (docs/tte.md).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "stages.hpp"
#include "survplan/system/error.hpp"

namespace survplan {
namespace {

using profile::kUnbounded;

// Joints whose tangents differ by more than this angle [rad] are corners, where the vehicle has to stop. A smaller
// kink changes the velocity's direction by at most 2e-5 v, e.g. 1e-4 m/s at 5 m/s.
constexpr double kG1Tolerance = 2e-5;

double boundary_w(double speed) { return std::isinf(speed) ? kUnbounded : speed * speed; }

bool is_g1(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (na <= profile::kTinySpeed || nb <= profile::kTinySpeed) return false;
  return a.dot(b) > 0.0 && a.cross(b).norm() <= kG1Tolerance * na * nb;
}

}  // namespace

VelocityProfiler::VelocityProfiler(const VehicleLimits& limits, const ProfileOptions& options)
    : limits_(limits), options_(options), work_(std::make_unique<detail::ProfileWorkspace>()) {
  limits_.validate();
  if (options_.samples_per_segment < 2 || options_.samples_per_segment > 1'000'000) {
    throw InputError("samples per segment must be between 2 and 1000000, got " +
                     std::to_string(options_.samples_per_segment));
  }
  if (options_.max_refinement < 1 || options_.max_refinement > 4096) {
    throw InputError("maximal refinement must be between 1 and 4096, got " + std::to_string(options_.max_refinement));
  }
  const auto k = static_cast<std::size_t>(options_.samples_per_segment);
  detail::Weights& u = work_->weights;
  u.w0.resize(k + 1), u.w1.resize(k + 1), u.w2.resize(k + 1), u.tau.resize(k + 1);
  for (std::size_t j = 0; j <= k; ++j) {
    const double t = static_cast<double>(j) / static_cast<double>(k), s = 1.0 - t;
    u.tau[j] = t, u.w0[j] = s * s, u.w1[j] = 2.0 * s * t, u.w2[j] = t * t;
  }
}

VelocityProfiler::~VelocityProfiler() = default;
VelocityProfiler::VelocityProfiler(VelocityProfiler&&) noexcept = default;
VelocityProfiler& VelocityProfiler::operator=(VelocityProfiler&&) noexcept = default;

const char* VelocityProfiler::instruction_set() { return profile::loop_engine().isa; }

template <class SegmentAt>
double VelocityProfiler::run(std::size_t m, SegmentAt&& segment_at, BoundarySpeeds speeds) {
  detail::ProfileWorkspace& work = *work_;
  detail::Layout& layout = work.layout;
  const std::size_t k = static_cast<std::size_t>(options_.samples_per_segment);
  constexpr bool kCurves = std::is_same_v<std::decay_t<decltype(segment_at(0))>, CubicBezier>;
  auto bezier_of = [&](std::size_t s) -> const CubicBezier* {
    const auto& seg = segment_at(s);
    if constexpr (kCurves) return &seg;
    else return std::get_if<CubicBezier>(&seg);
  };
  std::vector<std::size_t>& first = layout.first;
  std::vector<std::size_t>& intervals = layout.intervals;
  std::vector<detail::SampledCurve>& sampled = layout.sampled;
  if (first.size() < m + 1) first.resize(m + 1), intervals.resize(m), layout.dips.resize(m), sampled.resize(m);
  // A curve identical to the one last sampled at the same position is not sampled again (local optimisation
  // changes one or two curves of a window at a time); the arrays still hold its samples.
  auto cached = [&](std::size_t s, const CubicBezier* c) { return c && sampled[s].valid && sampled[s].curve.b == c->b; };
  first[0] = 0;
  for (std::size_t s = 0; s < m; ++s) {
    const CubicBezier* c = bezier_of(s);
    intervals[s] = cached(s, c) ? sampled[s].count : c ? detail::intervals_for(*c, layout.dips[s], options_) : k;
    first[s + 1] = first[s] + intervals[s] + 1;
  }
  if (first[m] > kMaxProfileSamples) {
    // A long or cusp-ridden path: refine near-cusps less, so that memory and time stay bounded. Less refinement
    // is pessimistic, never optimistic (docs/tte.md, "Near-cusps").
    std::size_t most = static_cast<std::size_t>(options_.max_refinement);
    auto total = [&](std::size_t c) {
      std::size_t sum = m;
      for (std::size_t s = 0; s < m; ++s) sum += std::min(intervals[s], k * c);
      return sum;
    };
    while (most > 1 && total(most) > kMaxProfileSamples) most /= 2;
    for (std::size_t s = 0; s < m; ++s) {
      if (intervals[s] > k * most) intervals[s] = k * most, sampled[s].valid = false;
    }
    // Still too long (10^4 or more segments): the lines and arcs, whose limits are the same all along, share what
    // the curves leave, down to kFewestStraight intervals each. On them fewer samples only place the switch from
    // accelerating to cruising less finely, which is pessimistic, never optimistic (issue #35, finding 7: a
    // 10^5-location tour held 2·10^7 samples, 3.5 GB).
    if constexpr (!kCurves) {
      std::size_t kept = m, straight = 0;  // the samples that stay: every segment's first, the curves' intervals
      for (std::size_t s = 0; s < m; ++s) bezier_of(s) ? kept += intervals[s] : ++straight;
      if (straight > 0 && kept + straight * k > kMaxProfileSamples) {
        const std::size_t left = kMaxProfileSamples > kept ? kMaxProfileSamples - kept : 0;
        const std::size_t each = std::clamp<std::size_t>(left / straight, kFewestStraight, k);
        for (std::size_t s = 0; s < m; ++s)
          if (!bezier_of(s)) intervals[s] = each;
      }
    }
    for (std::size_t s = 0; s < m; ++s) first[s + 1] = first[s] + intervals[s] + 1;
  }
  work.resize(first[m], m);
  // Constant altitude throughout: the horizontal-only kernels apply (docs/tte.md, "The planar case").
  bool planar = true;
  double z = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t s = 0; s < m && planar; ++s) {
    if (const CubicBezier* c = bezier_of(s)) {
      if (s == 0) z = c->b[0].z();
      for (const Vec3& p : c->b) planar = planar && p.z() == z;
    } else if constexpr (!kCurves) {
      if (s == 0) z = start_point(segment_at(s)).z();
      planar = planar && derivative(segment_at(s), 0.0).z() == 0.0 && start_point(segment_at(s)).z() == z;
    }
  }
  detail::Array& cap = work.samples.cap;
  std::vector<Vec3>& tangent = layout.tangent;
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t at = first[s], count = intervals[s];
    detail::SampledCurve& record = sampled[s];
    if (const CubicBezier* c = bezier_of(s)) {
      tangent[2 * s] = 3.0 * (c->b[1] - c->b[0]);
      tangent[2 * s + 1] = 3.0 * (c->b[3] - c->b[2]);
      if (cached(s, c) && record.first == at && record.planar == planar) {
        cap[at] = record.cap_start, cap[at + count] = record.cap_end;  // undo an earlier corner
        continue;
      }
      detail::sample_bezier(work, limits_, options_, *c, layout.dips[s], at, count, planar);
      detail::set_intervals(work, limits_, at, count, planar);
      record = {*c, at, count, planar, true, cap[at], cap[at + count]};
    } else {
      if constexpr (!kCurves) {
        detail::sample_segment(work, limits_, segment_at(s), at, count);
        tangent[2 * s] = derivative(segment_at(s), 0.0);
        tangent[2 * s + 1] = derivative(segment_at(s), 1.0);
      }
      detail::set_intervals(work, limits_, at, count, planar);
      record.valid = false;
    }
  }
  // Records of positions beyond this path whose samples lay where this call wrote are stale: a later path with
  // the same layout must not reuse them.
  for (std::size_t t = m; t < sampled.size(); ++t) {
    if (sampled[t].first < first[m]) sampled[t].valid = false;
  }
  // A corner (no common tangent) is passed at rest.
  for (std::size_t s = 0; s + 1 < m; ++s) {
    if (!is_g1(tangent[2 * s + 1], tangent[2 * s + 2])) cap[first[s + 1] - 1] = cap[first[s + 1]] = 0.0;
  }
  const std::size_t n = first[m];
  detail::Array& w = work.passes.w;
  std::copy_n(cap.begin(), n, w.begin());
  w[0] = std::min(w[0], boundary_w(speeds.entry));
  w[n - 1] = std::min(w[n - 1], boundary_w(speeds.exit));
  return planar ? detail::run_passes<true>(work, limits_, m) : detail::run_passes<false>(work, limits_, m);
}

// Eq. 6, the objective of Problem 2.1: the TTE of the closed tour, one profile over all its curves (the sum of the
// curves' times, their joint speeds shared), at rest at the depot at both ends.
double VelocityProfiler::travel_time(const Path& path) {
  if (path.empty()) return 0.0;
  return run(path.size(), [&](std::size_t s) -> const Segment& { return path.segments[s]; }, {0.0, 0.0});
}

double VelocityProfiler::travel_time(std::span<const CubicBezier> curves, BoundarySpeeds speeds) {
  if (curves.empty()) return 0.0;
  return run(curves.size(), [&](std::size_t s) -> const CubicBezier& { return curves[s]; }, speeds);
}

Trajectory VelocityProfiler::trajectory(const Path& path) {
  if (path.empty()) return {};
  travel_time(path);
  const detail::Layout& layout = work_->layout;
  const detail::Array& w = work_->passes.w;
  const detail::Array& ds = work_->intervals.ds;
  std::vector<Trajectory::Knot> knots;
  knots.reserve(layout.first[path.size()]);
  double t = 0.0;
  for (std::size_t s = 0; s < path.size(); ++s) {
    double arc = 0.0;
    const std::size_t count = layout.intervals[s];
    for (std::size_t j = 0; j <= count; ++j) {
      const std::size_t i = layout.first[s] + j;
      if (j > 0) {
        const double v = std::sqrt(w[i - 1]) + std::sqrt(w[i]);
        if (v > 0.0) t += 2.0 * ds[i - 1] / v;
        arc += ds[i - 1];
      }
      knots.push_back({s, static_cast<double>(j) / static_cast<double>(count), arc, w[i], t});
    }
  }
  return Trajectory(path, std::move(knots));
}

}  // namespace survplan
