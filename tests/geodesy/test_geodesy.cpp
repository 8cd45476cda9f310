// geodesy/src/geodesy.cpp and formats/src/geo_instance.cpp: the local frame on the Earth, and instances read from a map.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "survplan/system/error.hpp"
#include "survplan/formats/geo_instance.hpp"
#include "survplan/geodesy/geodesy.hpp"
#include "survplan/geodesy/geoid.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"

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
  EXPECT_THROW(LocalFrame({50.0, 14.0, -1e308}), InputError);  // issue #34, finding 8: the height is range-checked
  EXPECT_THROW(LocalFrame({50.0, 14.0, std::nan("")}), InputError);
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

// The depot is the feature marked so, wherever it stands; radius and altitude (above the take-off point) come from
// the properties; the origin is the depot, its height unknown when no Point has a third coordinate.
TEST(GeoInstance, GeoJsonPointsBecomeTheLocalFrameAtTheDepot) {
  const std::string text = collection({feature(14.416, 50.1, "\"radius\": 3.5"),
                                       feature(14.415, 50.1, "\"depot\": true"),
                                       feature(14.415, 50.101, "\"altitude\": 10")});
  const Instance inst = parse_instance(text, "m.geojson");
  ASSERT_EQ(inst.size(), 3u);
  ASSERT_TRUE(inst.origin);
  EXPECT_EQ(*inst.origin, (GeoOrigin{50.1, 14.415, std::nullopt}));
  EXPECT_LT(inst.locations[0].position.norm(), 1e-9);         // the depot at the origin, on the ground
  EXPECT_NEAR(inst.locations[1].position.x(), 71.55, 0.05);  // 0.001 deg east at 50.1 N
  EXPECT_EQ(inst.locations[1].radius, 3.5);
  EXPECT_NEAR(inst.locations[2].position.y(), 111.23, 0.05);
  EXPECT_DOUBLE_EQ(inst.locations[2].position.z(), 10.0);
}

// RFC 7946 section 3.1.1: a Point's third value is its height above the WGS84 ellipsoid. The depot's is the take-off
// point's: it becomes the origin's height, and every altitude is taken relative to it (issue #34, finding 5: a depot
// at 300 m and a location at 330 m gave a waypoint 330 m above home).
TEST(GeoInstance, GeoJsonHeightsAreAboveTheEllipsoidAndTakenRelativeToTheDepot) {
  const Instance inst = parse_instance(collection({feature(14.415, 50.1, "\"depot\": true", ", 300"),
                                                   feature(14.416, 50.1, "", ", 330"),
                                                   feature(14.416, 50.101, "\"altitude\": 12", ", 312")}),
                                       "m.geojson");
  ASSERT_TRUE(inst.origin && inst.origin->height);
  EXPECT_DOUBLE_EQ(*inst.origin->height, 300.0);
  EXPECT_DOUBLE_EQ(inst.locations[0].position.z(), 0.0);
  EXPECT_DOUBLE_EQ(inst.locations[1].position.z(), 30.0);
  EXPECT_DOUBLE_EQ(inst.locations[2].position.z(), 12.0);
  // "altitude" and the height must agree; heights are all or none; the depot's altitude above itself is 0.
  EXPECT_NE(error_of(collection({feature(14.415, 50.1, "\"depot\": true", ", 300"),
                                 feature(14.416, 50.1, "\"altitude\": 5", ", 330")}))
                .find("differs"),
            std::string::npos);
  EXPECT_NE(error_of(collection({feature(14.415, 50.1, "\"depot\": true", ", 300"), feature(14.416, 50.1, "")}))
                .find("1 of 2 Points have a height"),
            std::string::npos);
  // A depot with an "altitude" is that far above its take-off point, the ground under it.
  const Instance up = parse_instance(collection({feature(14.415, 50.1, "\"depot\": true, \"altitude\": 5", ", 305"),
                                                 feature(14.416, 50.1, "", ", 310")}),
                                     "m.geojson");
  EXPECT_EQ(up.origin->height, 300.0);
  EXPECT_DOUBLE_EQ(up.locations[0].position.z(), 5.0);
  EXPECT_DOUBLE_EQ(up.locations[1].position.z(), 10.0);
  EXPECT_NE(error_of(collection({feature(14.415, 50.1, "\"depot\": true", ", 1e5"), feature(14.416, 50.1, "", ", 0")}))
                .find("outside -600..9000"),
            std::string::npos);
}

// Issue #34, finding 8: a GeoJSON text that is a single Feature, a bare array or a lower-case type was read as the
// text format; now each is GeoJSON, read or refused as such.
TEST(GeoInstance, EveryJsonTextIsReadAsGeoJson) {
  EXPECT_NE(error_of("[1, 2, 3]").find("a GeoJSON text is an object"), std::string::npos);
  EXPECT_NE(error_of("{\"type\": \"featurecollection\", \"features\": []}").find("case-sensitive"), std::string::npos);
  EXPECT_NE(error_of(feature(14.415, 50.1, "\"depot\": true")).find("at least 2"), std::string::npos);
  EXPECT_NE(error_of("\xEF\xBB\xBF" + collection({feature(14.415, 50.1, "\"depot\": true")})).find("at least 2"),
            std::string::npos);
  // 200 000-deep nesting inside the properties is refused before the document is built (it crashed the reader).
  const std::string deep = "{\"type\": \"FeatureCollection\", \"x\": " + std::string(200000, '[') + std::string(200000, ']') +
                           ", \"features\": []}";
  EXPECT_NE(error_of(deep).find("nested deeper"), std::string::npos);
  EXPECT_NE(error_of("{\"type\": \"FeatureCollection\", \"crs\": {\"properties\": 5}, \"features\": []}").find("not WGS84"),
            std::string::npos);
}

// Issue #34, finding 8: the far side of the Earth folded onto the tangent plane ([180, 0] from [0, 0] read as the
// depot itself). Beyond the span where the plane keeps distances within 0.1 %, a point is refused, named by its
// feature.
TEST(GeoInstance, PointsBeyondTheLocalPlanesSpanAreRefused) {
  EXPECT_NEAR(local_frame_span_m(), 284950.0, 100.0);
  EXPECT_NE(error_of(collection({feature(0, 0, "\"depot\": true"), feature(180, 0, "")})).find("feature 2: 20003.9 km from the take-off point"),
            std::string::npos);
  EXPECT_NE(error_of(collection({feature(0, 0, ""), feature(179.9, 0, "\"depot\": true")})).find("feature 1:"),
            std::string::npos);
  EXPECT_NO_THROW(parse_instance(collection({feature(0, 0, "\"depot\": true"), feature(2.5, 0, "")}), "m.geojson"));
  // Where the plane is used, its distances stay within 0.1 % of the geodesic's (GeographicLib's Geodesic).
  const Instance inst = parse_instance(collection({feature(0, 0, "\"depot\": true"), feature(2.5, 0, ""), feature(0, 2.5, "")}),
                                       "m.geojson");
  for (std::size_t i = 1; i < 3; ++i) {
    const double s = geodesic_distance_m(0, 0, i == 1 ? 0 : 2.5, i == 1 ? 2.5 : 0);
    EXPECT_NEAR(inst.locations[i].position.norm() / s, 1.0, 1e-3);
  }
  EXPECT_THROW(LocalFrame({0, 0, std::nullopt}).to_geo(Vec3(3e5, 0, 0)), InputError);
}

TEST(GeoInstance, BadGeoJsonIsRefusedNamingTheFeature) {
  const std::string depot = feature(14.415, 50.1, "\"depot\": true");
  EXPECT_NE(error_of(collection({feature(14.4, 50.1, ""), feature(14.4, 50.2, "")})).find("no feature is the depot"),
            std::string::npos);
  EXPECT_NE(error_of(collection({depot, depot})).find("feature 2: a second depot"), std::string::npos);
  EXPECT_NE(error_of(collection({depot, feature(14.4, 95.0, "")})).find("feature 2: latitude 95"), std::string::npos);
  EXPECT_NE(error_of(collection({depot, feature(200.0, 50.0, "")})).find("longitude 200"), std::string::npos);
  EXPECT_NE(error_of(collection({depot, feature(14.4, 50.0, "\"radius\": -1")})).find("negative"), std::string::npos);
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
  EXPECT_FALSE(inst.origin->height);  // `alt` is above the take-off point: the ellipsoid's height is not known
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
  refuses("lat,lon,speed\n50,14,0\n", "column 3 of the header is 'speed'");
  refuses("lat,lon\n", "a header and no locations");
  EXPECT_EQ(parse_instance("lat,lon,alt\n50,14,3\n50.001,14,5\n", "f.csv").locations[0].position.z(), 3.0);
  // Issue #34, finding 8: whitespace inside a number was dropped ("1 4.4151" read as 14.4151).
  refuses("lat,lon\n50.1,14.415\n50.1,1 4.4151\n", "f.csv:3 column 2: expected a finite number, got '1 4.4151'");
}

// Issue #34, findings 7 and 8: what spreadsheets write (a UTF-8 byte order mark), the columns in another order
// (lon,lat), and the datum named by the header: `height` above the WGS84 ellipsoid, `amsl` above mean sea level.
TEST(GeoInstance, CsvHeadersNameTheirColumnsAndTheirDatum) {
  const Instance bom = parse_instance("\xEF\xBB\xBFlat,lon\n50.1,14.415\n50.1005,14.415\n", "f.csv");
  EXPECT_NEAR(bom.locations[1].position.y(), 55.6, 0.1);
  const Instance swapped = parse_instance("lon , lat\n14.415,50.1\n14.415, 50.1005\n", "f.csv");
  EXPECT_NEAR(swapped.locations[1].position.y(), 55.6, 0.1);
  EXPECT_EQ(swapped.origin->latitude, 50.1);
  const Instance h = parse_instance("lat,lon,height\n50.1,14.415,250\n50.1005,14.415,262\n", "f.csv");
  EXPECT_EQ(h.origin->height, 250.0);
  EXPECT_DOUBLE_EQ(h.locations[1].position.z(), 12.0);
  if (Geoid::installed()) {
    // 204.9259 m above mean sea level is 250 m above the ellipsoid at 50.1 N 14.415 E (PROJ's cs2cs on EGM96).
    const Instance msl = parse_instance("lat,lon,amsl\n50.1,14.415,204.9259\n50.1005,14.415,216.9259\n", "f.csv");
    EXPECT_NEAR(*msl.origin->height, 250.0, 1e-3);
    EXPECT_NEAR(msl.locations[1].position.z(), 12.0, 0.01);  // the geoid rises 1.3 mm over the 55 m between them
  }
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
  EXPECT_FALSE(back.origin->height);
  EXPECT_FALSE(parse_instance("# geodetic origin: 50 14\n0 0\n1 1\n", "t.txt").origin->height);
  EXPECT_EQ(parse_instance("# geodetic origin: 50 14 250\n0 0\n1 1\n", "t.txt").origin->height, 250.0);
  EXPECT_THROW(parse_instance("# geodetic origin: 50 14 -1e308\n0 0\n1 1\n", "t.txt"), InputError);
}

}  // namespace
}  // namespace survplan
