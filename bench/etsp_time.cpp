// Time of the exact Euclidean TSP on random instances. Run: build/release/bench/survplan_bench_etsp [n] [instances]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "survplan/baselines/etsp.hpp"
#include "survplan/model/instance_generator.hpp"

int main(int argc, char** argv) {
  using namespace survplan;
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 100;
  const int count = argc > 2 ? std::atoi(argv[2]) : 5;
  std::printf("%6s %6s %12s %8s %6s %8s\n", "n", "seed", "length", "optimal", "cuts", "wall_s");
  for (int seed = 1; seed <= count; ++seed) {
    const Instance inst = random_instance(n, 170, 105, 5, 5, static_cast<std::uint64_t>(seed));
    std::vector<Vec3> p;
    for (const auto& l : inst.locations) p.push_back(l.position);
    const auto start = std::chrono::steady_clock::now();
    const TspTour t = solve_tsp(euclidean_distances(p));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%6zu %6d %12.4f %8s %6d %8.3f\n", n, seed, t.length, t.optimal ? "yes" : "no", t.cuts, wall);
  }
}
