// core/src/geodesy.cpp and core/src/geo_instance.cpp: the local frame on the Earth, and instances read from a map.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "survplan/core/error.hpp"
#include "survplan/core/geo_instance.hpp"
#include "survplan/core/geodesy.hpp"
#include "survplan/core/instance.hpp"

namespace survplan {
namespace {

// WGS84 -> local -> WGS84 and local -> WGS84 -> local, over 10 km, at the equator, mid latitudes and near a pole.
TEST(Geodesy, RoundTripsStayWithinAMillimetreOverTenKilometres) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> metres(-10000.0, 10000.0), altitude(0.0, 120.0);
  for (const GeoOrigin origin : {GeoOrigin{0.0, 0.0, 0.0}, GeoOrigin{50.1, 14.415, 235.0}, GeoOrigin{-33.9, 151.2, 0.0},
                                 GeoOrigin{78.2, 15.6, 10.0}}) {
    const LocalFrame frame(origin);
    for (int k = 0; k < 200; ++k) {
      const Vec3 local(metres(rng), metres(rng), altitude(rng));
      const GeoPoint p = frame.to_geo(local);
      EXPECT_LT((frame.to_local(p) - local).norm(), 1e-3) << origin.latitude;
      EXPECT_NEAR(p.altitude, local.z(), 1e-6);  // z is the altitude, curvature or not
      const Vec3 again = frame.to_local(p);
      const GeoPoint q = frame.to_geo(again);
      EXPECT_NEAR(q.latitude, p.latitude, 1e-11);
      EXPECT_NEAR(q.longitude, p.longitude, 1e-11);
    }
  }
}

// One hundredth of a degree at 50 N is 1112.3 m of the meridian (WGS84's radius of curvature there, 6 372 975 m)
// and 717.0 m of the parallel (the prime vertical's 6 390 702 m times cos 50 deg): the frame is metres on the
// Earth, east and north.
TEST(Geodesy, AHundredthOfADegreeIsTheMetresOfTheEllipsoid) {
  const LocalFrame frame({50.0, 14.0, 0.0});
  const Vec3 north = frame.to_local({50.01, 14.0, 0.0}), east = frame.to_local({50.0, 14.01, 0.0});
  EXPECT_NEAR(north.y(), 1112.3, 1.0);
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
  EXPECT_NEAR(east.x(), 716.9, 1.0);
  // The parallel bends north of the tangent plane's east axis, by x^2 tan(lat) / 2N = 4.8 cm here.
  EXPECT_NEAR(east.y(), 717.0 * 717.0 * std::tan(50.0 * M_PI / 180.0) / (2.0 * 6390702.0), 0.002);
}

TEST(Geodesy, CoordinatesOutOfRangeAreRefused) {
  EXPECT_THROW(LocalFrame({91.0, 0.0, 0.0}), InputError);
  EXPECT_THROW(LocalFrame({0.0, 181.0, 0.0}), InputError);
  EXPECT_THROW(LocalFrame({std::nan(""), 0.0, 0.0}), InputError);
  EXPECT_NO_THROW(check_geo_point(-90.0, 180.0, "x"));
}

std::string feature(double lon, double lat, const std::string& props, const std::string& extra = "") {
  return "{\"type\": \"Feature\", \"geometry\": {\"type\": \"Point\", \"coordinates\": [" + std::to_string(lon) + ", " +
         std::to_string(lat) + extra + "]}, \"properties\": {" + props + "}}";
}

std::string collection(const std::vector<std::string>& features) {
  std::string out = "{\"type\": \"FeatureCollection\", \"features\": [";
  for (std::size_t i = 0; i < features.size(); ++i) out.append(i ? ", " : "").append(features[i]);
  return out + "]}";
}

std::string error_of(const std::string& text) {
  try {
    parse_instance(text, "m.geojson");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The depot is the feature marked so, wherever it stands; radius and altitude come from the properties or the
// third coordinate; the origin is the depot at height 0.
TEST(GeoInstance, GeoJsonPointsBecomeTheLocalFrameAtTheDepot) {
  const std::string text = collection({feature(14.416, 50.1, "\"radius\": 3.5"),
                                       feature(14.415, 50.1, "\"depot\": true, \"altitude\": 2"),
                                       feature(14.415, 50.101, "\"altitude\": 10")});
  const Instance inst = parse_instance(text, "m.geojson");
  ASSERT_EQ(inst.size(), 3u);
  ASSERT_TRUE(inst.origin);
  EXPECT_EQ(*inst.origin, (GeoOrigin{50.1, 14.415, 0.0}));
  EXPECT_NEAR(inst.locations[0].position.norm() - 2.0, 0.0, 1e-9);  // the depot at the origin, 2 m up
  EXPECT_NEAR(inst.locations[1].position.x(), 71.55, 0.05);         // 0.001 deg east at 50.1 N
  EXPECT_EQ(inst.locations[1].radius, 3.5);
  EXPECT_NEAR(inst.locations[2].position.y(), 111.23, 0.05);
  EXPECT_DOUBLE_EQ(inst.locations[2].position.z(), 10.0);
  EXPECT_EQ(parse_instance(collection({feature(14.415, 50.1, "\"depot\": true"), feature(14.415, 50.1, "", ", 7")}),
                           "m.geojson")
                .locations[1]
                .position.z(),
            7.0);
}

TEST(GeoInstance, BadGeoJsonIsRefusedNamingTheFeature) {
  const std::string depot = feature(14.415, 50.1, "\"depot\": true");
  EXPECT_NE(error_of(collection({feature(14.4, 50.1, ""), feature(14.4, 50.2, "")})).find("no feature is the depot"),
            std::string::npos);
  EXPECT_NE(error_of(collection({depot, depot})).find("feature 2: a second depot"), std::string::npos);
  EXPECT_NE(error_of(collection({depot, feature(14.4, 95.0, "")})).find("feature 2: latitude 95"), std::string::npos);
  EXPECT_NE(error_of(collection({depot, feature(200.0, 50.0, "")})).find("longitude 200"), std::string::npos);
  EXPECT_NE(error_of(collection({depot, feature(14.4, 50.0, "\"radius\": -1")})).find("negative"), std::string::npos);
  EXPECT_NE(error_of(collection({depot, feature(14.4, 50.0, "\"altitude\": 3", ", 4")})).find("differs"),
            std::string::npos);
  EXPECT_NE(error_of(collection({depot, "{\"type\": \"Feature\", \"geometry\": {\"type\": \"LineString\", "
                                        "\"coordinates\": [[0, 0], [1, 1]]}}"}))
                .find("feature 2: its geometry must be a Point"),
            std::string::npos);
  const std::string projected = "{\"type\": \"FeatureCollection\", \"crs\": {\"type\": \"name\", \"properties\": "
                                "{\"name\": \"EPSG:32633\"}}, \"features\": [" + depot + "]}";
  EXPECT_NE(error_of(projected).find("not WGS84"), std::string::npos);
  EXPECT_NE(error_of("{\"type\": \"FeatureCollection\", \"features\": [").find("not valid JSON"), std::string::npos);
  // A description that names another format's keyword does not make it that format.
  const std::string described = "{\"type\": \"FeatureCollection\", \"description\": \"not a NODE_COORD_SECTION, "
                                "no //Depot: line\", \"features\": [" + depot + ", " + feature(14.416, 50.1, "") + "]}";
  EXPECT_EQ(parse_instance(described, "d.geojson").size(), 2u);
}

TEST(GeoInstance, LatLonCsvHasItsDepotFirst) {
  const Instance inst = parse_instance("# a field\nlat,lon,alt,radius\n50.1,14.415,0,0\n50.1005,14.415,6,2\n", "f.csv");
  ASSERT_EQ(inst.size(), 2u);
  EXPECT_EQ(inst.origin->latitude, 50.1);
  EXPECT_NEAR(inst.locations[1].position.y(), 55.6, 0.1);
  EXPECT_EQ(inst.locations[1].position.z(), 6.0);
  EXPECT_EQ(inst.locations[1].radius, 2.0);
  EXPECT_EQ(parse_instance("latitude,longitude\n10,20\n10.001,20\n", "g.csv").locations[1].position.z(), 0.0);
  const auto refuses = [](const std::string& text, const std::string& what) {
    try {
      parse_instance(text, "f.csv");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refuses("lat,lon\n50,14\n50,14,5\n", "f.csv:3: 3 values, the header has 2");
  refuses("lat,lon\n50,14\n95,14\n", "f.csv:3: latitude 95");
  refuses("lat,lon\n50,14\n50,x\n", "f.csv:3");
  refuses("lat,lon,height\n50,14,0\n", "column 3 of the header is 'height'");
  refuses("lat,lon\n", "a header and no locations");
}

// The text format keeps the origin in a comment, so that `generate --from` and friends pass it on.
TEST(GeoInstance, TheTextFormatKeepsTheOrigin) {
  Instance inst = parse_instance("lat,lon\n50.1,14.415\n50.1005,14.415\n", "f.csv");
  const auto file = std::filesystem::temp_directory_path() / "survplan_geo_origin.txt";
  write_instance(inst, file.string());
  const Instance back = read_instance(file.string());
  std::filesystem::remove(file);
  ASSERT_TRUE(back.origin);
  EXPECT_NEAR(back.origin->latitude, 50.1, 1e-10);
  EXPECT_NEAR(back.origin->longitude, 14.415, 1e-10);
  EXPECT_NEAR(back.locations[1].position.y(), inst.locations[1].position.y(), 1e-6);
  EXPECT_THROW(parse_instance("# geodetic origin: 95 14 0\n0 0\n1 1\n", "t.txt"), InputError);
  EXPECT_THROW(parse_instance("# geodetic origin: 50 14\n0 0\n1 1\n", "t.txt"), InputError);
}

}  // namespace
}  // namespace survplan
