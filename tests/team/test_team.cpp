// Teams of vehicles: the team problem and file, the verifier's team checks, and the meta-solver over the registry's
// single-vehicle methods (docs/team.md).
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "survplan/system/error.hpp"
#include "survplan/model/team.hpp"
#include "survplan/formats/team_file.hpp"
#include "survplan/model/team_verification.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/sweep/experiment.hpp"
#include "survplan/team/team_solver.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/formats/solution_file.hpp"

using namespace survplan;

namespace {

const std::string kInstances = SURVPLAN_INSTANCES;

TeamProblem three_depots(double delta) {
  TeamProblem p;
  p.instance = read_instance(kInstances + "/paper22-2d-3depots.txt");
  p.delta = delta;
  p.depots = {22, 23, 24};
  return p;
}

SolverOptions seed(std::uint64_t s) {
  SolverOptions o;
  o.seed = s;
  return o;
}

}  // namespace

TEST(TeamProblem, DepotRowsAreNoLocationsAndKeepRadiusZero) {
  const TeamProblem p = three_depots(2.5);
  const auto rows = p.locations();
  ASSERT_EQ(rows.size(), 22u);
  EXPECT_EQ(rows.front(), 0u);  // row 0 is an ordinary location here
  EXPECT_EQ(p.radius(0), 2.5);
  EXPECT_EQ(p.radius(23), 0.0);
  const Problem own = p.vehicle_problem(1, {0, 5});
  ASSERT_EQ(own.instance.size(), 3u);
  EXPECT_EQ(own.instance.depot(), Vec3(40, 1, 5));
  EXPECT_EQ(own.radius(0), 0.0);
  EXPECT_EQ(own.radius(1), 2.5);
  TeamProblem bad = p;
  bad.depots = {22, 99};
  EXPECT_THROW(bad.validate(), InputError);
  bad.depots = {};
  EXPECT_THROW(bad.validate(), InputError);
  EXPECT_THROW(parse_objective("fastest", "--objective"), InputError);
}

TEST(TeamSolver, OneVehicleAtRowZeroIsTheMethodItself) {
  const Instance inst = read_instance(kInstances + "/paper22-2d.txt");
  const auto method = require_solver("som-bezier", "test");
  const SolverResult single = method->solve(Problem{inst, 2.5, {}}, seed(4));
  const TeamResult team = solve_team(*method, TeamProblem::from_first_row(inst, 2.5, {}, 1), seed(4));
  ASSERT_TRUE(team.stats.feasible) << team.stats.message;
  ASSERT_EQ(team.solution.vehicles.size(), 1u);
  EXPECT_EQ(team.solution.tte_s, single.solution.tte_s);
  EXPECT_EQ(team.solution.vehicles[0].sequence, single.solution.sequence);
  EXPECT_EQ(team.solution.vehicles[0].path.size(), single.solution.path.size());
}

TEST(TeamSolver, TheMissionTimeNeverGrowsWithTheTeam) {
  const Instance inst = read_instance(kInstances + "/paper22-2d.txt");
  const auto method = require_solver("som-bezier", "test");
  double previous = 1e9;
  for (std::size_t m = 1; m <= 5; ++m) {
    const TeamProblem p = TeamProblem::from_first_row(inst, 2.5, {}, m);
    const TeamResult r = solve_team(*method, p, seed(2));
    ASSERT_TRUE(r.stats.feasible) << m << ": " << r.stats.message;
    EXPECT_TRUE(verify_team(p, r.solution).ok());
    EXPECT_LE(r.solution.tte_s, previous) << m;
    previous = r.solution.tte_s;
  }
  EXPECT_LT(previous, 40.0);  // five vehicles from one depot: measured 30.9 s, against 65.6 s alone
}

TEST(TeamSolver, ThreeDepotsWithSomBezierAndADubinsMethod) {
  for (const char* name : {"som-bezier", "aa"}) {
    const TeamProblem p = three_depots(2.5);
    const auto method = require_solver(name, "test");
    const TeamResult r = solve_team(*method, p, seed(1));
    ASSERT_TRUE(r.stats.feasible) << name << ": " << r.stats.message;
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(r.solution.vehicles[k].sequence.front(), p.depots[k]);
    double longest = 0.0;
    for (const auto& v : r.solution.vehicles) longest = std::max(longest, v.tte_s);
    EXPECT_EQ(r.solution.tte_s, longest);
    if (std::string(name) == "som-bezier") {
      EXPECT_LT(r.solution.tte_s, 29.0);  // measured 27.2 s (docs/team.md)
    }
  }
}

TEST(TeamVerification, CatchesAnUnseenLocationAndAFalseMissionTime) {
  const TeamProblem p = three_depots(2.5);
  const auto method = require_solver("som-bezier", "test");
  TeamSolution s = solve_team(*method, p, seed(1)).solution;
  ASSERT_TRUE(verify_team(p, s).ok());
  TeamSolution lie = s;
  lie.tte_s *= 0.9;
  const auto r1 = verify_team(p, lie);
  ASSERT_FALSE(r1.ok());
  EXPECT_NE(r1.violations.front().find("not the longest vehicle's TTE"), std::string::npos);
  TeamSolution gone = s;
  gone.vehicles[1].path = {};
  gone.vehicles[1].sequence = {p.depots[1]};
  gone.vehicles[1].tte_s = 0.0;
  evaluate_team(gone);
  const auto r2 = verify_team(p, gone);
  ASSERT_FALSE(r2.ok());
  EXPECT_NE(r2.violations.front().find("from the nearest vehicle's path, beyond its radius"), std::string::npos);
  TeamSolution wrong = s;
  wrong.vehicles[0].sequence.front() = 23;
  EXPECT_NE(verify_team(p, wrong).violations.front().find("vehicle 0: sequence starts at row 23"), std::string::npos);
}

// What `export` flies per vehicle: each vehicle alone is a feasible single-vehicle solution of its own problem, from
// its own depot, with the rows it sees.
TEST(TeamSolution, EachVehicleAloneIsAFeasibleSolutionOfItsOwnProblem) {
  const TeamProblem p = three_depots(2.5);
  const TeamSolution s = solve_team(*require_solver("som-bezier", "test"), p, seed(1)).solution;
  std::size_t seen = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto [own, alone] = vehicle_alone(p, s, k);
    EXPECT_EQ(own.instance.depot(), p.instance.locations[p.depots[k]].position);
    ASSERT_EQ(own.instance.size(), s.vehicles[k].sequence.size());
    for (std::size_t i = 1; i < own.instance.size(); ++i)
      EXPECT_EQ(own.instance.locations[i].position, p.instance.locations[s.vehicles[k].sequence[i]].position);
    EXPECT_EQ(alone.sequence.front(), 0u);
    EXPECT_EQ(alone.delta, 2.5);
    const VerificationReport report = verify(own, alone);
    EXPECT_TRUE(report.ok()) << "vehicle " << k << ": " << (report.ok() ? "" : report.violations.front());
    seen += own.instance.size() - 1;
  }
  EXPECT_EQ(seen, p.locations().size());  // the partition gives every location to one vehicle
  EXPECT_THROW(vehicle_alone(p, s, 3), InputError);
  TeamSolution wrong = s;
  wrong.vehicles[1].sequence.front() = 22;
  EXPECT_THROW(vehicle_alone(p, wrong, 1), InputError);
}

TEST(TeamSolution, FilesRoundTripAndAVersionOneFileIsATeamOfOne) {
  const TeamProblem p = three_depots(5.0);
  const TeamSolution s = solve_team(*require_solver("som-bezier", "test"), p, seed(3)).solution;
  const std::string file = testing::TempDir() + "/team.json";
  write_team_solution(s, file);
  EXPECT_EQ(solution_format(file), kTeamSolutionFormat);
  const TeamSolution back = read_team_solution(file);
  ASSERT_EQ(back.vehicles.size(), 3u);
  EXPECT_EQ(back.tte_s, s.tte_s);
  EXPECT_EQ(back.total_tte_s, s.total_tte_s);
  EXPECT_EQ(back.depots, s.depots);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(back.vehicles[k].sequence, s.vehicles[k].sequence);
    EXPECT_EQ(back.vehicles[k].path.size(), s.vehicles[k].path.size());
  }
  EXPECT_TRUE(verify_team(team_problem_of(back, p.instance), back).ok());
  const Instance one = read_instance(kInstances + "/paper22-2d.txt");
  Solution single = require_solver("som-bezier", "test")->solve(Problem{one, 2.5, {}}, seed(1)).solution;
  write_solution(single, testing::TempDir() + "/one.json");
  const TeamSolution team = read_team_solution(testing::TempDir() + "/one.json");
  ASSERT_EQ(team.vehicles.size(), 1u);
  EXPECT_EQ(team.tte_s, single.tte_s);
  EXPECT_TRUE(verify_team(team_problem_of(team, one), team).ok());
  // A team file names its bad field.
  try {
    (void)team_solution_from_json(nlohmann::json::parse(R"({"format": "survplan-solution/2", "solver": "x",
        "limits": {"v_horiz": 5, "a_horiz": 2, "v_vert": 1, "a_vert": 1}, "delta": 0, "objective": "min-max",
        "depots": [0], "vehicles": [{"depot": 1, "path": []}]})"), "t.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicles[0].depot"), std::string::npos) << e.what();
  }
}

TEST(TeamExperiment, VehiclesIsAGridAxisOfEverySolver) {
  const auto e = sweep::parse_experiment(
      R"({"name": "t", "trials": 2, "instances": ["../../instances/paper22-2d.txt"],
          "grid": {"rho": [5], "vehicles": [1, 3]}, "solvers": ["som-bezier", "aa"]})",
      "exp.json", SURVPLAN_TEST_DATA);
  const auto trials = sweep::expand_trials(e);
  ASSERT_EQ(trials.size(), 8u);
  EXPECT_EQ(trials[0].config, "som-bezier-vehicles1");
  EXPECT_EQ(trials[2].vehicles, 3u);
  EXPECT_EQ(trials[4].config, "aa-vehicles1");
  EXPECT_EQ(trials[4].params.count("vehicles"), 0u);
  EXPECT_THROW(sweep::parse_experiment(
                   R"({"name": "t", "trials": 1, "grid": {"vehicles": [0]},
                       "instances": ["../../instances/paper22-2d.txt"], "solvers": ["aa"]})",
                   "exp.json", SURVPLAN_TEST_DATA),
               InputError);
  EXPECT_THROW(sweep::parse_experiment(
                   R"({"name": "t", "trials": 1, "grid": {"vehicles": [2]}, "solvers": ["aa"],
                       "instances": [{"file": "../../instances/paper22-2d.txt", "depots": [0, 1]}]})",
                   "exp.json", SURVPLAN_TEST_DATA),
               InputError);
}

TEST(TeamRings, OneRingPerVehicleIsFeasibleAndOneRingIsSomBezierItself) {
  const auto method = require_solver("som-bezier", "test");
  TeamOptions rings;
  rings.method = TeamOptions::Method::Rings;
  const TeamProblem p = three_depots(2.5);
  const TeamResult r = solve_team(*method, p, seed(1), rings);
  ASSERT_TRUE(r.stats.feasible) << r.stats.message;
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(r.solution.vehicles[k].sequence.front(), p.depots[k]);
  EXPECT_LT(r.solution.tte_s, 31.0);  // measured 28.54 s (docs/team.md)
  const Instance inst = read_instance(kInstances + "/paper22-2d.txt");
  const SolverResult single = method->solve(Problem{inst, 2.5, {}}, seed(6));
  const TeamResult one = solve_team(*method, TeamProblem::from_first_row(inst, 2.5, {}, 1), seed(6), rings);
  ASSERT_TRUE(one.stats.feasible) << one.stats.message;
  EXPECT_EQ(one.solution.tte_s, single.solution.tte_s);
  EXPECT_EQ(one.solution.vehicles[0].sequence, single.solution.sequence);
  EXPECT_THROW(solve_team(*require_solver("aa", "test"), p, seed(1), rings), InputError);
}

// With one ring per vehicle the rings' TTEs steer the winner selection (the balance), so the learner times them at
// full refinement whatever `refinement` (which only coarsens a single ring's comparisons) says.
TEST(TeamRings, TheRingsAreTimedAtFullRefinement) {
  const auto method = require_solver("som-bezier", "test");
  TeamOptions rings;
  rings.method = TeamOptions::Method::Rings;
  const TeamProblem p = three_depots(5.0);
  SolverOptions coarse = seed(2);
  coarse.params["refinement"] = "1";
  const TeamResult a = solve_team(*method, p, seed(2), rings), b = solve_team(*method, p, coarse, rings);
  ASSERT_TRUE(a.stats.feasible && b.stats.feasible) << a.stats.message << b.stats.message;
  EXPECT_EQ(a.solution.tte_s, b.solution.tte_s);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(a.solution.vehicles[k].sequence, b.solution.vehicles[k].sequence);
}
