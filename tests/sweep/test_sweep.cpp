// The experiment runner: experiment files, trial expansion, shards, the CSV, resume, determinism, thresholds.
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

namespace fs = std::filesystem;
using namespace survplan;
using namespace survplan::sweep;

namespace {

const std::string kData = SURVPLAN_TEST_DATA;

std::string error_of(const std::string& json) {
  try {
    parse_experiment(json, "exp.json", kData);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string minimal(const std::string& extra) {
  return R"({"name": "t", "trials": 2, "instances": ["../../instances/paper22-2d.txt"], "solvers": ["aa"])" +
         extra + "}";
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("survplan-test-sweep-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The rows keyed by trial, without the columns that depend on the machine and the moment.
std::map<std::string, Fields> stable_rows(const std::string& file) {
  std::map<std::string, Fields> out;
  for (const auto& record : read_results(file).records) {
    Fields row = to_fields(record);
    for (const auto& c : machine_columns()) row.erase(c);
    row["solution_file"] = fs::path(row["solution_file"]).filename().string();  // folder named after the CSV
    out.emplace(trial_key(record), row);
  }
  return out;
}

/// A valid record (a feasible trial, each call another trial number) with `fields` over it, through the same
/// checks as a row read from a file.
TrialRecord make_row(const Fields& fields) {
  static int trial = 0;
  TrialRecord base;
  base.experiment = "e", base.instance = "p", base.solver = "aa", base.config = "aa", base.n = 22;
  base.trial = ++trial, base.status = "ok", base.feasible = true;
  base.tte_s = 1.0, base.length_m = 1.0, base.cpu_s = 1.0, base.wall_s = 1.0;
  Fields f = to_fields(base);
  for (const auto& [column, value] : fields) f[column] = value;
  return record_from_fields(f, "test");
}

/// Empty when equal, else the first differing trial and column (gtest would print every row).
std::string difference(const std::map<std::string, Fields>& a, const std::map<std::string, Fields>& b) {
  if (a.size() != b.size()) return "row counts " + std::to_string(a.size()) + " and " + std::to_string(b.size());
  for (const auto& [key, row] : a) {
    const auto it = b.find(key);
    if (it == b.end()) return "trial only in the first: " + key;
    for (const auto& [column, value] : row)
      if (it->second.at(column) != value) return key + " " + column + ": " + value + " vs " + it->second.at(column);
  }
  return "";
}

}  // namespace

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

TEST(ResultsTable, LinesRoundTripThroughQuoting) {
  Fields row;
  for (const auto& c : result_columns()) row.emplace(c, c);
  row["message"] = "bad \"value\", at line 3\nand more";
  row["tte_s"] = "";
  const std::string line = csv_line(row);
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << "a row must stay on one line";
  const auto fields = split_csv_line(line.substr(0, line.size() - 1));
  ASSERT_EQ(fields.size(), result_columns().size());
  const auto& columns = result_columns();
  const auto message = std::find(columns.begin(), columns.end(), "message") - columns.begin();
  EXPECT_EQ(fields[static_cast<std::size_t>(message)], "bad \"value\", at line 3 and more");
  EXPECT_EQ(fields[14], "");
}

TEST(ResultsTable, ReadingReportsATornLineAndABadRow) {
  const fs::path dir = fresh_dir("table");
  const TrialRecord row = make_row({});
  {
    std::ofstream f(dir / "r.csv");
    f << csv_header() << csv_line(row) << "1,2,3";
  }
  const ResultFile file = read_results((dir / "r.csv").string());
  EXPECT_EQ(file.records.size(), 1u);
  EXPECT_TRUE(file.partial_tail);
  EXPECT_EQ(file.complete_bytes, csv_header().size() + csv_line(row).size());
  {
    std::ofstream f(dir / "bad.csv");
    f << csv_header() << csv_line(row) << "1,2,3\n";
  }
  try {
    read_results((dir / "bad.csv").string());
    FAIL() << "a short row was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: 3 fields"), std::string::npos) << e.what();
  }
  {
    std::ofstream f(dir / "other.csv");
    f << "a,b\n";
  }
  EXPECT_THROW(read_results((dir / "other.csv").string()), InputError);
}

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

// Issue #24, finding 5: two names of one results file, a symbolic link and its target, share one lock.
TEST(ResultsLock, ALinkAndItsTargetShareTheLock) {
  const fs::path dir = fresh_dir("lock");
  std::ofstream(dir / "two.csv") << csv_header();
  fs::create_symlink(dir / "two.csv", dir / "link.csv");
  const ResultsLock first((dir / "two.csv").string());
  EXPECT_THROW(ResultsLock((dir / "link.csv").string()), InputError);
  EXPECT_THROW(ResultsLock((dir / "two.csv").string()), InputError);
}

// A hard link would get a lock of its own: a results file with two names is refused, under both names, and the
// refusal leaves no lock behind.
TEST(ResultsLock, AFileWithTwoNamesIsRefused) {
  const fs::path dir = fresh_dir("hard-link");
  std::ofstream(dir / "one.csv") << csv_header();
  fs::create_hard_link(dir / "one.csv", dir / "other.csv");
  for (const char* name : {"one.csv", "other.csv"}) {
    try {
      const ResultsLock lock((dir / name).string());
      ADD_FAILURE() << name << " was locked";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("2 names"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / (std::string(name) + ".lock")));
  }
  fs::remove(dir / "other.csv");
  EXPECT_NO_THROW(ResultsLock((dir / "one.csv").string()));
}
