#include "survplan/model/plane_grid.hpp"

#include <algorithm>
#include <cmath>

namespace survplan {

PlaneGrid::PlaneGrid(const std::vector<PlaneBox>& boxes, std::size_t max_cells_per_box) : seen_(boxes.size(), 0) {
  if (boxes.empty()) return;
  x0_ = boxes[0].x0, y0_ = boxes[0].y0, x1_ = boxes[0].x1, y1_ = boxes[0].y1;
  for (const PlaneBox& b : boxes)
    x0_ = std::min(x0_, b.x0), y0_ = std::min(y0_, b.y0), x1_ = std::max(x1_, b.x1), y1_ = std::max(y1_, b.y1);
  const double w = std::max(x1_ - x0_, 1e-9), h = std::max(y1_ - y0_, 1e-9);
  const auto per_side = static_cast<double>(kMaxCellsPerSide);
  cell_ = std::max({std::sqrt(w * h / static_cast<double>(boxes.size())), w / per_side, h / per_side, 1e-9});
  nx_ = static_cast<std::size_t>(w / cell_) + 1, ny_ = static_cast<std::size_t>(h / cell_) + 1;
  cells_.assign(nx_ * ny_, {});
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const std::size_t cx0 = column(boxes[i].x0), cx1 = column(boxes[i].x1), cy0 = row(boxes[i].y0), cy1 = row(boxes[i].y1);
    if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) > max_cells_per_box) {
      everywhere_.push_back(i);
      continue;
    }
    for (std::size_t y = cy0; y <= cy1; ++y)
      for (std::size_t x = cx0; x <= cx1; ++x) cells_[y * nx_ + x].push_back(i);
  }
}

std::size_t PlaneGrid::column(double x) const {
  return static_cast<std::size_t>(std::clamp((x - x0_) / cell_, 0.0, static_cast<double>(nx_ - 1)));
}

std::size_t PlaneGrid::row(double y) const {
  return static_cast<std::size_t>(std::clamp((y - y0_) / cell_, 0.0, static_cast<double>(ny_ - 1)));
}

}  // namespace survplan
