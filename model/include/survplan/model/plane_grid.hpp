#pragma once
// A grid in the plane over boxes, for many queries of "what lies near here": the closest point of a path
// (PathIndex), of a sampled trajectory (PolylineIndex), the balls inside a ball (kept_balls). One grid for all three
// (issue #36; each had its own).
#include <cstddef>
#include <vector>

namespace survplan {

struct PlaneBox {
  double x0, y0, x1, y1;  ///< x0 <= x1, y0 <= y1; a point is a box of no size
};

class PlaneGrid {
public:
  PlaneGrid() = default;
  /// About one cell per box over the boxes' union, at most kMaxCellsPerSide cells a side. A box that covers more
  /// than `max_cells_per_box` cells is in no cell: every query visits it.
  PlaneGrid(const std::vector<PlaneBox>& boxes, std::size_t max_cells_per_box);

  static constexpr std::size_t kMaxCellsPerSide = 2048;
  bool empty() const { return cells_.empty(); }
  /// Whether a query `reach` around a point is worth the grid: within 64 cells of it (beyond, a scan of every box
  /// costs no more), and a finite number at all.
  bool serves(double reach) const { return !cells_.empty() && reach >= 0.0 && reach <= 64.0 * cell_; }

  /// Calls visit(i) once for each box i whose cells meet `query` and for each box in no cell; not for the others
  /// (a box that does not meet the query may be visited: its cells do).
  template <class Visit>
  void visit(const PlaneBox& query, Visit&& visit) const {
    ++stamp_;
    const auto once = [&](std::size_t i) {
      if (seen_[i] == stamp_) return;
      seen_[i] = stamp_;
      visit(i);
    };
    for (const std::size_t i : everywhere_) once(i);
    if (cells_.empty() || !(query.x1 >= x0_ && query.y1 >= y0_ && query.x0 <= x1_ && query.y0 <= y1_)) return;
    const std::size_t cx0 = column(query.x0), cx1 = column(query.x1), cy0 = row(query.y0), cy1 = row(query.y1);
    for (std::size_t y = cy0; y <= cy1; ++y)
      for (std::size_t x = cx0; x <= cx1; ++x)
        for (const std::size_t i : cells_[y * nx_ + x]) once(i);
  }

private:
  std::size_t column(double x) const;
  std::size_t row(double y) const;

  double x0_ = 0.0, y0_ = 0.0, x1_ = 0.0, y1_ = 0.0, cell_ = 1.0;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> cells_;  // box indices per cell, row-major
  std::vector<std::size_t> everywhere_;           // boxes too large for the grid
  mutable std::vector<std::size_t> seen_;         // query stamp per box
  mutable std::size_t stamp_ = 0;
};

}  // namespace survplan
