// sweep/src/experiment.cpp: experiment files, their errors, grids and shards.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "survplan/model/energy.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/model/trajectory.hpp"
#include "survplan/formats/trajectory_csv.hpp"
#include "survplan/sweep/bounds_file.hpp"
#include "survplan/sweep/experiment.hpp"
#include "survplan/sweep/ompl_log.hpp"
#include "survplan/sweep/results_file.hpp"
#include "survplan/sweep/summary.hpp"
#include "survplan/sweep/sweep.hpp"
#include "survplan/sweep/trial_runner.hpp"

#include "sweep_helpers.hpp"

namespace fs = std::filesystem;
using namespace survplan;
using namespace survplan::sweep;
using namespace sweep_test;

TEST(Experiment, ErrorsNameTheFileAndTheField) {
  EXPECT_NE(error_of(minimal(R"(, "gird": {})")).find("exp.json: field 'gird': unknown field"), std::string::npos);
  EXPECT_NE(error_of(R"({"name": "t", "trials": 0})").find("field 'trials': expected a whole number in [1, 1000000]"),
            std::string::npos);
  EXPECT_NE(error_of(minimal(R"(, "grid": {"delta": [0, -1]})")).find("'grid.delta[1]': expected a non-negative"),
            std::string::npos);
  EXPECT_NE(error_of(minimal(R"(, "grid": {"rho": 0})")).find("'grid.rho': expected a positive number"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"name": "t", "trials": 1, "instances": ["../../instances/paper22-2d.txt"],
                         "solvers": ["dijkstra"]})")
                .find("'solvers[0].solver': unknown solver 'dijkstra'"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"name": "t", "trials": 1, "instances": ["../../instances/paper22-2d.txt"],
                         "solvers": [{"solver": "som-bezier", "params": {"epoch": 3}}]})")
                .find("'solvers[0].params'"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"name": "t", "trials": 1, "instances": ["../../instances/paper22-2d.txt"],
                         "solvers": ["aa", "aa"]})")
                .find("configuration 'aa' appears twice"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"name": "t", "trials": 1, "instances": ["nowhere.txt"], "solvers": ["aa"]})")
                .find("nowhere.txt"),
            std::string::npos);
  EXPECT_NE(error_of("{not json").find("exp.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(minimal("").replace(minimal("").find("\"aa\""), 4, R"({"solver": "aa", "params": {"rho": "wide"}})"))
                .find("'solvers[0].params': aa: parameter rho='wide': expected a number in (0, 100000]"),
            std::string::npos);
}

TEST(Experiment, RhoAppliesOnlyToSolversThatHaveIt) {
  const Experiment e = parse_experiment(
      R"({"name": "t", "trials": 3, "first_seed": 10, "instances": ["../../instances/paper22-2d.txt"],
          "grid": {"rho": [5, 8], "delta": [0, 1, 2]},
          "solvers": ["som-bezier", {"solver": "memetic", "time_limit_s": [1, 2], "trials": 2}]})",
      "exp.json", kData);
  ASSERT_EQ(e.solvers.size(), 3u);
  EXPECT_EQ(e.solvers[1].config, "memetic-1s");
  EXPECT_EQ(e.solvers[2].config, "memetic-2s");
  const auto trials = expand_trials(e);
  // som-bezier: 3 deltas x 3 trials; each memetic: 3 deltas x 2 rho x its own 2 trials.
  ASSERT_EQ(trials.size(), 9u + 2u * 12u);
  std::set<std::string> keys;
  for (const auto& t : trials) {
    EXPECT_EQ(t.rho.has_value(), t.solver->solver == "memetic");
    EXPECT_EQ(t.config, t.solver->config);
    EXPECT_EQ(t.seed, 10u + static_cast<unsigned>(t.trial) - 1u);
    keys.insert(t.solver->config + (t.rho ? std::to_string(*t.rho) : "") + std::to_string(t.delta) +
                std::to_string(t.trial));
  }
  EXPECT_EQ(keys.size(), trials.size()) << "two trials with the same key";
  EXPECT_EQ(e.instances[0].altitude_lo, 5.0);
  EXPECT_EQ(e.instances[0].altitude_hi, 5.0);
}

TEST(Experiment, ADubinsSolverWithoutGridRhoRecordsItsDefault) {
  const auto trials = expand_trials(parse_experiment(minimal(""), "exp.json", kData));
  ASSERT_EQ(trials.size(), 2u);
  ASSERT_TRUE(trials[0].rho.has_value());
  EXPECT_EQ(*trials[0].rho, 5.0);
}

TEST(Experiment, ShardsPartitionTheTrials) {
  EXPECT_THROW(parse_shard("0/3"), InputError);
  EXPECT_THROW(parse_shard("4/3"), InputError);
  EXPECT_THROW(parse_shard("2"), InputError);
  EXPECT_THROW(parse_shard("1/2x"), InputError);
  EXPECT_EQ(parse_shard("2/3"), std::make_pair(2, 3));
}

TEST(Experiment, BadParameterValuesAreRefusedBeforeAnyTrialRuns) {
  const std::string head = R"({"name": "t", "trials": 1, "instances": ["../../instances/paper22-2d.txt"], )";
  EXPECT_NE(error_of(head + R"("solvers": [{"solver": "som-bezier", "params": {"epochs": "abc"}}]})")
                .find("'solvers[0].params': som-bezier: parameter epochs='abc': expected an integer in [1, 100000]"),
            std::string::npos)
      << error_of(head + R"("solvers": [{"solver": "som-bezier", "params": {"epochs": "abc"}}]})");
  EXPECT_NE(error_of(head + R"("solvers": [{"solver": "som-bezier", "params": {"epochs": 0}}]})")
                .find("parameter epochs='0'"),
            std::string::npos);
  // A grid axis is any solver parameter; each of its values is checked for every solver that has it.
  EXPECT_NE(error_of(head + R"("grid": {"epochs": [10, -1]}, "solvers": ["som-bezier", "som-dubins"]})")
                .find("field 'grid': at epochs=-1 for solvers[0]: som-bezier: parameter epochs='-1'"),
            std::string::npos)
      << error_of(head + R"("grid": {"epochs": [10, -1]}, "solvers": ["som-bezier", "som-dubins"]})");
  EXPECT_NE(error_of(head + R"("grid": {"epoks": [10]}, "solvers": ["som-bezier"]})")
                .find("'grid.epoks': no solver of the experiment has a parameter 'epoks'"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"("grid": {"tangent_max": [0.01]}, "solvers": ["som-bezier"]})")
                .find("tangent_max=0.01 must exceed tangent_min=0.05"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"("grid": {"epochs": 5}, "solvers": [{"solver": "som-bezier", "params": {"epochs": 3}}]})")
                .find("set it in one place"),
            std::string::npos);
}

TEST(Experiment, AnyParameterIsAGridAxisAndLabelsTheConfiguration) {
  const Experiment e = parse_experiment(
      R"({"name": "t", "trials": 2, "instances": ["../../instances/paper22-2d.txt"],
          "grid": {"local_passes": [1, 3], "rho": [5, 8]}, "solvers": ["som-bezier", "aa"]})",
      "exp.json", kData);
  const auto trials = expand_trials(e);
  // som-bezier: 2 values of local_passes x 2 trials; aa: 2 rho x 2 trials.
  ASSERT_EQ(trials.size(), 8u);
  EXPECT_EQ(trials[0].config, "som-bezier-local_passes1");
  EXPECT_EQ(trials[0].params.at("local_passes"), "1");
  EXPECT_FALSE(trials[0].rho.has_value());
  EXPECT_EQ(trials[2].config, "som-bezier-local_passes3");
  EXPECT_EQ(trials[4].config, "aa");
  EXPECT_EQ(*trials[4].rho, 5.0);
  EXPECT_EQ(*trials[6].rho, 8.0);
}
