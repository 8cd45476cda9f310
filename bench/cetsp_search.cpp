// The close-enough TSP heuristic on one instance read in the plane (z = 0), one seed, one time limit: a CSV row
// with the final length, the gap to a published value, and when the search first came within 0.5 % and 0.1 % of it
// (issue #25). Run by bench/cetsp_search.sh; docs/bounds.md section 4 has the table.
//   survplan_bench_cetsp INSTANCE BEST_KNOWN SEED SECONDS [THRESHOLD [RUIN [STALL [BRIDGE]]]]
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "survplan/baselines/cetsp_search.hpp"
#include "survplan/system/error.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/instance_generator.hpp"

int main(int argc, char** argv) {
  using namespace survplan;
  if (argc < 5 || argc > 9) {
    std::fprintf(stderr, "usage: survplan_bench_cetsp INSTANCE BEST_KNOWN SEED SECONDS [THRESHOLD [RUIN [STALL [BRIDGE]]]]\n");
    return 2;
  }
  try {
    const Instance planar = with_random_altitudes(read_instance(argv[1]), 0.0, 0.0, 1);
    const double best_known = std::atof(argv[2]);
    CetspSearchOptions o;
    o.seed = std::strtoull(argv[3], nullptr, 10);
    o.deadline = Deadline::after(std::atof(argv[4]));
    o.iterations = 1'000'000'000;
    if (argc > 5) o.threshold = std::atof(argv[5]);
    if (argc > 6) o.ruin = std::atof(argv[6]);
    if (argc > 7) o.stall = std::atoll(argv[7]);
    if (argc > 8) o.bridge = std::atof(argv[8]);
    const CetspSearchResult r = cetsp_search(Problem{planar, 0.0, {}}, o);
    const auto first_within = [&](double share) {
      for (const auto& [t, length] : r.history)
        if (length <= best_known * (1.0 + share)) return t;
      return -1.0;
    };
    std::printf("%s,%s,%.6f,%.6f,%.4f,%.2f,%.2f,%.2f,%lld,%zu,%zu\n",
                std::filesystem::path(argv[1]).stem().string().c_str(), argv[3], r.polygon.length, best_known,
                100.0 * (r.polygon.length / best_known - 1.0), first_within(0.005), first_within(0.001),
                r.seconds_to_best, r.iterations, r.polygon.rows.size(), r.implied);
  } catch (const InputError& e) {
    std::fprintf(stderr, "survplan_bench_cetsp: %s\n", e.what());
    return 2;
  }
}
