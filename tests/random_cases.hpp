#pragma once
// Seeded random curves and tours for property tests. SURVPLAN_TEST_CASES sets how many (CI may run more).
#include <algorithm>
#include <cstdlib>
#include <random>
#include <string>

#include <fmt/format.h>

#include "survplan/model/bezier.hpp"
#include "survplan/model/smooth_chain.hpp"

namespace survplan::test {

// Under the sanitizers (30-40 times slower) a fifth of the cases: the same code paths, which is what they check.
inline int case_count(int fallback) {
  const char* env = std::getenv("SURVPLAN_TEST_CASES");
#ifdef SURVPLAN_SANITIZED
  fallback = std::max(1, fallback / 5);
#endif
  return env ? std::max(1, std::atoi(env)) : fallback;
}

inline CubicBezier random_curve(std::mt19937_64& rng, bool planar) {
  std::uniform_real_distribution<double> xy(-20.0, 20.0), z(0.0, 10.0);
  CubicBezier c;
  for (auto& p : c.b) p = Vec3(xy(rng), xy(rng), planar ? 5.0 : z(rng));
  return c;
}

/// A closed Catmull-Rom tour through n random locations in a 60 m square, altitudes in [5, 5 + climb].
inline Path random_tour(std::mt19937_64& rng, int n, double climb) {
  std::uniform_real_distribution<double> xy(0.0, 60.0), z(5.0, 5.0 + climb);
  std::uniform_real_distribution<double> scale(0.3, 1.8);
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) points.emplace_back(xy(rng), xy(rng), climb > 0.0 ? z(rng) : 5.0);
  return catmull_rom_tour(points, scale(rng));
}

inline std::string describe(const CubicBezier& c) {
  std::string s = "{";
  for (const auto& p : c.b) s += fmt::format("{{{:.17g}, {:.17g}, {:.17g}}}, ", p.x(), p.y(), p.z());
  return s + "}";
}

}  // namespace survplan::test
