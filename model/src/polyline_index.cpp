#include "survplan/model/polyline_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace survplan {
namespace {
constexpr std::size_t kChunk = 64;
constexpr std::size_t kMaxCellsPerChunk = 64;  // a chunk whose box covers more cells is looked at by every query

double box_distance2(const Vec3& lo, const Vec3& hi, const Vec3& q) {
  return (lo - q).cwiseMax(q - hi).cwiseMax(Vec3::Zero()).squaredNorm();
}
}  // namespace

PolylineIndex::PolylineIndex(const std::vector<TrajectoryState>& states) : states_(states) {
  for (std::size_t first = 0; first + 1 < states.size(); first += kChunk) {
    const std::size_t last = std::min(first + kChunk, states.size() - 1);
    Vec3 lo = states[first].position, hi = lo;
    for (std::size_t k = first; k <= last; ++k) lo = lo.cwiseMin(states[k].position), hi = hi.cwiseMax(states[k].position);
    chunks_.push_back({first, last, lo, hi});
  }
  if (chunks_.size() < 64) return;  // a short polyline: every box is looked at
  std::vector<PlaneBox> boxes;
  for (const Chunk& c : chunks_) boxes.push_back({c.lo.x(), c.lo.y(), c.hi.x(), c.hi.y()});
  grid_ = PlaneGrid(boxes, kMaxCellsPerChunk);
}

void PolylineIndex::scan(const Chunk& c, const Vec3& q, double& best) const {
  for (std::size_t k = c.first; k < c.last; ++k) {
    const Vec3& a = states_[k].position;
    const Vec3 d = states_[k + 1].position - a;
    const double len2 = d.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + u * d - q).norm());
  }
}

double PolylineIndex::distance_within(const Vec3& q, double reach) const {
  if (!grid_.serves(reach)) return distance(q);
  double best = std::numeric_limits<double>::infinity();
  grid_.visit({q.x() - reach, q.y() - reach, q.x() + reach, q.y() + reach}, [&](std::size_t c) {
    const Chunk& chunk = chunks_[c];
    if (std::sqrt(box_distance2(chunk.lo, chunk.hi, q)) < best) scan(chunk, q, best);
  });
  return best <= reach ? best : distance(q);
}

// The chunk whose box is nearest first: its distance prunes nearly every other chunk (20 000 queries on 50 000
// samples scanned most chunks in path order; issue #35, finding 7).
double PolylineIndex::distance(const Vec3& q) const {
  if (states_.size() == 1) return (states_.front().position - q).norm();
  double best = std::numeric_limits<double>::infinity();
  if (chunks_.empty()) return best;
  box_.resize(chunks_.size());
  std::size_t nearest = 0;
  for (std::size_t c = 0; c < chunks_.size(); ++c) {
    box_[c] = box_distance2(chunks_[c].lo, chunks_[c].hi, q);
    if (box_[c] < box_[nearest]) nearest = c;
  }
  scan(chunks_[nearest], q, best);
  for (std::size_t c = 0; c < chunks_.size(); ++c)
    if (c != nearest && box_[c] < best * best) scan(chunks_[c], q, best);
  return best;
}

}  // namespace survplan
