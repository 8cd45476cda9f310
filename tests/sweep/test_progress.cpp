// sweep/src/progress.cpp: the progress line's durations.
#include <gtest/gtest.h>

#include "survplan/sweep/progress.hpp"

namespace survplan::sweep {
namespace {

TEST(Progress, DurationsReadAsHoursMinutesAndSeconds) {
  EXPECT_EQ(duration_text(42.0), "42s");
  EXPECT_EQ(duration_text(185.0), "3m05s");
  EXPECT_EQ(duration_text(3720.0), "1h02m");
  EXPECT_EQ(duration_text(0.4), "0s");
}

TEST(Progress, TheLineCountsWhatRanBeforeAndNowAndWhatFailed) {
  testing::internal::CaptureStderr();
  Progress p("fig6", 10, 2, 8, 2, true);
  p.finished(1.0, false, false);
  p.finished(1.0, true, false);
  p.finished(1.0, false, true);
  p.note("a trial failed");
  p.report(true);
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_NE(out.find("a trial failed"), std::string::npos) << out;
  EXPECT_NE(out.find("sweep fig6: 5/10 done (1 infeasible, 1 errors)"), std::string::npos) << out;
  testing::internal::CaptureStderr();
  Progress quiet("fig6", 10, 0, 10, 1, false);
  quiet.finished(1.0, false, false);
  quiet.report(true);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace survplan::sweep
