// Microbenchmarks of the travel time estimate; "per_sample" is the time per profile sample.
// Run: build/release/bench/survplan_bench_tte --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/smooth_chain.hpp"
#include "survplan/model/velocity_profile.hpp"

namespace survplan {
namespace {

// The paper's 22 locations joined by a Catmull-Rom chain in a fixed good order: a realistic 22-curve tour.
std::vector<CubicBezier> paper_tour(const char* file) {
  const Instance inst = read_instance(std::string(SURVPLAN_INSTANCES) + "/" + file);
  static const std::size_t order[] = {0, 5, 19, 2, 11, 15, 8, 4, 10, 12, 7, 6, 18, 14, 17, 1, 21, 20, 13, 3, 9, 16};
  std::vector<Vec3> pts;
  for (const auto i : order) pts.push_back(inst.locations[i].position);
  std::vector<CubicBezier> curves;
  for (const auto& s : catmull_rom_tour(pts).segments) curves.push_back(std::get<CubicBezier>(s));
  return curves;
}

void set_counters(benchmark::State& state, std::size_t curves, int samples) {
  const double per_iteration = static_cast<double>(curves) * (samples + 1);
  // Seconds per sample, printed with an SI prefix (e.g. "28n" is 28 ns).
  state.counters["per_sample"] = benchmark::Counter(per_iteration * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Two copies of the tour a nanometre apart, alternated, so that the profiler samples every curve every time
// (it reuses the samples of a curve identical to the one it saw last at that position).
void BM_TourTTE(benchmark::State& state, const char* file) {
  const auto a = paper_tour(file);
  auto b = a;
  for (auto& c : b) c.b[1].x() += 1e-9, c.b[2].x() += 1e-9;
  VelocityProfiler profiler(VehicleLimits{}, {static_cast<int>(state.range(0))});
  bool flip = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(profiler.travel_time(flip ? a : b, {0.0, 0.0}));
    flip = !flip;
  }
  set_counters(state, a.size(), static_cast<int>(state.range(0)));
}
BENCHMARK_CAPTURE(BM_TourTTE, paper22_2d, "paper22-2d.txt")->Arg(200);
BENCHMARK_CAPTURE(BM_TourTTE, paper22_3d, "paper22-3d.txt")->Arg(200);

void BM_OneCurveTTE(benchmark::State& state) {
  const auto curves = paper_tour("paper22-2d.txt");
  VelocityProfiler profiler(VehicleLimits{});
  const std::span<const CubicBezier> one(curves.data() + 4, 1), other(curves.data() + 5, 1);
  bool flip = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(profiler.travel_time(flip ? one : other, {0.0, 0.0}));
    flip = !flip;
  }
  set_counters(state, 1, 200);
}
BENCHMARK(BM_OneCurveTTE);

// The window local optimisation re-evaluates: three consecutive curves, free boundary speeds.
// The window SOM-Bezier's local optimisation re-evaluates: two consecutive curves, free boundary speeds, one of
// them changed before each evaluation (a tangent-length step) so that nothing is reused from the last call.
void window_tte(benchmark::State& state, const char* file) {
  const auto curves = paper_tour(file);
  const int samples = static_cast<int>(state.range(0));
  VelocityProfiler profiler(VehicleLimits{}, {samples});
  std::vector<CubicBezier> window(curves.begin() + 6, curves.begin() + 8);
  const BoundarySpeeds free{BoundarySpeeds::kFreeSpeed, BoundarySpeeds::kFreeSpeed};
  const Vec3 base = window[0].b[1];
  double step = 0.0;
  for (auto _ : state) {
    step = step > 0.5 ? 0.0 : step + 0.01;
    window[0].b[1] = base + Vec3(step, 0.0, 0.0);
    window[1].b[2] = window[1].b[2] + Vec3(0.0, 1e-9, 0.0);
    benchmark::DoNotOptimize(profiler.travel_time(window, free));
  }
  set_counters(state, 2, samples);
}
void BM_WindowTTE(benchmark::State& state) { window_tte(state, "paper22-2d.txt"); }
BENCHMARK(BM_WindowTTE)->Arg(200)->Arg(25);
void BM_WindowTTE3d(benchmark::State& state) { window_tte(state, "paper22-3d.txt"); }  // the same window climbing
BENCHMARK(BM_WindowTTE3d)->Arg(25);

void BM_ClosestPoint(benchmark::State& state) {
  const auto curves = paper_tour("paper22-2d.txt");
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 80.0);
  std::vector<Vec3> queries;
  for (int i = 0; i < 1024; ++i) queries.emplace_back(u(rng), u(rng) * 0.6, 5.0);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(closest_point(curves[k % curves.size()], queries[k % queries.size()]));
    ++k;
  }
}
BENCHMARK(BM_ClosestPoint);

}  // namespace
}  // namespace survplan

BENCHMARK_MAIN();
