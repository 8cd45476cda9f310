#include <gtest/gtest.h>

#include <fstream>

#include "survplan/system/error.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/limits.hpp"

#include <fmt/format.h>

namespace survplan {
namespace {

// The message of the InputError that parsing `text` throws.
std::string parse_error(const std::string& text) {
  try {
    parse_instance(text, "bad.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Instance, ReadsThePaperInstance) {
  const Instance i = read_instance(std::string(SURVPLAN_INSTANCES) + "/paper22-2d.txt");
  ASSERT_EQ(i.size(), 22u);
  EXPECT_EQ(i.depot(), Vec3(27.5, 47, 5));
  EXPECT_TRUE(i.planar());
  EXPECT_FALSE(read_instance(std::string(SURVPLAN_INSTANCES) + "/paper22-3d.txt").planar());
}

TEST(Instance, RadiusColumnOverridesDelta) {
  const Problem p{parse_instance("0 0\n1 0 0\n2 0 0 0.7\n3 0 0 0\n", "x"), 2.5, {}};
  EXPECT_EQ(p.radius(0), 0.0);  // the depot is visited exactly
  EXPECT_EQ(p.radius(1), 2.5);
  EXPECT_EQ(p.radius(2), 0.7);
  EXPECT_EQ(p.radius(3), 0.0);
  EXPECT_EQ(p.instance.locations[0].position.z(), 0.0);
}

TEST(Instance, CommentsAndBlankLinesAreSkipped) {
  const Instance i = parse_instance("# header\n\n1 2 3 # depot\n  4 5 6\n", "x");
  ASSERT_EQ(i.size(), 2u);
  EXPECT_EQ(i.locations[1].position, Vec3(4, 5, 6));
}

// A Windows editor's file (a byte order mark first, CRLF line ends) is the same instance; the mark was read as
// part of the first number ("expected a finite number, got '\xEF\xBB\xBF0'").
TEST(Instance, AByteOrderMarkAndCrlfLineEndsAreTheSameInstance) {
  const Instance plain = parse_instance("0 0 5\n10 0 5 2\n", "plain");
  for (const std::string text : {"\xEF\xBB\xBF" "0 0 5\n10 0 5 2\n", "\xEF\xBB\xBF" "0 0 5\r\n10 0 5 2\r\n"}) {
    const Instance marked = parse_instance(text, "marked");
    ASSERT_EQ(marked.size(), plain.size());
    for (std::size_t i = 0; i < plain.size(); ++i) {
      EXPECT_EQ(marked.locations[i].position, plain.locations[i].position);
      EXPECT_EQ(marked.locations[i].radius, plain.locations[i].radius);
    }
  }
}

TEST(Instance, ATsplibDimensionBeyondTheRangeIsRefused) {
  // Found by fuzz_instance: a DIMENSION of 1e300 was cast to an integer (undefined behaviour).
  try {
    parse_instance("NAME: x\nTYPE: TSP\nDIMENSION: 1e300\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n", "d.tsp");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("d.tsp:3: DIMENSION must be a whole number from 1 to 100000"),
              std::string::npos) << e.what();
  }
}

TEST(Instance, ErrorsNameTheLineAndTheProblem) {
  EXPECT_EQ(parse_error("0 0 0\n1 x 0\n"), "bad.txt:2: expected a finite number, got 'x'");
  EXPECT_EQ(parse_error("0 0 0\n1 2e 0\n"), "bad.txt:2: expected a finite number, got '2e'");
  EXPECT_EQ(parse_error("0 0 0\n1 nan 0\n"), "bad.txt:2: expected a finite number, got 'nan'");
  EXPECT_EQ(parse_error("0 0 0\n# c\n1 inf 0\n"), "bad.txt:3: expected a finite number, got 'inf'");
  EXPECT_EQ(parse_error("0 0 0\n1\n"), "bad.txt:2: expected 2 to 4 columns (x y [z [radius]]), found 1");
  EXPECT_EQ(parse_error("0 0 0 1 1\n1 1\n"), "bad.txt:1: expected 2 to 4 columns (x y [z [radius]]), found 5");
  EXPECT_EQ(parse_error("0 0 0\n1 1 1 -0.5\n"), "bad.txt:2: negative sensing radius -0.5");
  EXPECT_EQ(parse_error(""), "bad.txt: no locations (empty file?)");
  EXPECT_EQ(parse_error("# only a comment\n"), "bad.txt: no locations (empty file?)");
  EXPECT_EQ(parse_error("1 2 3\n"), "bad.txt: 1 location found, at least 2 are needed (the depot and one more)");
  EXPECT_THROW(read_instance("/nonexistent/instance.txt"), InputError);
}

TEST(Instance, ReadsTsplib) {
  const Instance i = read_instance(std::string(SURVPLAN_TEST_DATA) + "/berlin52.tsp");
  ASSERT_EQ(i.size(), 52u);
  EXPECT_EQ(i.name, "berlin52");
  EXPECT_EQ(i.locations[0].position, Vec3(565, 575, 0));
  EXPECT_EQ(read_instance(std::string(SURVPLAN_TEST_DATA) + "/st70.tsp").size(), 70u);
  const Instance e3 = parse_instance(
      "NAME: tiny\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_3D\nNODE_COORD_SECTION\n1 0 0 1\n2 3 4 5\nEOF\n", "t");
  EXPECT_EQ(e3.locations[1].position, Vec3(3, 4, 5));
  EXPECT_EQ(parse_error("DIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 1\nEOF\n"),
            "bad.txt: DIMENSION is 3 but 2 nodes are listed");
  EXPECT_EQ(parse_error("EDGE_WEIGHT_TYPE: GEO\nNODE_COORD_SECTION\n1 0 0\n"),
            "bad.txt:2: EDGE_WEIGHT_TYPE 'GEO' is not supported (EUC_2D or EUC_3D)");
}

TEST(Instance, ReadsTheCetspBenchmarkFormat) {
  // The benchmark's own file and the copy written in the text format by hand hold the same locations.
  const Instance cetsp = read_instance(std::string(SURVPLAN_INSTANCES) + "/cetsp/concentricCircles5.txt");
  const Instance text = read_instance(std::string(SURVPLAN_TEST_DATA) + "/concentricCircles5.txt");
  ASSERT_EQ(cetsp.size(), 149u);
  ASSERT_EQ(cetsp.size(), text.size());
  for (std::size_t i = 0; i < cetsp.size(); ++i) {
    EXPECT_EQ(cetsp.locations[i].position, text.locations[i].position) << i;
    EXPECT_EQ(cetsp.locations[i].radius, text.locations[i].radius) << i;
  }
  EXPECT_EQ(cetsp.name, "concentricCircles5");
  const Instance small = parse_instance("//c\n1 2 0 0.5 7\n3 4 0 1 7\n//Depot is 10, 20, 0\n", "x.txt");
  ASSERT_EQ(small.size(), 3u);
  EXPECT_EQ(small.locations[0].position, Vec3(10, 20, 0));
  EXPECT_EQ(small.locations[0].radius, 0.0);
  EXPECT_EQ(small.locations[2].radius, 1.0);
  EXPECT_EQ(parse_error("1 2 0 0.5\n//Depot is 0, 0, 0\n"), "bad.txt:1: expected 5 columns (x y z radius demand), found 4");
  EXPECT_EQ(parse_error("1 2 0 0.5 1\n//Depot is 0, 0\n"),
            "bad.txt:2: expected the depot as 'X, Y, Z', found 2 numbers");
  EXPECT_EQ(parse_error("1 2 0 -1 1\n//Depot is 0, 0, 0\n"), "bad.txt:1: negative radius -1");
  EXPECT_EQ(parse_error("//Depot is 0, 0, 0\n"), "bad.txt: 1 location found, at least 2 are needed (the depot and one more)");
}

TEST(Instance, WriteThenReadRoundTrips) {
  const Instance a = parse_instance("0 0 5\n1.25 -3 7 0.5\n", "x");
  const std::string file = testing::TempDir() + "/roundtrip.txt";
  write_instance(a, file, "made by a test");
  const Instance b = read_instance(file);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.locations[1].position, a.locations[1].position);
  EXPECT_EQ(b.locations[1].radius, 0.5);
  EXPECT_FALSE(b.locations[0].radius.has_value());
}

TEST(Limits, ValidationNamesTheBadValue) {
  EXPECT_NO_THROW(VehicleLimits{}.validate());
  try {
    VehicleLimits{5, 2, -1, 1}.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "vehicle limit v_vert must be finite and positive, got -1");
  }
  EXPECT_THROW((VehicleLimits{5, std::nan(""), 1, 1}.validate()), InputError);
  EXPECT_THROW((VehicleLimits{5, 2, 1, 0}.validate()), InputError);
  const VehicleLimits l = VehicleLimits::parse("4,1.5,0.5,0.25");
  EXPECT_EQ(l.a_vert, 0.25);
  EXPECT_THROW(VehicleLimits::parse("4,1.5,0.5"), InputError);
  EXPECT_THROW(VehicleLimits::parse("4,1.5,x,1"), InputError);
  EXPECT_THROW(VehicleLimits::parse("4,1.5,inf,1"), InputError);
}

TEST(Problem, RejectsBadDelta) {
  Problem p{parse_instance("0 0\n1 1\n", "x"), -1.0, {}};
  EXPECT_THROW(p.validate(), InputError);
  p.delta = std::numeric_limits<double>::infinity();
  EXPECT_THROW(p.validate(), InputError);
  p.delta = 0.0;
  EXPECT_NO_THROW(p.validate());
}

}  // namespace
}  // namespace survplan

#include "survplan/model/instance_generator.hpp"

namespace survplan {
namespace {

TEST(InstanceGenerator, AltitudesStayInRangeAndTheDepotTakesTheLowest) {
  const Instance base = read_instance(std::string(SURVPLAN_INSTANCES) + "/paper22-2d.txt");
  const Instance a = with_random_altitudes(base, 5, 20, 9), b = with_random_altitudes(base, 5, 20, 9);
  ASSERT_EQ(a.size(), base.size());
  EXPECT_EQ(a.locations[0].position.z(), 5.0);
  bool varied = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.locations[i].position, b.locations[i].position);
    EXPECT_EQ(a.locations[i].position.head<2>(), base.locations[i].position.head<2>());
    EXPECT_GE(a.locations[i].position.z(), 5.0);
    EXPECT_LT(a.locations[i].position.z(), 20.0);
    varied = varied || a.locations[i].position.z() > 6.0;
  }
  EXPECT_TRUE(varied);
  EXPECT_NE(with_random_altitudes(base, 5, 20, 10).locations[1].position, a.locations[1].position);
  EXPECT_THROW(with_random_altitudes(base, 10, 5, 1), InputError);
  EXPECT_THROW(random_instance(1, 10, 10, 0, 0, 1), InputError);
  EXPECT_THROW(random_instance(5, -10, 10, 0, 0, 1), InputError);
  // Never an instance the reader refuses (issue #24, finding 10: --area 1e7x5).
  EXPECT_THROW(random_instance(5, 1e7, 5, 0, 0, 1), InputError);
  EXPECT_THROW(with_random_altitudes(base, 0, 2e6, 1), InputError);
  EXPECT_NO_THROW(random_instance(5, 1e6, 5, 0, 0, 1));
}

// The committed 3D instances are what instances/generate.sh makes from their recorded seeds.
TEST(InstanceGenerator, CommittedInstancesMatchTheirSeeds) {
  const std::string dir(SURVPLAN_INSTANCES);
  const Instance base22 = read_instance(dir + "/paper22-2d.txt");
  const Instance base100 = read_instance(dir + "/random100-2d.txt");
  EXPECT_EQ(base100.size(), 100u);
  const Instance r100 = random_instance(100, 170, 105, 5, 5, 100);
  for (std::size_t i = 0; i < 100; ++i) {
    EXPECT_LT((r100.locations[i].position - base100.locations[i].position).norm(), 1e-6);
  }
  for (const int high : {10, 15, 20}) {
    for (const int seed : {1, 10}) {
      const Instance file = read_instance(fmt::format("{}/3d/paper22-z5-{}-s{}.txt", dir, high, seed));
      const Instance made = with_random_altitudes(base22, 5, high, static_cast<std::uint64_t>(seed));
      ASSERT_EQ(file.size(), made.size());
      for (std::size_t i = 0; i < file.size(); ++i) {
        EXPECT_LT((file.locations[i].position - made.locations[i].position).norm(), 1e-6) << high << " " << seed;
      }
    }
  }
}

}  // namespace
}  // namespace survplan
