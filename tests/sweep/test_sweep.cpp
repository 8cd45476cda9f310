// sweep/src/sweep.cpp and trial_runner.cpp: trials run and verified, resume, determinism, shards, failing trials, the
// bounds file, OMPL logs.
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

TEST(Sweep, SameRowsWithOneOrTwoJobsAndEveryTrialVerified) {
  const Experiment e = read_experiment(kData + "/sweep-small.json");
  const fs::path dir = fresh_dir("jobs");
  SweepOptions o;
  o.progress = false;
  o.out = (dir / "one.csv").string();
  o.jobs = 1;
  const SweepCounts one = run_sweep(e, o);
  o.out = (dir / "two.csv").string();
  o.jobs = 2;
  const SweepCounts two = run_sweep(e, o);
  EXPECT_EQ(one.total, 30u);
  EXPECT_EQ(one.ran, 30u);
  EXPECT_EQ(two.ran, 30u);
  EXPECT_EQ(one.errors + one.infeasible, 0u);
  const auto a = stable_rows((dir / "one.csv").string()), b = stable_rows((dir / "two.csv").string());
  ASSERT_EQ(a.size(), 30u);
  EXPECT_EQ(difference(a, b), "");
  for (const auto& row : read_results((dir / "two.csv").string()).records) {
    EXPECT_EQ(row.status, "ok");
    EXPECT_GT(*row.tte_s, 40.0);
    if (row.solver == "som-bezier") {
      // The kept solution is where the row says and carries the row's TTE; its trajectory and sampled path are
      // beside it, for the plots.
      const KeptFiles kept = kept_files((dir / row.solution_file).string());
      const Solution s = read_solution(kept.solution);
      EXPECT_DOUBLE_EQ(s.tte_s, *row.tte_s);
      EXPECT_TRUE(fs::exists(fs::path(kept.solution).parent_path() / s.instance));
      const auto trajectory = read_trajectory_csv(kept.trajectory);
      EXPECT_NEAR(trajectory.back().t, s.tte_s, 1e-5 * s.tte_s);  // 6 significant digits
      // The row's energy, recomputed from the kept trajectory alone (issue #26: within 0.5 %).
      ASSERT_TRUE(row.energy_wh.has_value());
      EXPECT_NEAR(joules_to_wh(states_energy_j(trajectory)), *row.energy_wh, 5e-3 * *row.energy_wh);
      std::ifstream path(kept.path);
      const auto lines = std::count(std::istreambuf_iterator<char>(path), std::istreambuf_iterator<char>(), '\n');
      EXPECT_EQ(lines, 1 + static_cast<long>(s.path.size()) * (kPathSamples + 1));
    } else {
      EXPECT_EQ(row.solution_file, "");
    }
  }
}

TEST(Sweep, ResumeRunsOnlyWhatIsMissingAndMendsATornLine) {
  const Experiment e = read_experiment(kData + "/sweep-small.json");
  const fs::path dir = fresh_dir("resume");
  SweepOptions o;
  o.progress = false;
  o.jobs = 2;
  o.out = (dir / "full.csv").string();
  run_sweep(e, o);
  // A file with the first 11 rows and half of the 12th, as a crash in the middle of a write would leave it.
  std::ifstream in(o.out);
  std::string line, text;
  for (int i = 0; i < 12 && std::getline(in, line); ++i) text += line + '\n';
  std::getline(in, line);
  text += line.substr(0, line.size() / 2);
  {
    std::ofstream f(dir / "cut.csv");
    f << text;
  }
  o.out = (dir / "cut.csv").string();
  EXPECT_THROW(run_sweep(e, o), InputError) << "an existing file needs --resume";
  o.resume = true;
  const SweepCounts c = run_sweep(e, o);
  EXPECT_EQ(c.skipped, 11u);
  EXPECT_EQ(c.ran, 19u);
  EXPECT_EQ(difference(stable_rows((dir / "full.csv").string()), stable_rows((dir / "cut.csv").string())), "");
  const SweepCounts again = run_sweep(e, o);
  EXPECT_EQ(again.ran, 0u);
}

// Files of the earlier schemas (no peak_rss_mb and energy_wh; no energy_wh) are read, and a resumed sweep rewrites
// them before appending.
TEST(Sweep, FilesOfEarlierSchemasAreReadAndRewrittenOnResume) {
  const Experiment e = read_experiment(kData + "/sweep-small.json");
  const fs::path dir = fresh_dir("legacy");
  SweepOptions o;
  o.progress = false;
  o.jobs = 2;
  o.out = (dir / "new.csv").string();
  run_sweep(e, o);
  for (const int dropped : {2, 1}) {  // the first schema, then the second
    std::ifstream in((dir / "new.csv").string());
    std::string line, text;
    for (int i = 0; i < 11 && std::getline(in, line); ++i) {
      for (int k = 0; k < dropped; ++k) line = line.substr(0, line.rfind(','));
      text += line + '\n';
    }
    const fs::path old = dir / ("old" + std::to_string(dropped) + ".csv");
    {
      std::ofstream f(old);
      f << text;
    }
    const ResultFile legacy = read_results(old.string());
    EXPECT_TRUE(legacy.legacy);
    ASSERT_EQ(legacy.records.size(), 10u);
    EXPECT_EQ(legacy.records[0].peak_rss_mb.has_value(), dropped == 1);
    EXPECT_FALSE(legacy.records[0].energy_wh.has_value());
    SweepOptions resume = o;
    resume.out = old.string();
    resume.resume = true;
    const SweepCounts c = run_sweep(e, resume);
    EXPECT_EQ(c.skipped, 10u);
    const ResultFile now = read_results(old.string());
    EXPECT_FALSE(now.legacy);
    EXPECT_EQ(now.records.size(), c.total);
    // The rewritten rows have no energy (their schema had none), the appended ones do: equal but for that.
    auto want = stable_rows((dir / "new.csv").string()), got = stable_rows(old.string());
    for (auto* rows : {&want, &got})
      for (auto& [key, row] : *rows) row.erase("energy_wh");
    EXPECT_EQ(difference(want, got), "");
    EXPECT_TRUE(now.records.back().peak_rss_mb.has_value());
    ASSERT_TRUE(now.records.back().energy_wh.has_value());
    EXPECT_GT(*now.records.back().energy_wh, 0.0);
  }
}

TEST(Sweep, ShardsRunDisjointTrialsThatMakeTheWhole) {
  const Experiment e = read_experiment(kData + "/sweep-small.json");
  const fs::path dir = fresh_dir("shards");
  SweepOptions o;
  o.progress = false;
  o.jobs = 2;
  std::set<std::string> keys;
  std::size_t rows = 0;
  for (int k = 1; k <= 3; ++k) {
    o.shard = std::make_pair(k, 3);
    o.out = (dir / ("s" + std::to_string(k) + ".csv")).string();
    EXPECT_EQ(run_sweep(e, o).ran, 10u);
    for (const auto& [key, row] : stable_rows(o.out)) keys.insert(key), ++rows;
  }
  EXPECT_EQ(rows, 30u);
  EXPECT_EQ(keys.size(), 30u);
}

TEST(Sweep, AFailingTrialIsARowAndTheSweepGoesOn) {
  // The memetic algorithm runs for 5 s; the experiment kills every trial after 0.5 s.
  const fs::path dir = fresh_dir("fail");
  {
    std::ofstream f(dir / "small.txt");
    f << "0 0 5\n10 0 5\n10 10 5\n0 10 5\n";
  }
  const Experiment e = parse_experiment(
      R"({"name": "f", "trials": 2, "instances": ["small.txt"], "trial_timeout_s": 0.5,
          "solvers": [{"solver": "memetic", "time_limit_s": 5}, "aa"]})",
      "f.json", dir.string());
  SweepOptions o;
  o.progress = false;
  o.out = (dir / "f.csv").string();
  const SweepCounts c = run_sweep(e, o);
  EXPECT_EQ(c.errors, 2u);
  EXPECT_EQ(c.ran, 4u);
  for (const auto& row : read_results(o.out).records) {
    if (row.solver == "memetic") {
      EXPECT_EQ(row.status, "error");
      EXPECT_FALSE(row.feasible);
      EXPECT_NE(row.message.find("killed after the trial timeout of 0.5 s"), std::string::npos) << row.message;
    } else {
      EXPECT_EQ(row.status, "ok");
    }
  }
}

// Issue #24, findings 10 and 11: the last seed must not wrap; a results file saved with CR line ends or a
// byte-order mark reads as the same rows; a row with a negative time or distance is refused.
TEST(Sweep, SeedsDoNotWrapAndResultsReadWhateverTheirLineEnds) {
  // Names that become file names and keys (finding 6): ".." and a CR are refused, plain ones pass.
  EXPECT_NE(error_of(minimal(R"(, "solvers": [{"solver": "aa", "config": ".."}])")).find("config"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"name": "t\r", "trials": 2, "instances": ["../../instances/paper22-2d.txt"], )"
                     R"("solvers": ["aa"]})").find("name"),
            std::string::npos);
  EXPECT_EQ(error_of(minimal(R"(, "grid": {"delta": [0.5]})")), "no error");
  // A grid beyond a million trials is refused before it is expanded (finding 8).
  std::string values;
  for (int i = 1; i <= 100; ++i) {
    if (i > 1) values.push_back(',');
    values.append(std::to_string(i));
  }
  const std::string axes = R"(, "solvers": ["som-bezier"], "grid": {"epochs": [)" + values + R"(], "ring_factor": [)" +
                           values + R"(], "gain_offset": [)" + values + R"(], "gain_per_location": [)" + values + "]}";
  EXPECT_NE(error_of(minimal(axes)).find("beyond the 1e+06 a sweep runs"), std::string::npos) << error_of(minimal(axes));
  EXPECT_NE(error_of(minimal(R"(, "first_seed": 18446744073709551615)")).find("first_seed"), std::string::npos);
  EXPECT_EQ(error_of(minimal(R"(, "first_seed": 18446744073709551614)")), "no error");
  std::string text = csv_header();
  TrialRecord r;
  r.experiment = "e", r.instance = "i", r.solver = "s", r.config = "s", r.trial = 1, r.seed = 1, r.status = "ok";
  r.feasible = true, r.tte_s = 10.0, r.length_m = 20.0, r.cpu_s = 0.1, r.delta = 2.5;
  text += csv_line(r);
  std::string crlf;
  for (const char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  for (const std::string& variant : {crlf, "\xEF\xBB\xBF" + text}) {
    const ResultFile f = parse_results(variant, "r.csv");
    ASSERT_EQ(f.records.size(), 1u);
    EXPECT_EQ(*f.records[0].tte_s, 10.0);
  }
  std::string negative = text;
  negative.replace(negative.find(",2.5,"), 5, ",-2.5,");
  EXPECT_THROW(parse_results(negative, "r.csv"), InputError);
}

TEST(OmplLog, OneLogPerGridPointWithTheReferenceInEveryRho) {
  auto row = [](const std::string& config, const std::string& rho, const std::string& delta) {
    return make_row({{"experiment", "e"}, {"config", config}, {"rho", rho}, {"delta", delta}, {"time_limit_s", ""}});
  };
  const fs::path dir = fresh_dir("ompl");
  const auto files = write_ompl_logs(
      {row("som-bezier", "", "0"), row("aa", "5", "0"), row("aa", "8", "0"), row("som-bezier", "", "1")},
      (dir / "log.log").string());
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(fs::path(files[0]).filename(), "log-1.log");
  std::ifstream in(files[1]);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Experiment e_p_rho8_delta0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("rho REAL = 8\n"), std::string::npos);
  EXPECT_NE(text.find("2 planners\nsom-bezier\n"), std::string::npos) << text;
  EXPECT_NE(text.find("solved BOOLEAN\n"), std::string::npos);
}

// Bounds: one row per (instance, delta) beside the results, computed once; the summary shows each setting's gap.
TEST(Sweep, BoundsAreComputedOnceAndTheSummaryShowsTheGap) {
  const Experiment e = parse_experiment(
      R"({"name": "b", "trials": 2, "instances": ["../../instances/paper22-2d.txt"], "grid": {"delta": [0, 2.5]},
          "solvers": [{"solver": "aa", "params": {"rho": 1}}, "stop-and-go"], "bounds": {"time_limit_s": 20}})",
      "exp.json", kData);
  const fs::path dir = fresh_dir("bounds");
  SweepOptions o;
  o.progress = false;
  o.out = (dir / "b.csv").string();
  run_sweep(e, o);
  const auto bounds = read_bounds(bounds_file_of(o.out));
  ASSERT_EQ(bounds.size(), 2u);
  EXPECT_NEAR(bounds[0].length_lb_m, 261.7056, 1e-3);  // delta 0: the exact ETSP
  EXPECT_TRUE(bounds[0].proven && bounds[1].proven);
  auto settings = summarise(read_results(o.out).records);
  attach_bounds(settings, bounds);
  for (const auto& s : settings) {
    ASSERT_TRUE(s.tte_lb_s) << s.config << " " << s.delta;
    EXPECT_GT(s.gap(), 0.0) << "no tour is faster than the bound";
    EXPECT_NEAR(*s.tte_lb_s, s.delta == "0" ? bounds[0].tte_lb_s : bounds[1].tte_lb_s, 1e-12);
  }
  EXPECT_NE(format_summary(settings).find("TTE bound"), std::string::npos);
  // A resumed sweep keeps the rows it has: the file is not rewritten.
  const auto written = fs::last_write_time(bounds_file_of(o.out));
  o.resume = true;
  run_sweep(e, o);
  EXPECT_EQ(fs::last_write_time(bounds_file_of(o.out)), written);
  EXPECT_NE(error_of(R"({"name": "t", "trials": 1, "instances": ["../../instances/paper22-2d.txt"],
                        "grid": {"vehicles": [2]}, "solvers": ["aa"], "bounds": {"time_limit_s": 5}})")
                .find("the bounds are for one vehicle"),
            std::string::npos);
  EXPECT_NE(error_of(minimal(R"(, "bounds": {"time_limit_s": -1})")).find("bounds.time_limit_s"), std::string::npos);
}

// The flight-time bound (issue #23): asked for in `bounds`, it is added to the rows that lack it, lies between the
// length-only TTE bound and every verified trial, and the summary shows the gap to it.
TEST(Sweep, TheFlightTimeBoundIsAddedToTheBoundsFile) {
  const fs::path dir = fresh_dir("flight-time");
  // Out to one location and back: the turn costs a stop, which the length-only bound (22 m at rest at both ends)
  // does not charge; the search closes its gap in about 1.6 s (release), far within its 20 s.
  std::ofstream(dir / "two.txt") << "0 0 5\n12 0 5\n";
  const auto experiment = [&](const std::string& bounds) {
    return parse_experiment(R"({"name": "f", "trials": 2, "instances": [")" + (dir / "two.txt").string() +
                                R"("], "grid": {"delta": [1]}, "solvers": ["stop-and-go", "som-bezier"], "bounds": )" +
                                bounds + "}",
                            "exp.json", kData);
  };
  SweepOptions o;
  o.progress = false;
  o.out = (dir / "f.csv").string();
  run_sweep(experiment(R"({"time_limit_s": 5})"), o);
  auto bounds = read_bounds(bounds_file_of(o.out));
  ASSERT_EQ(bounds.size(), 1u);
  EXPECT_FALSE(bounds[0].flight_time_lb_s);
  const double length_only = bounds[0].tte_lb_s;
  // Resumed with the flight-time bound: the row keeps its length bounds and gains the flight-time columns.
  o.resume = true;
  run_sweep(experiment(R"({"time_limit_s": 5, "flight_time_s": 20})"), o);
  bounds = read_bounds(bounds_file_of(o.out));
  ASSERT_EQ(bounds.size(), 1u);
  ASSERT_TRUE(bounds[0].flight_time_lb_s && bounds[0].fastest_tour_s && bounds[0].flight_time_limit_s);
  EXPECT_EQ(bounds[0].tte_lb_s, length_only);
  EXPECT_EQ(*bounds[0].flight_time_limit_s, 20.0);
  EXPECT_GT(*bounds[0].flight_time_lb_s, 1.2 * length_only) << "the turn's stop costs 9.36 s against 6.9 s";
  auto settings = summarise(read_results(o.out).records);
  attach_bounds(settings, bounds);
  ASSERT_EQ(settings.size(), 2u);
  for (const auto& s : settings) {
    ASSERT_TRUE(s.flight_time_lb_s);
    EXPECT_LE(*s.flight_time_lb_s, s.best_tte_s) << s.config << ": a verified tour beat the certified bound";
    EXPECT_LT(s.gap(s.flight_time_lb_s), s.gap());
  }
  EXPECT_NE(format_summary(settings).find("time bound"), std::string::npos);
  // Written and read back, the columns survive; a file of the 15 columns before them still reads.
  const std::string path = (dir / "copy-bounds.csv").string();
  write_bounds(bounds, path);
  const auto again = read_bounds(path);
  EXPECT_EQ(again[0].flight_time_lb_s, bounds[0].flight_time_lb_s);
  const std::string header =
      "experiment,instance,n,delta,time_limit_s,length_lb_m,length_ub_m,horizontal_lb_m,tte_lb_s,tte_horizontal_lb_s,"
      "tte_vertical_lb_s,proven,nodes,seconds,version";
  const auto old = parse_bounds(header + "\ne,p,4,1,5,10,11,10,4,4,0,true,3,0.1,0.1.0\n", "old.csv");
  EXPECT_FALSE(old[0].flight_time_lb_s);
  const std::string row = "e,p,4,1,5,10,11,10,4,4,0,true,3,0.1,0.1.0,";
  const std::string full = header + ",flight_time_limit_s,flight_time_lb_s,fastest_tour_s\n";
  EXPECT_EQ(*parse_bounds(full + row + "5,6,7\n", "b.csv")[0].flight_time_lb_s, 6.0);
  EXPECT_FALSE(parse_bounds(full + row + ",,\n", "b.csv")[0].flight_time_lb_s);
  for (const std::string bad : {"5,,7", "5,8,7", "5,6"})
    EXPECT_THROW(parse_bounds(full + row + bad + "\n", "b.csv"), InputError) << bad;
  EXPECT_NE(error_of(minimal(R"(, "bounds": {"time_limit_s": 5, "flight_time_s": 0})")).find("bounds.flight_time_s"),
            std::string::npos);
}
