// solve_restarts: the best of K seeds on T threads, the same for any T.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "survplan/system/error.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/registry/registry.hpp"

using namespace survplan;

namespace {

SolverOptions seed(std::uint64_t s) {
  SolverOptions o;
  o.seed = s;
  return o;
}

const std::string kInstances = SURVPLAN_INSTANCES;

}  // namespace

TEST(Restarts, TheBestOfKSeedsIsTheSameOnAnyNumberOfThreads) {
  const Instance inst = read_instance(kInstances + "/paper22-2d.txt");
  const Problem problem{inst, 2.5, {}};
  const auto method = require_solver("som-bezier", "test");
  SolverOptions o = seed(3);
  o.params["epochs"] = "30";
  const SolverResult one = solve_restarts(*method, problem, o, 4, 1);
  const SolverResult two = solve_restarts(*method, problem, o, 4, 3);
  ASSERT_TRUE(one.stats.feasible);
  EXPECT_EQ(one.solution.tte_s, two.solution.tte_s);
  EXPECT_EQ(one.solution.seed, two.solution.seed);
  EXPECT_EQ(one.stats.tte_evaluations, two.stats.tte_evaluations);
  double best = 1e9;
  for (std::uint64_t s = 3; s < 7; ++s) {
    SolverOptions single = o;
    single.seed = s;
    best = std::min(best, method->solve(problem, single).solution.tte_s);
  }
  EXPECT_EQ(one.solution.tte_s, best);
  EXPECT_THROW(solve_restarts(*method, problem, o, 0, 1), InputError);
}

// Many restarts under a short limit: the seeds that no longer fit are not run, the whole ends by the limit, and a
// failure names the user's limit, not a share of it.
TEST(Restarts, ATimeLimitBoundsTheWholeHoweverManySeedsAreAsked) {
  const Problem problem{read_instance(kInstances + "/paper22-2d.txt"), 2.5, {}};
  const auto method = require_solver("som-bezier", "test");
  SolverOptions o = seed(1);
  o.time_limit_s = 1.0;
  const auto start = std::chrono::steady_clock::now();
  const SolverResult r = solve_restarts(*method, problem, o, 3000, 1);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
#ifdef SURVPLAN_SANITIZED
  EXPECT_LE(wall, 3.0);
#else
  EXPECT_LE(wall, 1.2);
#endif
  if (r.stats.feasible) {
    EXPECT_NE(r.stats.message.find("of 3000 run"), std::string::npos) << r.stats.message;
  } else {
    EXPECT_EQ(r.stats.message.rfind("no feasible tour within 1 s", 0), 0u) << r.stats.message;
  }
}
