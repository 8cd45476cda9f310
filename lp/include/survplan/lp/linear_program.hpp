#pragma once
// One wrapper over CLP's simplex for every linear program of the project (issue #36: refine's cut program, the
// order bound's leg LPs and its restricted master each drove ClpSimplex their own way). Rows added are gathered
// and handed to CLP in one call before the next solve, removal or read of the rows; infinite row bounds become
// CLP's. The solve's status is checked here: solve() says whether the program was solved to proven optimality,
// and the values are read only then.
#include <memory>
#include <utility>
#include <vector>

class ClpSimplex;

namespace survplan {

using Terms = std::vector<std::pair<int, double>>;  ///< (column, coefficient) of one row, or (row, element) of a column

class LinearProgram {
public:
  /// `rows` rows of bounds [0, 0] and `columns` columns of bounds [0, inf) and cost 0; `scaled` false turns CLP's
  /// scaling off, which is not kept up to date for rows added later (warm solves then go astray).
  LinearProgram(int rows, int columns, bool scaled);
  ~LinearProgram();
  LinearProgram(LinearProgram&&) noexcept;
  LinearProgram& operator=(LinearProgram&&) noexcept;

  void set_column(int column, double lo, double hi);
  void set_cost(int column, double cost);
  void set_row(int row, double lo, double hi);
  /// A row lo <= terms . x <= hi; its index.
  int add_row(const Terms& terms, double lo, double hi);
  /// A column lo <= x <= hi of `cost` with `elements` in its rows.
  void add_column(const Terms& elements, double lo, double hi, double cost);
  void remove_rows(const std::vector<int>& rows);
  /// At most this long a solve [s] (1 ms to 10^7 s).
  void set_time_limit(double seconds);

  /// How a solve starts: from scratch (CLP's initialSolve), by the dual simplex (from scratch the first time, from
  /// the last basis after), by the primal simplex from the last basis, or by the primal simplex from the last values.
  enum class Start { fresh, dual, dual_warm, primal_warm, primal_values };
  /// True when solved to proven optimality.
  bool solve(Start start);
  /// Whether solve() ran at least once (the warm starts need a basis), and whether its last run was optimal.
  bool solved() const { return solved_; }
  bool optimal() const;

  int rows() const;
  double objective() const;
  const double* primal() const;  ///< the columns' values, after an optimal solve
  const double* duals() const;   ///< the rows' multipliers, after an optimal solve

private:
  void flush();
  std::unique_ptr<ClpSimplex> model_;
  bool solved_ = false;
  std::vector<double> lo_, hi_, elements_;
  std::vector<int> starts_{0}, columns_;
};

}  // namespace survplan
