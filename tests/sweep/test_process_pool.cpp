// sweep/src/process_pool.cpp: jobs in child processes, whose crashes and timeouts are reported, never fatal.
#include <gtest/gtest.h>

#include <unistd.h>

#include <csignal>
#include <map>
#include <string>

#include "survplan/sweep/process_pool.hpp"

namespace survplan::sweep {
namespace {

TEST(ProcessPool, EveryJobsAnswerComesBackAndFailuresAreNamed) {
  std::map<std::size_t, JobOutcome> outcomes;
  PoolOptions options;
  options.jobs = 2;
  options.timeout_s = 1.0;
  run_in_processes(
      5,
      [](std::size_t job) -> std::string {
        if (job == 1) ::raise(SIGKILL);
        if (job == 2) throw 42;
        if (job == 3) ::sleep(30);  // killed at the timeout
        return "answer " + std::to_string(job);
      },
      [&](const JobOutcome& o) { outcomes[o.job] = o; }, options);
  ASSERT_EQ(outcomes.size(), 5u);
  EXPECT_TRUE(outcomes[0].completed);
  EXPECT_EQ(outcomes[0].output, "answer 0");
  EXPECT_EQ(outcomes[4].output, "answer 4");
  EXPECT_FALSE(outcomes[1].completed);
  EXPECT_EQ(outcomes[1].failure.rfind("trial process was killed by signal 9", 0), 0u) << outcomes[1].failure;
  EXPECT_EQ(outcomes[2].failure, "trial process exited with status 1");
  EXPECT_TRUE(outcomes[3].timed_out);
  EXPECT_LT(outcomes[3].wall_s, 10.0);
  EXPECT_NE(outcomes[3].failure.find("timeout of 1 s"), std::string::npos) << outcomes[3].failure;
}

}  // namespace
}  // namespace survplan::sweep
