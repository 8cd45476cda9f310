#pragma once
// The profiler's memory, grouped by what it describes (structure of arrays, docs/tte.md). It grows to the largest
// path seen and is reused, so that repeated evaluations allocate nothing.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "survplan/model/bezier.hpp"
#include "survplan/model/velocity_profile.hpp"

namespace survplan::detail {

// An allocator that leaves new elements uninitialised: every array is written before it is read, and a path of a
// million samples would otherwise zero 180 MB on every new profiler.
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <class U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using Array = std::vector<double, UninitialisedAllocator<double>>;

// Per sample: what the limits allow there (profile::SampleLimits, one array per field).
struct SampleArrays {
  Array speed;       // |dX/du|, for the arc length of the intervals
  Array cap;         // the largest w the speed and acceleration limits allow
  Array hp, hq, hr;  // horizontal: alpha in -w hp -+ sqrt(hq - w^2 hr)
  Array zp, zq;      // vertical:   alpha in -w zp -+ zq
  Array kind;        // what the vector loop left undecided (profile::kDecided, ...)
};

// Per interval i (samples i, i + 1): its arc length and the coefficients of the limits at its far ends.
struct IntervalArrays {
  Array ds, c;                                       // arc length ds and c = 1 / (2 ds)
  Array forward_kq, forward_kinv, forward_zinv;      // at sample i + 1, accelerating from sample i
  Array backward_kq, backward_kinv, backward_zinv;  // at sample i, braking to sample i + 1
};

// The passes' values.
struct PassArrays {
  Array w;             // per sample: the profile, squared speed; the forward pass's result
  Array backward;      // per sample: the backward pass's result
  std::vector<std::uint8_t> joint;   // per sample: 1 where the step to the next is a joint of two curves
  Array candidate;     // per interval: a pass's step computed ahead of its chain
  Array root;          // per sample: sqrt(w), the speed
  Array dt;            // per interval: its time
};

// What was sampled last at a position of the path, so that an unchanged curve is not sampled again.
struct SampledCurve {
  CubicBezier curve;
  std::size_t first = 0, count = 0;
  bool planar = false, valid = false;
  double cap_start = 0.0, cap_end = 0.0;  // end caps before corners were applied
};

// Where each segment's samples lie: segment s has intervals[s] intervals from sample first[s]; a joint's sample is
// there once for each side.
struct Layout {
  std::vector<std::size_t> first, intervals;
  std::vector<CuspDips> dips;         // per curve: where |dX/du| has its minima (the cusp guard)
  std::vector<Vec3> tangent;          // dX/du at both ends of each segment, for the G1 test at joints
  std::vector<SampledCurve> sampled;  // per position
};

// The Bernstein weights of the derivative at the sample parameters: the uniform ones (u_j = j / K), precomputed,
// and a refined curve's, made when needed (u, then the three weights).
struct Weights {
  std::vector<double> tau, w0, w1, w2;
  std::vector<double> refined;
};

// The climbing samples whose coupled bound lies below the cap: their limits packed for the vector loop, its results,
// and where they are in the curve.
struct CoupledSamples {
  std::vector<double> packed;
  std::vector<std::size_t> index;
};

struct ProfileWorkspace {
  SampleArrays samples;
  IntervalArrays intervals;
  PassArrays passes;
  Layout layout;
  Weights weights;
  CoupledSamples coupled;

  // Room for n samples of `segments` segments.
  void resize(std::size_t n, std::size_t segments);
};

}  // namespace survplan::detail
