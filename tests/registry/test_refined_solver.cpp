// registry/src/refined_solver.cpp: the solver `refine`, a base method's tour flown by flight/refine.
#include <gtest/gtest.h>

#include <string>

#include "survplan/system/error.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {
namespace {

Problem paper(double delta) { return {read_instance(std::string(SURVPLAN_INSTANCES) + "/paper22-2d.txt"), delta, {}}; }

TEST(RefinedSolver, KeepsTheBaseOrderAndIsNeverSlowerThanTheBase) {
  const Problem p = paper(2.5);
  SolverOptions options;
  options.params = {{"base", "stop-and-go"}, {"rounds", "2"}};
  const SolverResult refined = require_solver("refine", "test")->solve(p, options);
  const SolverResult base = require_solver("stop-and-go", "test")->solve(p, {});
  ASSERT_TRUE(refined.stats.feasible) << refined.stats.message;
  EXPECT_EQ(refined.solution.sequence, base.solution.sequence);
  EXPECT_LT(refined.solution.tte_s, base.solution.tte_s);
  EXPECT_TRUE(verify(p, refined.solution).ok());
  EXPECT_GT(refined.stats.epochs, 0) << "epochs counts the linear programs";
}

TEST(RefinedSolver, ItsParametersAreTyped) {
  const auto refine = require_solver("refine", "test");
  EXPECT_THROW(refine->read_parameters({{"base", "refine"}}), InputError);  // not itself
  EXPECT_THROW(refine->read_parameters({{"tolerance", "0.5"}}), InputError);
  EXPECT_NO_THROW(refine->read_parameters({{"base", "lio"}, {"step", "0.5"}}));
}

}  // namespace
}  // namespace survplan
