#pragma once
// SOM-Bezier's local optimisation of the chain (paper Sec. III, step 4; som_bezier.cpp holds the learning), and
// what it shares with the learner: the settings, a neuron of the ring. Included by som_bezier.cpp only.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "survplan/model/bezier.hpp"
#include "survplan/model/limits.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/system/deadline.hpp"

namespace survplan::som {

inline constexpr double kPi = std::numbers::pi;

// What the parameters set (the table below), and the steps and lengths derived from them for a vehicle.
struct Settings {
  int runs, epochs, ring_factor, samples, refinement, local_samples, local_refinement, local_passes, local_window,
      local_max_steps;
  double mu, alpha, gain_per_location, gain_offset, ring_radius, target_ratio, angle_step, tangent_min,
      tangent_max, length_step, convergence, local_growth, local_sigma;
  bool final_polish, keep_best, split_insertion, closest_waypoints, fixed_steps, chord_tangents;
};

// A neuron of the ring with the location it won this epoch (-1: none) and its adaptation target s_p; `heading` is
// heading_direction(theta, psi), set wherever those change, so that the winner search and the local optimisation
// form their curves without its sines and cosines.
struct Node {
  Neuron neuron;
  int location = -1;
  Vec3 target = Vec3::Zero();
  Vec3 heading = Vec3::Zero();
};

inline double heading_of(const Vec3& d) { return std::atan2(d.y(), d.x()); }
inline double climb_of(const Vec3& d) { return std::atan2(d.z(), std::hypot(d.x(), d.y())); }

// The hill climbing of one variable (the paper's step 4): propose() moves to the next candidate, outcome() takes
// whether it was better. Each direction (+ then -) takes steps while they improve;
// after a failure a grown stride falls back to `step`, a failure at `step` ends the direction; the second
// direction runs only if the first never moved.
struct Climb {
  double value = 0.0, step = 0.0, stride = 0.0, lo = 0.0, hi = 0.0, growth = 1.0, candidate = 0.0;
  bool wraps = false, moved = false, done = false;
  int direction = 0, steps = 0, max_steps = 0;

  // Moves to the next candidate; false when the climb is over.
  bool propose() {
    while (!done) {
      if (direction > 1) {
        done = true;
        break;
      }
      if (steps >= max_steps) {
        end_direction();
        continue;
      }
      double next = value + (direction == 0 ? 1.0 : -1.0) * stride;
      next = wraps ? std::remainder(next, 2.0 * kPi) : std::clamp(next, lo, hi);
      if (next == value) {
        end_direction();
        continue;
      }
      candidate = next;
      return true;
    }
    return false;
  }
  void outcome(bool better) {
    if (better) {
      value = candidate, moved = true, ++steps;
      stride = std::min(stride * growth, step * 64.0);
    } else if (stride == step) {
      end_direction();
    } else {
      stride = step;
    }
  }

private:
  void end_direction() {
    if (moved) done = true;
    else ++direction, stride = step;
  }
};

// The paper's step 4, local optimisation of the chain (the paper calls it LIO; not the Dubins baseline `lio`):
// theta, psi, l_a, l_b of every neuron by hill climbing of one variable at a time, each candidate scored by the
// travel time of the window of curves around the neuron.
class ChainOptimiser {
public:
  ChainOptimiser(const Settings& s, const VehicleLimits& limits, bool planar, std::int64_t& evaluations)
      : s_(s),
        planar_(planar),
        profiler_(limits, {s.local_samples, s.local_refinement}),
        evaluations_(evaluations) {}

  // Passes over the ring; false when the deadline stopped it.
  bool run(std::vector<Node>& ring, std::size_t depot, int passes, const Deadline& deadline) {
    for (int pass = 0; pass < passes; ++pass) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        if (deadline.expired()) return false;
        optimise(ring, depot, i);
      }
    }
    return true;
  }

private:
  // The curves between neurons i - w and i + w, appended to curves_, cut into pieces at the depot (where the
  // vehicle is at rest); the window's other ends are left free (BoundarySpeeds::kFreeSpeed), as in the authors'
  // code. Pieces are (first curve, curve count, speeds).
  struct Piece {
    std::size_t first, count;
    BoundarySpeeds speeds;
  };
  void append_window(const std::vector<Node>& ring, std::size_t depot, std::size_t i) {
    const std::size_t m = ring.size();
    const std::size_t w = std::min<std::size_t>(static_cast<std::size_t>(s_.local_window), std::max<std::size_t>(1, m / 2));
    const std::size_t first = (i + m * w - w) % m;
    constexpr double kFree = BoundarySpeeds::kFreeSpeed;
    double entry = first == depot ? 0.0 : kFree;
    std::size_t start = curves_.size();
    for (std::size_t k = 0; k < 2 * w; ++k) {
      const std::size_t a = (first + k) % m, b = (a + 1) % m;
      if (k > 0 && a == depot) {
        pieces_.push_back({start, curves_.size() - start, {entry, 0.0}});
        start = curves_.size();
        entry = 0.0;
      }
      curves_.push_back(curve_between(ring[a].neuron, ring[a].heading, ring[b].neuron, ring[b].heading));
    }
    const std::size_t last = (first + 2 * w) % m;
    pieces_.push_back({start, curves_.size() - start, {entry, last == depot ? 0.0 : kFree}});
  }

  std::span<const CubicBezier> curves_of(const Piece& p) const { return {curves_.data() + p.first, p.count}; }

  // Travel time of the window around neuron i: the sum of its pieces.
  double window_time(const std::vector<Node>& ring, std::size_t depot, std::size_t i) {
    curves_.clear(), pieces_.clear();
    append_window(ring, depot, i);
    double total = 0.0;
    for (const Piece& p : pieces_) total += profiler_.travel_time(curves_of(p), p.speeds), ++evaluations_;
    return total;
  }

  // The climb of one variable from its current value, each candidate scored by its window's travel time.
  void climb(std::vector<Node>& ring, std::size_t depot, std::size_t i, double Neuron::*variable, double step,
             double lo, double hi, bool wraps, double& best) {
    Neuron& neuron = ring[i].neuron;
    Vec3& heading = ring[i].heading;
    if (!s_.fixed_steps) step = 0.005 * std::abs(neuron.*variable);  // the authors' rule (`local_steps` = relative)
    if (!(step > 0.0)) return;
    Climb state;
    state.value = neuron.*variable, state.step = state.stride = step, state.lo = lo, state.hi = hi;
    state.growth = s_.local_growth, state.wraps = wraps, state.max_steps = s_.local_max_steps;
    const bool turns = variable == &Neuron::theta || variable == &Neuron::psi;  // the heading changes with it
    if (!state.propose()) return;
    do {
      neuron.*variable = state.candidate;
      if (turns) heading = heading_direction(neuron.theta, neuron.psi);
      const double t = window_time(ring, depot, i);
      const bool better = t < best - 1e-12;
      if (better) best = t;
      state.outcome(better);
    } while (state.propose());
    neuron.*variable = state.value;
    if (turns) heading = heading_direction(neuron.theta, neuron.psi);
    if (state.moved) any_ = true;
  }

  // One hill-climbing round over the neuron's variables; true if any moved.
  bool optimise(std::vector<Node>& ring, std::size_t depot, std::size_t i) {
    double best = window_time(ring, depot, i);
    any_ = false;
    climb(ring, depot, i, &Neuron::theta, s_.angle_step, 0.0, 0.0, true, best);
    if (!planar_) climb(ring, depot, i, &Neuron::psi, s_.angle_step, -0.49 * kPi, 0.49 * kPi, false, best);
    climb(ring, depot, i, &Neuron::l_a, s_.length_step, s_.tangent_min, s_.tangent_max, false, best);
    climb(ring, depot, i, &Neuron::l_b, s_.length_step, s_.tangent_min, s_.tangent_max, false, best);
    return any_;
  }

  const Settings& s_;
  bool planar_;
  VelocityProfiler profiler_;
  std::int64_t& evaluations_;
  std::vector<CubicBezier> curves_;
  std::vector<Piece> pieces_;
  bool any_ = false;
};

}  // namespace survplan::som
