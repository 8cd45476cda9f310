#include <gtest/gtest.h>

#include <numbers>

#include <fstream>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "survplan/baselines/dubins_tour.hpp"
#include "survplan/baselines/etsp.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan {
namespace {

SolverResult run(const std::string& solver, const Problem& p, double rho) {
  SolverOptions o;
  o.params["rho"] = std::to_string(rho);
  return make_solver(solver)->solve(p, o);
}

Problem paper(const char* file, double delta) {
  return {read_instance(std::string(SURVPLAN_INSTANCES) + "/" + file), delta, {}};
}

TEST(DubinsSolvers, PaperInstanceToursAreVerifiedAndKeepTheirMeasuredLengths) {
  // AA and LIO are deterministic; their lengths at rho = 5 m as the headline sweep measured them (results/
  // thresholds.csv and its CSV: aa 425.1 and 398.9 m, lio 348.5 and 294.4 m at delta 0 and 2.5). 2 % either way:
  // a 3 % longer tour fails, and so does one 3 % shorter, which would more likely be broken geometry than progress.
  const struct {
    double delta, aa, lio;
  } measured[] = {{0.0, 425.1, 348.5}, {2.5, 398.9, 294.4}};
  for (const auto& m : measured) {
    const Problem p = paper("paper22-2d.txt", m.delta);
    const SolverResult aa = run("aa", p, 5.0), lio = run("lio", p, 5.0);
    for (const auto* r : {&aa, &lio}) {
      EXPECT_TRUE(r->stats.feasible) << r->stats.message;
      EXPECT_TRUE(verify(p, r->solution).ok());
      EXPECT_EQ(nlohmann::json::parse(r->solution.parameters_json).at("rho"), 5.0) << "rho is kept once, as a parameter";
    }
    // A Dubins path is never shorter than the straight line: at delta = 0 no tour beats the ETSP's 261.71 m.
    if (m.delta == 0.0) {
      EXPECT_GE(lio.solution.length_m, 261.71);
    }
    EXPECT_NEAR(aa.solution.length_m, m.aa, 0.02 * m.aa) << m.delta;
    EXPECT_NEAR(lio.solution.length_m, m.lio, 0.02 * m.lio) << m.delta;
    EXPECT_LE(lio.solution.length_m, aa.solution.length_m + 1e-9) << m.delta;
    EXPECT_GT(lio.solution.tte_s, 54.8);
  }
}

TEST(DubinsSolvers, SomDubinsGivesVerifiedReproducibleTours) {
  for (const char* file : {"paper22-2d.txt", "paper22-3d.txt"}) {
    for (const double delta : {0.0, 2.5}) {
      const Problem p = paper(file, delta);
      const SolverResult a = run("som-dubins", p, 5.0), b = run("som-dubins", p, 5.0);
      EXPECT_TRUE(a.stats.feasible) << file << " " << delta << ": " << a.stats.message;
      EXPECT_EQ(a.solution.length_m, b.solution.length_m);
      EXPECT_EQ(a.solution.sequence.size(), p.instance.size());
    }
  }
}

TEST(DubinsSolvers, ThreeDimensionalToursClimbOnHelices) {
  const Problem p = paper("paper22-3d.txt", 0.0);
  const SolverResult r = run("lio", p, 5.0);
  EXPECT_TRUE(r.stats.feasible) << r.stats.message;
  bool helix = false;
  for (const auto& s : r.solution.path.segments) {
    if (const auto* a = std::get_if<ArcSegment>(&s)) helix = helix || a->z0 != a->z1;
  }
  EXPECT_TRUE(helix);
}

// The published branch-and-bound lower bounds: a correct tour can never be shorter.
TEST(DubinsSolvers, NoTourBeatsThePublishedLowerBound) {
  const std::string dir = std::string(SURVPLAN_TEST_DATA) + "/dtspn";
  std::ifstream csv(dir + "/bounds.csv");
  std::string line;
  std::getline(csv, line);
  int checked = 0;
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::string name, rho, lb, ub;
    std::getline(row, name, ','), std::getline(row, rho, ','), std::getline(row, lb, ','), std::getline(row, ub, ',');
    const Problem p{read_instance(dir + "/" + name + ".txt"), 0.0, {}};
    for (const char* solver : {"aa", "lio", "som-dubins"}) {
      const SolverResult r = run(solver, p, std::stod(rho));
      EXPECT_TRUE(r.stats.feasible) << name << " " << solver << ": " << r.stats.message;
      EXPECT_GE(r.solution.length_m, std::stod(lb) - 1e-6) << name << " " << solver;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 24);
}

TEST(DubinsSolvers, LioScanLeavesTheLoopsAClimbCannot) {
  // rho = 1 m among regions a few metres apart: from AA's headings the step climb stays in tours with full turns.
  const Problem p{read_instance(std::string(SURVPLAN_TEST_DATA) + "/dtspn/dtspn-30-01-100-1.txt"), 0.0, {}};
  SolverOptions o;
  o.params = {{"rho", "1"}, {"scan", "0"}};
  const double plain = make_solver("lio")->solve(p, o).solution.length_m;
  o.params["scan"] = "16";
  const SolverResult scanned = make_solver("lio")->solve(p, o);
  EXPECT_TRUE(scanned.stats.feasible) << scanned.stats.message;
  EXPECT_LT(scanned.solution.length_m, 0.9 * plain);  // 52.2 m against 64.0 m when measured
}

TEST(DubinsSolvers, GradientSearchShortensAndKeepsWaypointsInTheirDisks) {
  const Problem p = paper("paper22-2d.txt", 2.5);
  const DubinsGeometry g(5.0);
  const auto order = etsp_order(p);
  DubinsTour tour = alternating_tour(order, shorten_in_neighbourhoods(p, order));
  const double before = tour_length(g, tour);
  const int passes = gradient_optimise(p, g, tour, {});
  EXPECT_GT(passes, 1);
  EXPECT_LT(tour_length(g, tour), 0.95 * before);  // 366.1 m from 398.9 m when measured
  const Plan plan = dubins_plan(g, tour, passes);
  Solution s;
  s.sequence = plan.sequence, s.waypoints = plan.waypoints, s.path = plan.path;
  s.tte_s = VelocityProfiler(p.limits).travel_time(s.path);
  EXPECT_TRUE(verify(p, s).ok());
  // A second run from its result finds (almost) nothing more.
  const double after = tour_length(g, tour);
  gradient_optimise(p, g, tour, {});
  EXPECT_LE(tour_length(g, tour), after + 1e-12);
  EXPECT_GT(tour_length(g, tour), 0.99 * after);
}

TEST(DubinsSolvers, RejectABadRadius) {
  const Problem p{parse_instance("0 0\n10 0\n5 5\n", "t"), 0.0, {}};
  EXPECT_THROW(run("lio", p, -1.0), InputError);
  EXPECT_THROW(run("aa", p, 0.0), InputError);
}

}  // namespace
}  // namespace survplan

#include "survplan/baselines/dubins_tte.hpp"
#include "survplan/model/velocity_profile.hpp"

namespace survplan {
namespace {

// The paper's Dubins TTE model in closed form against the common profile on the sampled tour: within 0.5 %.
TEST(DubinsTte, ClosedFormAgreesWithTheCommonProfile) {
  for (const double rho : {2.0, 5.0, 8.0, 12.5}) {
    for (const double delta : {0.0, 2.5}) {
      const Problem p = paper("paper22-2d.txt", delta);
      const SolverResult r = run("lio", p, rho);
      const double closed = dubins_travel_time(r.solution.path, p.limits);
      EXPECT_NEAR(closed, r.solution.tte_s, 0.005 * closed) << "rho " << rho << " delta " << delta;
      // A single arc from rest to rest: the ramp on a circle integrates to 1.311 sqrt(rho / a) per side.
    }
  }
  const double rho = 5.0;
  const Path quarter{{ArcSegment{Vec2(0, 0), rho, 0.0, 20.0 / rho, 0.0, 0.0}}};  // a long arc, 20 m
  const VehicleLimits lim{};
  const double v = std::sqrt(rho * lim.a_horiz);
  const double ramp_s = std::numbers::pi * rho / 4.0, ramp_t = 0.5 * std::sqrt(rho / lim.a_horiz) * 2.6220575542921198;
  const double expect = 2.0 * ramp_t + (20.0 - 2.0 * ramp_s) / v;
  EXPECT_NEAR(dubins_travel_time(quarter, lim), expect, 1e-9);
  EXPECT_NEAR(VelocityProfiler(lim).travel_time(quarter), expect, 0.005 * expect);
}

TEST(DubinsTte, RejectsWhatItCannotModel) {
  const Path climb{{LineSegment{Vec3(0, 0, 0), Vec3(10, 0, 2)}}};
  EXPECT_THROW(dubins_travel_time(climb, {}), InputError);
  const Path bezier{{CubicBezier{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)}}}};
  EXPECT_THROW(dubins_travel_time(bezier, {}), InputError);
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// Seeded with the LIO tour, the memetic search keeps the best it sees: never longer than LIO, and with a fixed
// number of children (no time limit reached) the same seed gives the same tour.
TEST(Memetic, NeverWorseThanLioAndReproducibleWithAFixedBudget) {
  const Problem p = paper("paper22-2d.txt", 0.0);
  SolverOptions o;
  o.params.emplace("rho", "5");
  o.params.emplace("generations", "300");
  o.time_limit_s = 120.0;
  const SolverResult a = make_solver("memetic")->solve(p, o), b = make_solver("memetic")->solve(p, o);
  EXPECT_TRUE(a.stats.feasible) << a.stats.message;
  EXPECT_EQ(a.stats.epochs, 300);
  EXPECT_EQ(a.solution.length_m, b.solution.length_m);
  EXPECT_LE(a.solution.length_m, run("lio", p, 5.0).solution.length_m + 1e-9);
  o.seed = 2;
  EXPECT_TRUE(make_solver("memetic")->solve(p, o).stats.feasible);
  o.params["gradient"] = "1";  // the paper's approximate-gradient local search instead of LIO's climb
  const SolverResult c = make_solver("memetic")->solve(p, o);
  EXPECT_TRUE(c.stats.feasible) << c.stats.message;
  EXPECT_LE(c.solution.length_m, run("lio", p, 5.0).solution.length_m + 1e-9);
  o.params["gradient"] = "2";
  EXPECT_THROW(make_solver("memetic")->solve(p, o), InputError);
}

TEST(Memetic, NeighbourhoodsAndThreeDimensionsGiveVerifiedTours) {
  SolverOptions o;
  o.params.emplace("rho", "5");
  o.params.emplace("generations", "100");
  for (const char* file : {"paper22-2d.txt", "paper22-3d.txt"}) {
    const Problem p = paper(file, 2.5);
    const SolverResult r = make_solver("memetic")->solve(p, o);
    EXPECT_TRUE(r.stats.feasible) << file << ": " << r.stats.message;
  }
  o.params.emplace("population", "0");
  EXPECT_THROW(make_solver("memetic")->solve(paper("paper22-2d.txt", 0.0), o), InputError);
}

}  // namespace
}  // namespace survplan

namespace survplan {
namespace {

// A property over random instances: own radii from 0 to 4 m, turning radii from 0.001 to 20 m, 13 to 40
// locations (past Held-Karp, into the branch-and-cut): no Dubins solver returns a tour its verifier rejects.
// Found by issue "Every command survives every input": a tour missing locations, from an integer point of GLPK's
// rounding heuristic that had subtours.
TEST(DubinsSolvers, NeverReturnAnInfeasibleTour) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> xy(0.0, 80.0), radius(0.0, 4.0), unit(0.0, 1.0);
  for (int k = 0; k < 8; ++k) {
    Instance instance;
    instance.name = "random";
    const int n = 13 + static_cast<int>(unit(rng) * 28);
    for (int i = 0; i < n; ++i) {
      Location l{Vec3(xy(rng), xy(rng), 5.0), std::nullopt};
      if (i > 0 && unit(rng) < 0.7) l.radius = radius(rng);
      instance.locations.push_back(l);
    }
    const Problem p{instance, 1.0, {}};
    const double rho = std::pow(10.0, -3.0 + unit(rng) * std::log10(20000.0));  // 0.001 .. 20 m
    for (const char* solver : {"aa", "lio", "som-dubins", "memetic"}) {
      SolverOptions o;
      o.params["rho"] = fmt::format("{}", rho);
      if (std::string(solver) == "memetic") o.params["generations"] = "50";
      const SolverResult r = make_solver(solver)->solve(p, o);
      EXPECT_TRUE(r.stats.feasible) << solver << ", case " << k << ", n " << n << ", rho " << rho << ": "
                                    << r.stats.message;
    }
  }
}

}  // namespace
}  // namespace survplan
