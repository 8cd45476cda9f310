#include "survplan/lp/linear_program.hpp"

#include <ClpSimplex.hpp>

#include <algorithm>
#include <cmath>

namespace survplan {
namespace {
double clp_bound(double b) { return std::isinf(b) ? (b > 0 ? COIN_DBL_MAX : -COIN_DBL_MAX) : b; }
constexpr int kKeepWorkAreas = 1;  // CLP keeps its work areas between warm solves
}  // namespace

LinearProgram::LinearProgram(int rows, int columns, bool scaled) : model_(std::make_unique<ClpSimplex>()) {
  model_->setLogLevel(0);
  if (!scaled) model_->scaling(0);
  model_->resize(rows, columns);
}

LinearProgram::~LinearProgram() = default;
LinearProgram::LinearProgram(LinearProgram&&) noexcept = default;
LinearProgram& LinearProgram::operator=(LinearProgram&&) noexcept = default;

void LinearProgram::set_column(int column, double lo, double hi) {
  model_->setColumnBounds(column, clp_bound(lo), clp_bound(hi));
}
void LinearProgram::set_cost(int column, double cost) { model_->setObjectiveCoefficient(column, cost); }
void LinearProgram::set_row(int row, double lo, double hi) {
  flush();
  model_->setRowBounds(row, clp_bound(lo), clp_bound(hi));
}

int LinearProgram::add_row(const Terms& terms, double lo, double hi) {
  for (const auto& [c, a] : terms) columns_.push_back(c), elements_.push_back(a);
  starts_.push_back(static_cast<int>(columns_.size()));
  lo_.push_back(clp_bound(lo)), hi_.push_back(clp_bound(hi));
  return model_->numberRows() + static_cast<int>(lo_.size()) - 1;
}

void LinearProgram::add_column(const Terms& elements, double lo, double hi, double cost) {
  flush();
  std::vector<int> rows;
  std::vector<double> values;
  for (const auto& [r, e] : elements) rows.push_back(r), values.push_back(e);
  model_->addColumn(static_cast<int>(rows.size()), rows.data(), values.data(), clp_bound(lo), clp_bound(hi), cost);
}

void LinearProgram::remove_rows(const std::vector<int>& rows) {
  flush();
  model_->deleteRows(static_cast<int>(rows.size()), rows.data());
}

void LinearProgram::set_time_limit(double seconds) { model_->setMaximumSeconds(std::clamp(seconds, 1e-3, 1e7)); }

bool LinearProgram::solve(Start start) {
  flush();
  switch (start) {
    case Start::fresh: model_->initialSolve(); break;
    case Start::dual: model_->dual(); break;
    case Start::dual_warm: model_->dual(0, kKeepWorkAreas); break;
    case Start::primal_warm: model_->primal(0, kKeepWorkAreas); break;
    case Start::primal_values: model_->primal(1, kKeepWorkAreas); break;
  }
  solved_ = true;
  return optimal();
}

bool LinearProgram::optimal() const { return solved_ && model_->isProvenOptimal(); }
int LinearProgram::rows() const { return model_->numberRows(); }
double LinearProgram::objective() const { return model_->objectiveValue(); }
const double* LinearProgram::primal() const { return model_->primalColumnSolution(); }
const double* LinearProgram::duals() const { return model_->dualRowSolution(); }

void LinearProgram::flush() {
  if (lo_.empty()) return;
  model_->addRows(static_cast<int>(lo_.size()), lo_.data(), hi_.data(), starts_.data(), columns_.data(),
                  elements_.data());
  lo_.clear(), hi_.clear(), columns_.clear(), elements_.clear(), starts_.assign(1, 0);
}

}  // namespace survplan
