// SolverOptions::trace (solvers/src/incumbents.cpp): every improvement of the best verified tour, the last at the
// TTE the solve reports, for every method.
#include <gtest/gtest.h>

#include "survplan/formats/instance_file.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/solvers/solver.hpp"

namespace survplan {
namespace {

struct Traced : testing::TestWithParam<const char*> {};

TEST_P(Traced, EachPointIsFasterAndTheLastIsTheSolution) {
  const Problem problem{read_instance(std::string(SURVPLAN_INSTANCES) + "/paper22-2d.txt"), 2.5, {}};
  SolverOptions options;
  options.trace = true;
  options.time_limit_s = 1.0;
  const auto solver = make_solver(GetParam());
  const SolverResult r = solver->solve(problem, options);
  ASSERT_TRUE(r.stats.feasible) << r.stats.message;
  ASSERT_FALSE(r.trace.empty());
  for (std::size_t k = 1; k < r.trace.size(); ++k) {
    EXPECT_LT(r.trace[k].tte_s, r.trace[k - 1].tte_s) << k;
    EXPECT_GE(r.trace[k].cpu_s, r.trace[k - 1].cpu_s) << k;
    EXPECT_GE(r.trace[k].wall_s, r.trace[k - 1].wall_s) << k;
  }
  EXPECT_EQ(r.trace.back().tte_s, r.solution.tte_s);
  EXPECT_EQ(r.trace.back().length_m, r.solution.length_m);
  EXPECT_LE(r.trace.back().cpu_s, r.stats.cpu_s + 1e-9);
  EXPECT_GT(r.trace.front().cpu_s, 0.0);
  // The returned tour is the one the trace ends at, and it passes the verifier the solve ran.
  EXPECT_EQ(verify(problem, r.solution).ok(), true);
}

INSTANTIATE_TEST_SUITE_P(EverySolver, Traced,
                         testing::Values("som-bezier", "aa", "lio", "som-dubins", "memetic", "stop-and-go", "cetsp",
                                         "refine", "order-search"));

TEST(Trace, TheIterativeMethodsRecordTheirImprovementsAndAnUntracedSolveIsUnchanged) {
  const Problem problem{read_instance(std::string(SURVPLAN_INSTANCES) + "/paper22-2d.txt"), 2.5, {}};
  SolverOptions plain, traced;
  traced.trace = true;
  const auto som = make_solver("som-bezier");
  const SolverResult a = som->solve(problem, plain), b = som->solve(problem, traced);
  EXPECT_TRUE(a.trace.empty());
  EXPECT_GT(b.trace.size(), 5u);  // SOM-Bezier's best ring improves over many epochs
  EXPECT_EQ(a.solution.tte_s, b.solution.tte_s);  // same seed, no time limit: the same tour
  traced.time_limit_s = 1.5;  // the first third goes to LIO's tour; the generations improve it after
  const SolverResult m = make_solver("memetic")->solve(problem, traced);
  EXPECT_GT(m.trace.size(), 1u);
}

}  // namespace
}  // namespace survplan
