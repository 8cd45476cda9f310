// request/src/solve_request.cpp: the one request every front end runs.
#include <gtest/gtest.h>

#include <string>

#include "survplan/system/error.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/request/solve_request.hpp"

namespace survplan {
namespace {

SolveRequest paper_request() {
  SolveRequest r;
  r.instance = read_instance(std::string(SURVPLAN_INSTANCES) + "/paper22-2d.txt");
  r.instance_label = "paper22-2d.txt";
  r.delta = 2.5;
  r.options.params = {{"epochs", "10"}};
  return r;
}

std::string refusal(const SolveRequest& r) {
  try {
    check_request(r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SolveRequest, OneVehicleIsTheSolversOwnSolve) {
  const SolveRequest r = paper_request();
  const SolveOutcome out = run_request(r);
  ASSERT_TRUE(out.single && !out.team);
  const SolverResult direct = make_solver("som-bezier")->solve(Problem{r.instance, r.delta, r.limits}, r.options);
  EXPECT_EQ(out.single->solution.tte_s, direct.solution.tte_s);
  EXPECT_EQ(out.single->solution.instance, "paper22-2d.txt");
  EXPECT_TRUE(out.has_tour());
  EXPECT_EQ(out.tte_s(), direct.solution.tte_s);
}

TEST(SolveRequest, ATeamAndRestartsRunThroughTheSameRequest) {
  SolveRequest team = paper_request();
  team.vehicles = 2;
  const SolveOutcome t = run_request(team);
  ASSERT_TRUE(t.team);
  EXPECT_EQ(t.team->solution.vehicles.size(), 2u);
  EXPECT_TRUE(t.stats().feasible) << t.stats().message;
  EXPECT_EQ(t.tte_s(), t.team->solution.tte_s);
  SolveRequest restarts = paper_request();
  restarts.restarts = 2;
  const SolveOutcome best = run_request(restarts);
  EXPECT_NE(best.stats().message.find("best of 2 seeds"), std::string::npos) << best.stats().message;
}

TEST(SolveRequest, EveryBadFieldIsRefusedByName) {
  SolveRequest r = paper_request();
  r.solver = std::string("fastest");
  EXPECT_NE(refusal(r).find("fastest"), std::string::npos);
  r = paper_request();
  r.options.params.insert_or_assign("epochs", std::string(1, '0'));
  EXPECT_NE(refusal(r).find("epochs"), std::string::npos);
  r = paper_request();
  r.vehicles = 0;
  EXPECT_EQ(refusal(r).rfind("vehicles: expected 1 to", 0), 0u) << refusal(r);
  r.vehicles = 2, r.depots = {0};
  EXPECT_NE(refusal(r).find("give the team once"), std::string::npos);
  r.depots.clear(), r.restarts = 2;
  EXPECT_NE(refusal(r).find("for one vehicle only"), std::string::npos);
  r.restarts = 1, r.team.ring_balance = -1.0;
  EXPECT_EQ(refusal(r).rfind("balance: expected a number in [0, 1000]", 0), 0u) << refusal(r);
  r.team.ring_balance = 0.05, r.team.method = TeamOptions::Method::Rings;
  r.solver.assign(2, 'a');
  r.options.params.clear();
  EXPECT_NE(refusal(r).find("rings"), std::string::npos);
  r = paper_request();
  r.threads = 0;
  EXPECT_NE(refusal(r).find("threads"), std::string::npos);
  r = paper_request();
  r.options.time_limit_s = -1.0;
  EXPECT_NE(refusal(r).find("time limit"), std::string::npos);
}

}  // namespace
}  // namespace survplan
