#include <gtest/gtest.h>

#include <cmath>

#include <numbers>

#include <fstream>

#include <nlohmann/json.hpp>

#include "survplan/system/error.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"

namespace survplan {
namespace {

Solution sample_solution() {
  Solution s;
  s.solver = "test";
  s.parameters_json = R"({"epochs": 3, "rho": 5.0})";
  s.instance = "instances/paper22-2d.txt";
  s.delta = 2.5;
  s.seed = 42;
  s.sequence = {0, 1};
  s.waypoints = {Vec3(0, 0, 5), Vec3(10, 0, 5)};
  s.path.segments = {CubicBezier{{Vec3(0, 0, 5), Vec3(3, 1, 5), Vec3(7, 1, 5), Vec3(10, 0, 5)}},
                     LineSegment{Vec3(10, 0, 5), Vec3(12, 0, 6)},
                     ArcSegment{Vec2(12, 3), 3.0, -std::numbers::pi / 2, 1.5, 6.0, 5.0}};
  s.tte_s = 12.5;
  s.length_m = 20.0;
  s.cpu_time_s = 0.01;
  return s;
}

std::string read_error(nlohmann::json j) {
  try {
    solution_from_json(j, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Solution, JsonRoundTrip) {
  const Solution a = sample_solution();
  const nlohmann::json j = nlohmann::json::parse(to_json(a).dump());
  EXPECT_EQ(to_json(a).begin().key(), "format");
  EXPECT_EQ(j["format"], "survplan-solution/1");
  EXPECT_EQ(j["path"][2]["kind"], "arc");
  const Solution b = solution_from_json(nlohmann::json::parse(j.dump()), "x");
  EXPECT_EQ(b.solver, a.solver);
  EXPECT_EQ(nlohmann::json::parse(b.parameters_json)["epochs"], 3);
  EXPECT_EQ(nlohmann::json::parse(b.parameters_json)["rho"], 5.0);
  EXPECT_FALSE(j.contains("rho")) << "rho is kept once, among the parameters";
  EXPECT_EQ(b.seed, 42u);
  EXPECT_EQ(b.sequence, a.sequence);
  ASSERT_EQ(b.path.size(), 3u);
  EXPECT_EQ(std::get<CubicBezier>(b.path.segments[0]).b[2], Vec3(7, 1, 5));
  EXPECT_EQ(std::get<ArcSegment>(b.path.segments[2]).sweep, 1.5);
  EXPECT_EQ(b.tte_s, 12.5);
}

TEST(Solution, AFileWithRhoOfItsOwnStillReads) {
  // Files before rho became an ordinary parameter had a top-level "rho" (null for Bezier solvers).
  nlohmann::json j = nlohmann::json::parse(to_json(sample_solution()).dump());
  j["parameters"] = {{"epochs", 3}};
  j["rho"] = 7.5;
  EXPECT_EQ(nlohmann::json::parse(solution_from_json(j, "old.json").parameters_json)["rho"], 7.5);
  j["rho"] = nullptr;
  EXPECT_FALSE(nlohmann::json::parse(solution_from_json(j, "old.json").parameters_json).contains("rho"));
  j["rho"] = -1.0;
  EXPECT_EQ(read_error(j), "s.json: field 'rho': expected a positive number, got -1");
}

TEST(Solution, ErrorsNameTheField) {
  const nlohmann::json good = nlohmann::json::parse(to_json(sample_solution()).dump());
  auto with = [&](const std::string& pointer, const nlohmann::json& value) {
    nlohmann::json j = good;
    j[nlohmann::json::json_pointer(pointer)] = value;
    return read_error(j);
  };
  EXPECT_EQ(with("/format", "other/2"), "s.json: field 'format': expected \"survplan-solution/1\"");
  EXPECT_EQ(with("/path/0/control_points/2/1", "x"), "s.json: field 'path[0].control_points[2][1]': expected a number");
  EXPECT_EQ(with("/path/1/kind", "spline"), "s.json: field 'path[1].kind': unknown segment kind 'spline' (bezier, line or arc)");
  EXPECT_EQ(with("/path/2/radius", -1.0), "s.json: field 'path[2].radius': must be positive");
  EXPECT_EQ(with("/limits/a_vert", 0.0),
            "s.json: field 'limits': vehicle limit a_vert must be finite and positive, got 0");
  EXPECT_EQ(with("/delta", -0.1), "s.json: field 'delta': must not be negative");
  EXPECT_EQ(with("/path", nlohmann::json::array()), "s.json: field 'path': expected a non-empty array of segments");
  EXPECT_EQ(with("/sequence/1", -3), "s.json: field 'sequence[1]': expected an index");
  nlohmann::json j = good;
  j["path"][0].erase("control_points");
  EXPECT_EQ(read_error(j), "s.json: field 'path[0].control_points': missing");
  j = good;
  j.erase("limits");
  EXPECT_EQ(read_error(j), "s.json: field 'limits': missing");
}

// Issue #24, finding 10: a negative time was read as a result, and files the reader refuses were written.
TEST(Solution, NeitherReadsNorWritesValuesOutsideTheirDomain) {
  const nlohmann::json good = nlohmann::json::parse(to_json(sample_solution()).dump());
  nlohmann::json j = good;
  j["tte_s"] = -5.0;
  EXPECT_EQ(read_error(j), "s.json: field 'tte_s': expected a number >= 0, got -5");
  j = good;
  j["limits"]["v_horiz"] = 1e-300;
  EXPECT_NE(read_error(j).find("vehicle limit v_horiz must lie within [1e-06, 1e+06]"), std::string::npos)
      << read_error(j);
  for (const double delta : {std::nan(""), -1.0}) {
    Solution s = sample_solution();
    s.delta = delta;
    EXPECT_THROW(to_json(s), InputError) << delta;
  }
  Solution s = sample_solution();
  s.tte_s = -1.0;
  EXPECT_THROW(to_json(s), InputError);
}

TEST(Solution, FileErrors) {
  EXPECT_THROW(read_solution("/nonexistent/solution.json"), InputError);
  const std::string bad = testing::TempDir() + "/bad.json";
  {
    std::ofstream(bad) << "{ \"format\": ";
  }
  try {
    read_solution(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace survplan
