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
  index();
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

// About one plane cell per chunk over the polyline's box; a chunk goes into every cell its box covers, or where
// that is more than kMaxCellsPerChunk, into `everywhere_`.
void PolylineIndex::index() {
  if (chunks_.size() < 64) return;  // a short polyline: every box is looked at
  double x1 = chunks_[0].hi.x(), y1 = chunks_[0].hi.y();
  x0_ = chunks_[0].lo.x(), y0_ = chunks_[0].lo.y();
  for (const Chunk& c : chunks_)
    x0_ = std::min(x0_, c.lo.x()), y0_ = std::min(y0_, c.lo.y()), x1 = std::max(x1, c.hi.x()), y1 = std::max(y1, c.hi.y());
  const double w = std::max(x1 - x0_, 1e-9), h = std::max(y1 - y0_, 1e-9);
  cell_ = std::max({std::sqrt(w * h / static_cast<double>(chunks_.size())), w / 1024.0, h / 1024.0, 1e-9});
  nx_ = static_cast<std::size_t>(w / cell_) + 1, ny_ = static_cast<std::size_t>(h / cell_) + 1;
  cells_.assign(nx_ * ny_, {});
  seen_.assign(chunks_.size(), 0);
  for (std::size_t i = 0; i < chunks_.size(); ++i) {
    const auto a = static_cast<std::size_t>((chunks_[i].lo.x() - x0_) / cell_), b = static_cast<std::size_t>((chunks_[i].hi.x() - x0_) / cell_);
    const auto c = static_cast<std::size_t>((chunks_[i].lo.y() - y0_) / cell_), d = static_cast<std::size_t>((chunks_[i].hi.y() - y0_) / cell_);
    if ((b - a + 1) * (d - c + 1) > kMaxCellsPerChunk) {
      everywhere_.push_back(i);
      continue;
    }
    for (std::size_t y = c; y <= std::min(d, ny_ - 1); ++y)
      for (std::size_t x = a; x <= std::min(b, nx_ - 1); ++x) cells_[y * nx_ + x].push_back(i);
  }
}

double PolylineIndex::distance_within(const Vec3& q, double reach) const {
  if (cells_.empty() || !(reach >= 0.0) || !(reach / cell_ < 64.0)) return distance(q);
  const auto cx = [&](double x) { return std::min(nx_ - 1, static_cast<std::size_t>(std::max(0.0, (x - x0_) / cell_))); };
  const auto cy = [&](double y) { return std::min(ny_ - 1, static_cast<std::size_t>(std::max(0.0, (y - y0_) / cell_))); };
  ++stamp_;
  double best = std::numeric_limits<double>::infinity();
  const auto look = [&](std::size_t c) {
    if (seen_[c] == stamp_) return;
    seen_[c] = stamp_;
    const Chunk& chunk = chunks_[c];
    if (std::sqrt(box_distance2(chunk.lo, chunk.hi, q)) < best) scan(chunk, q, best);
  };
  for (const std::size_t c : everywhere_) look(c);
  for (std::size_t y = cy(q.y() - reach); y <= cy(q.y() + reach); ++y)
    for (std::size_t x = cx(q.x() - reach); x <= cx(q.x() + reach); ++x)
      for (const std::size_t c : cells_[y * nx_ + x]) look(c);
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
