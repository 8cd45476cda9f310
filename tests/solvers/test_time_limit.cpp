// The deadline: with --time-limit T every solver returns within max(5 %, 0.2 s) of T, with a verified tour or the
// message that it has none. On 500 locations (the paper's density) only aa finishes by itself within 2 s.
#include <gtest/gtest.h>

#include <chrono>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "survplan/system/error.hpp"
#include "survplan/model/instance_generator.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {
namespace {

#ifdef SURVPLAN_SANITIZED
constexpr double kSlack = 1.5;  // ASan and UBSan make the final evaluation several times slower
#else
constexpr double kSlack = 0.2;  // max(5 % of 2 s, 0.2 s)
#endif

class TimeLimit : public testing::TestWithParam<std::string> {};

// The solver's result under a 2-s limit, and the wall time the call took.
std::pair<SolverResult, double> solve_in_two_seconds(const std::string& solver, const Problem& p) {
  SolverOptions o;
  o.time_limit_s = 2.0;
  const auto start = std::chrono::steady_clock::now();
  SolverResult r = make_solver(solver)->solve(p, o);
  return {std::move(r), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

// One of the two answers of a 2-s solve without a tour: none found, or one found whose evaluation and
// verification could not end in time (under the sanitizers at 500 locations, at 2·10^4 in any build).
bool says_no_tour_within_two_seconds(const std::string& message) {
  if (message == "no feasible tour within 2 s") return true;
  const std::string found = "no feasible tour within 2 s: the tour found by then (";
  const std::string late = " segments) could not be evaluated and verified in time";
  return message.rfind(found, 0) == 0 && message.size() > found.size() + late.size() &&
         message.compare(message.size() - late.size(), late.size(), late) == 0;
}

TEST_P(TimeLimit, ReturnsWithinTheLimitOn500Locations) {
  // 22 locations per 100 m x 60 m, as the paper's instance: 476 m x 286 m for 500.
  const Problem p{random_instance(500, 476.0, 286.0, 5.0, 5.0, 1), 2.5, {}};
  const auto [r, wall] = solve_in_two_seconds(GetParam(), p);
  EXPECT_LE(wall, 2.0 + kSlack) << GetParam();
  EXPECT_NEAR(r.stats.wall_s, wall, 0.05);
  if (r.stats.feasible) {
    EXPECT_TRUE(verify(p, r.solution).ok());
    EXPECT_EQ(r.solution.sequence.size(), p.instance.size());
  } else {
    EXPECT_TRUE(says_no_tour_within_two_seconds(r.stats.message)) << GetParam() << ": " << r.stats.message;
    EXPECT_TRUE(r.solution.path.empty());
  }
}

std::string test_name(const testing::TestParamInfo<std::string>& solver) {
  std::string name = solver.param;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(EverySolver, TimeLimit, testing::ValuesIn(solver_names()), test_name);

// At 2·10^4 locations (issue #35, finding 7: stop-and-go took 25.3 s, cetsp 32.7 s, aa 32.6 s, order-search 16.7 s
// of a 2-s limit): the solvers that have a tour by then return it verified, or say that it could not be verified
// in time; never later. bench/deadlines_at_scale.sh runs every solver and the bounds at 2·10^4 and 10^5.
class TimeLimitAtScale : public TimeLimit {};

TEST_P(TimeLimitAtScale, ReturnsWithinTheLimitOn20000Locations) {
  static const Problem p{random_instance(20000, 3000.0, 3000.0, 5.0, 5.0, 1), 1.0, {}};
  const auto [r, wall] = solve_in_two_seconds(GetParam(), p);
  EXPECT_LE(wall, 2.0 + kSlack) << GetParam();
  if (r.stats.feasible) {
    EXPECT_EQ(r.solution.sequence.size(), p.instance.size());
  } else {
    EXPECT_TRUE(says_no_tour_within_two_seconds(r.stats.message)) << GetParam() << ": " << r.stats.message;
    EXPECT_TRUE(r.solution.path.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(FastSolvers, TimeLimitAtScale, testing::Values("stop-and-go", "cetsp", "order-search", "aa"),
                         test_name);

TEST(TimeLimit, TheEvaluationEndsInTimeForTheFileToBeWritten) {
  // The last moment of the evaluation: the limit and half its grace, less the writing of what the tour holds.
  const SolveClock clock;
  EXPECT_FALSE(clock.hard_deadline(2.0, 100, 100).expired());
  EXPECT_GT(clock.hard_deadline(2.0, 100, 100).remaining_s(), 2.0);
  EXPECT_LT(clock.hard_deadline(2.0, 200000, 100000).remaining_s(), 1.5);
  EXPECT_TRUE(clock.hard_deadline(2.0, 2'000'000, 100000).expired());
  EXPECT_FALSE(clock.hard_deadline(std::nullopt, 2'000'000, 100000).limited());
  EXPECT_DOUBLE_EQ(time_limit_grace_s(2.0), 0.2);
  EXPECT_DOUBLE_EQ(time_limit_grace_s(60.0), 3.0);
}

TEST(TimeLimit, ABadLimitIsRefused) {
  const Problem p{random_instance(5, 50.0, 50.0, 5.0, 5.0, 1), 0.0, {}};
  SolverOptions o;
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    o.time_limit_s = bad;
    EXPECT_THROW(make_solver("aa")->solve(p, o), InputError) << bad;
  }
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// Deadlines saturate: a limit of 1e10 s (beyond what the clock's nanoseconds hold) is no limit, not an
// overflowed one that expired at once.
TEST(TimeLimit, AHugeLimitIsNoLimit) {
  EXPECT_FALSE(Deadline::after(1e10).limited());
  EXPECT_FALSE(Deadline::after(1e300).expired());
  EXPECT_TRUE(Deadline::after(-1.0).expired());
  EXPECT_GT(Deadline::after(100.0).remaining_s(), 99.0);
  const Problem p{random_instance(22, 100.0, 60.0, 5.0, 5.0, 1), 2.5, {}};
  SolverOptions huge;
  huge.time_limit_s = 1e10;
  huge.params = {{"epochs", "20"}};
  SolverOptions none = huge;
  none.time_limit_s.reset();
  const SolverResult a = make_solver("som-bezier")->solve(p, huge), b = make_solver("som-bezier")->solve(p, none);
  ASSERT_TRUE(a.stats.feasible) << a.stats.message;
  EXPECT_EQ(a.solution.tte_s, b.solution.tte_s);
  EXPECT_FALSE(a.stats.timed_out);
}

}  // namespace
}  // namespace survplan
