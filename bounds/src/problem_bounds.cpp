#include "survplan/bounds/problem_bounds.hpp"

#include <algorithm>
#include <chrono>

namespace survplan {

ProblemBounds problem_bounds(const Problem& problem, std::optional<double> time_limit_s, double gap) {
  const auto start = std::chrono::steady_clock::now();
  ProblemBounds b;
  b.planar = problem.instance.planar();
  CetspOptions options;
  options.gap = gap;
  const Deadline whole = time_limit_s ? Deadline::after(*time_limit_s) : Deadline{};
  options.deadline = b.planar ? whole : whole.share(0.5);
  b.tour = solve_cetsp(problem, options);
  if (!b.planar) {
    options.horizontal = true;
    options.deadline = whole;
    b.horizontal = solve_cetsp(problem, options);
  }
  b.tte = tte_lower_bound(problem, b.horizontal_lb_m());
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return b;
}

}  // namespace survplan
