#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "survplan/system/error.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/formats/solution_file.hpp"

namespace survplan {
namespace {

// The sanitizer build runs the heavier tests smaller (and the means not at all): the release suite runs them whole.
#ifdef SURVPLAN_SANITIZED
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

Problem problem_from(const std::string& text, double delta) { return {parse_instance(text, "test"), delta, {}}; }

Problem paper(const char* file, double delta) {
  return {read_instance(std::string(SURVPLAN_INSTANCES) + "/" + file), delta, {}};
}

SolverResult solve(const Problem& p, std::uint64_t seed, std::map<std::string, std::string> params = {}) {
  SolverOptions o;
  o.seed = seed;
  o.params = std::move(params);
  return make_solver("som-bezier")->solve(p, o);
}

// The solver's own verdict and an independent call of the verifier agree, and the numbers are sane.
void expect_verified(const Problem& p, const SolverResult& r) {
  EXPECT_TRUE(r.stats.feasible) << r.stats.message;
  const VerificationReport report = verify(p, r.solution);
  EXPECT_TRUE(report.ok()) << (report.ok() ? "" : report.violations.front());
  EXPECT_TRUE(std::isfinite(r.solution.tte_s));
  EXPECT_GT(r.solution.tte_s, 0.0);
  EXPECT_EQ(r.solution.sequence.size(), p.instance.size());
  EXPECT_EQ(r.solution.sequence.front(), 0u);
}

TEST(SomBezier, RegistryKnowsIt) {
  EXPECT_NE(make_solver("som-bezier"), nullptr);
  EXPECT_EQ(make_solver("no-such-solver"), nullptr);
  EXPECT_EQ(make_solver("som-bezier")->name(), "som-bezier");
}

TEST(SomBezier, SameSeedSameSolution) {
  const Problem p = paper("paper22-2d.txt", 2.5);
  const auto a = solve(p, 7, {{"epochs", "15"}}), b = solve(p, 7, {{"epochs", "15"}});
  auto without_time = [](Solution s) {
    s.cpu_time_s = 0.0;
    return to_json(s).dump();
  };
  EXPECT_EQ(without_time(a.solution), without_time(b.solution));
  EXPECT_EQ(a.stats.tte_evaluations, b.stats.tte_evaluations);
  const auto c = solve(p, 8, {{"epochs", "15"}});
  EXPECT_NE(without_time(a.solution), without_time(c.solution));
}

TEST(SomBezier, PaperInstance2DMeansStayWhereTheyWereMeasured) {
  if (kSanitized) GTEST_SKIP() << "a statistic of the release build; the sanitizer build runs the solver elsewhere";
  // Seeds 1-5 at the defaults: the means of the headline sweep (results/thresholds.csv; 75.87, 65.02, 51.66 s).
  // The solver is deterministic per seed, so these reproduce exactly; the bounds allow 2 % either way: a 3 %
  // regression fails, and so does a sudden 3 % gain, which would more likely be an optimistic profile than
  // progress (then measure again and update the thresholds, the docs and these numbers together).
  const struct {
    double delta, mean;
  } measured[] = {{0.0, 75.867}, {2.5, 65.021}, {5.0, 51.662}};
  for (const auto& m : measured) {
    const Problem p = paper("paper22-2d.txt", m.delta);
    double sum = 0.0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const auto r = solve(p, seed);
      expect_verified(p, r);
      // shared/anchors.md: no tour that starts and ends at rest through the 22 centres is faster than 54.8 s.
      if (m.delta == 0.0) {
        EXPECT_GE(r.solution.tte_s, 54.8) << "below the physical bound";
      }
      sum += r.solution.tte_s;
    }
    EXPECT_LE(sum / 5.0, 1.02 * m.mean) << "delta " << m.delta;
    EXPECT_GE(sum / 5.0, 0.98 * m.mean) << "delta " << m.delta;
  }
}

TEST(SomBezier, PaperInstance3DIsVerified) {
  const Problem p = paper("paper22-3d.txt", 2.5);
  const auto r = solve(p, 2);
  expect_verified(p, r);
  bool climbs = false;
  for (const auto& w : r.solution.waypoints) climbs = climbs || w.z() > 6.0;
  EXPECT_TRUE(climbs);
}

TEST(SomBezier, HardCornersGiveVerifiedTours) {
  const struct {
    const char* name;
    const char* text;
    double delta;
  } cases[] = {
      {"two locations", "0 0 5\n10 0 5\n", 1.0},
      {"two locations, exact", "0 0 5\n10 0 5\n", 0.0},
      {"coincident locations", "0 0 5\n10 0 5\n10 0 5\n20 0 5\n30 0 5\n", 0.0},
      {"coincident with the depot", "0 0 5\n0 0 5\n10 5 5\n", 0.0},
      {"collinear", "0 0 5\n1 1 5\n2 2 5\n3 3 5\n4 4 5\n", 0.0},
      {"vertical stack", "0 0 5\n0 0 10\n0 0 15\n0.5 0 20\n", 0.0},
      {"own radii, depot too", "0 0 5 0.5\n10 0 5 2\n10 10 5 0\n0 10 5 1\n", 0.0},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const Problem p = problem_from(c.text, c.delta);
    expect_verified(p, solve(p, 3));
  }
  // Where the depot's neighbourhood holds every location there is no tour: the one answer every solver gives
  // (issue #35, finding 9; Solvers.AnInstanceTheDepotCoversGetsOneAnswerFromEverySolver).
  for (const auto& [text, delta] : {std::pair{"0 0 5\n1 0 5\n0 1 5\n-1 -1 5\n", 3.0}, std::pair{"0 0 5\n4 0 5\n8 0 5\n4 4 5\n", 10.0}}) {
    const SolverResult r = solve(problem_from(text, delta), 3);
    EXPECT_FALSE(r.stats.feasible);
    EXPECT_NE(r.stats.message.find("no tour to fly"), std::string::npos) << r.stats.message;
  }
}

TEST(SomBezier, TimeLimitStopsEarlyWithAFeasibleTour) {
  const Problem p = paper("paper22-2d.txt", 2.5);
  SolverOptions o;
  // A fifth of a whole run here. Under the sanitizers a whole run takes 0.9 s and the final profile and
  // verification alone 0.1 s of CPU, twice that on a loaded machine: 0.15 s left too little of the half grace.
  o.time_limit_s = kSanitized ? 0.4 : 0.02;
  const auto r = make_solver("som-bezier")->solve(p, o);
  const auto whole = make_solver("som-bezier")->solve(p, SolverOptions{});
  EXPECT_TRUE(r.stats.timed_out);
  EXPECT_LT(r.stats.epochs, whole.stats.epochs);
  expect_verified(p, r);
}

TEST(SomBezier, BadParametersAreNamed) {
  const Problem p = problem_from("0 0 5\n10 0 5\n", 1.0);
  try {
    solve(p, 1, {{"epoks", "3"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'epoks'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(solve(p, 1, {{"mu", "fast"}}), InputError);
  EXPECT_THROW(solve(p, 1, {{"mu", "1.5"}}), InputError);
  EXPECT_THROW(solve(p, 1, {{"epochs", "2.5"}}), InputError);
  const Problem bad = problem_from("0 0 5\n10 0 5\n", -1.0);
  EXPECT_THROW(solve(bad, 1), InputError);
}

TEST(SomBezier, ParametersAreRecordedInTheSolution) {
  const Problem p = problem_from("0 0 5\n10 0 5\n5 5 5\n", 0.5);
  const auto r = solve(p, 4, {{"epochs", "5"}});
  EXPECT_NE(r.solution.parameters_json.find("\"epochs\":5"), std::string::npos) << r.solution.parameters_json;
  EXPECT_EQ(r.solution.solver, "som-bezier");
  EXPECT_EQ(r.solution.seed, 4u);
  EXPECT_LE(r.stats.epochs, 5);
}

}  // namespace
}  // namespace survplan
