// sweep/src/summary.cpp: the summary table and the regression thresholds.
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

TEST(Summary, ThresholdsCatchASlowerMeanAnInfeasibleTrialAndAMissingSetting) {
  auto row = [](const std::string& config, const std::string& tte, const std::string& feasible) {
    return make_row({{"instance", "p"}, {"config", config}, {"delta", "0"}, {"rho", ""}, {"tte_s", tte},
                     {"length_m", "100"}, {"cpu_s", "1"}, {"feasible", feasible},
                     {"status", feasible == "true" ? "ok" : "infeasible"}});
  };
  const auto settings = summarise({row("a", "100", "true"), row("a", "104", "true"), row("b", "50", "true"),
                                   row("c", "70", "true"), row("c", "71", "false")});
  ASSERT_EQ(settings.size(), 3u);
  EXPECT_DOUBLE_EQ(settings[0].mean_tte_s, 102.0);
  EXPECT_DOUBLE_EQ(settings[0].best_tte_s, 100.0);
  EXPECT_EQ(settings[2].feasible, 1u);
  const fs::path dir = fresh_dir("thresholds");
  {
    std::ofstream f(dir / "t.csv");
    // a: 102 against 100 is +2.0 %: at the tolerance, not beyond; b: 50 against 48 is +4.2 %.
    f << "instance,config,rho,delta,mean_tte_s\np,a,,0,100\np,b,,0,48\np,c,,0,80\np,d,,0,10\n";
  }
  const auto regressions = check_thresholds(settings, (dir / "t.csv").string(), 0.02);
  ASSERT_EQ(regressions.size(), 3u);
  EXPECT_NE(regressions[0].find("p b rho=- delta=0: mean TTE 50.000 s is +4.17 %"), std::string::npos)
      << regressions[0];
  EXPECT_NE(regressions[1].find("1 of 2 trials not feasible"), std::string::npos) << regressions[1];
  EXPECT_NE(regressions[2].find("p d rho=- delta=0: not in the results"), std::string::npos) << regressions[2];
  EXPECT_TRUE(check_thresholds(settings, (dir / "t.csv").string(), 0.05).size() == 2u);
  // The thresholds a run writes are met by that run.
  {
    std::ofstream f(dir / "own.csv");
    f << format_thresholds(settings);
  }
  const auto own = check_thresholds(settings, (dir / "own.csv").string(), 0.0);
  ASSERT_EQ(own.size(), 1u);
  EXPECT_NE(own[0].find("not feasible"), std::string::npos);
  // A thresholds file that names no setting checks nothing: refused, not passed (issue #24, finding 10).
  for (const char* text : {"", "instance,config,rho,delta,mean_tte_s\n"}) {
    std::ofstream(dir / "empty.csv") << text;
    EXPECT_THROW(check_thresholds(settings, (dir / "empty.csv").string(), 0.02), InputError) << text;
  }
}

TEST(Summary, TheTableIsTheSameHoweverTheTrialsInterleaved) {
  auto row = [](const std::string& solver, const std::string& config, const std::string& rho,
                const std::string& delta) {
    return make_row({{"instance", "p"}, {"solver", solver}, {"config", config}, {"rho", rho}, {"delta", delta}});
  };
  // In order of completion, as a parallel sweep writes them: deltas and rhos sort as numbers, solvers by the
  // registry (som-bezier first), configurations of one solver by label.
  const auto s = summarise({row("memetic", "memetic-2s", "5", "5"), row("lio", "lio", "12.5", "5"),
                            row("som-bezier", "som-bezier", "", "5"), row("lio", "lio", "5", "0.5"),
                            row("memetic", "memetic-10s", "5", "5"), row("lio", "lio", "5", "5"),
                            row("som-bezier", "som-bezier", "", "0.5")});
  std::vector<std::string> order;
  for (const auto& x : s) order.push_back(x.config + "/" + x.rho + "/" + x.delta);
  EXPECT_EQ(order, (std::vector<std::string>{"som-bezier//0.5", "lio/5/0.5", "som-bezier//5", "lio/5/5",
                                             "memetic-10s/5/5", "memetic-2s/5/5", "lio/12.5/5"}));
}

TEST(Summary, ATrialTwiceIsCountedOnceAndReported) {
  // Two sweeps writing one file without the lock would leave each trial twice: the mean must not double-count.
  const TrialRecord a = make_row({{"config", "c"}, {"tte_s", "10"}, {"trial", "1"}});
  const TrialRecord b = make_row({{"config", "c"}, {"tte_s", "20"}, {"trial", "2"}});
  const auto settings = summarise({a, b, a, a});
  ASSERT_EQ(settings.size(), 1u);
  EXPECT_EQ(settings[0].trials, 2u);
  EXPECT_EQ(settings[0].duplicates, 2u);
  EXPECT_DOUBLE_EQ(settings[0].mean_tte_s, 15.0);
}

TEST(Summary, VersusPairsTrialsBySeedAndNamesAnUnknownReference) {
  auto row = [](const std::string& solver, const std::string& config, int seed, const std::string& tte,
                const std::string& feasible = "true") {
    return make_row({{"instance", "p"}, {"solver", solver}, {"config", config}, {"delta", "1"}, {"rho", ""},
                     {"seed", std::to_string(seed)}, {"trial", std::to_string(seed)}, {"tte_s", tte},
                     {"feasible", feasible}, {"status", feasible == "true" ? "ok" : "infeasible"}});
  };
  // b is slower than a on seeds 1, 2 and 4, equal on 3; its seed 5 has no partner, a's seed 6 failed.
  const std::vector<TrialRecord> rows{row("som-bezier", "a", 1, "10"), row("som-bezier", "a", 2, "11"),
                                      row("som-bezier", "a", 3, "12"), row("som-bezier", "a", 4, "13"),
                                      row("som-bezier", "a", 6, "9", "false"), row("aa", "b", 1, "12"),
                                      row("aa", "b", 2, "14"), row("aa", "b", 3, "12"), row("aa", "b", 4, "14"),
                                      row("aa", "b", 5, "1"), row("aa", "b", 6, "20")};
  const auto settings = summarise(rows);
  for (const std::string reference : {"a", "som-bezier"}) {
    const auto c = compare_versus(rows, settings, reference);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].reference, "a");
    EXPECT_EQ(c[0].other, "b");
    EXPECT_EQ(c[0].pairs, 4u);
    EXPECT_EQ(c[0].wins, 3u);
    EXPECT_EQ(c[0].ties, 1u);
    EXPECT_EQ(c[0].losses, 0u);
    EXPECT_DOUBLE_EQ(c[0].median_difference_s, 1.5);  // differences 2, 3, 0, 1
    EXPECT_EQ(c[0].test.nonzero, 3u);
    EXPECT_DOUBLE_EQ(c[0].test.p, 0.25);  // exact: R+ = 6 of 6, 2 / 2^3
    EXPECT_DOUBLE_EQ(c[0].holm_p, 0.25);
  }
  try {
    compare_versus(rows, settings, "lio");
    FAIL() << "an unknown reference was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--versus lio: no solver or configuration of that name in the results (they "
                                         "hold a, b)"), std::string::npos) << e.what();
  }
  auto two = rows;
  two.push_back(row("som-bezier", "a2", 1, "10"));
  const auto both = summarise(two);
  EXPECT_THROW(compare_versus(two, both, "som-bezier"), InputError);  // which of a and a2?
  EXPECT_EQ(compare_versus(two, both, "a2").size(), 2u);  // against a and b, on seed 1
}
