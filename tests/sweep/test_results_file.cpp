// sweep/src/results_file.cpp: the results CSV, its quoting, torn lines and its lock.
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
