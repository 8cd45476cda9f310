// The profile's loops for each instruction set, and the choice among them at run time.
#include <cstdlib>
#include <string>

#include "loops.hpp"

namespace survplan::profile {
namespace {

void loops_baseline(Loop loop, const LoopJob& job) { run_any_loop(loop, job); }
#if defined(__x86_64__)
[[gnu::target("avx2")]] void loops_avx2(Loop loop, const LoopJob& job) { run_any_loop(loop, job); }
[[gnu::target("avx512f")]] void loops_avx512(Loop loop, const LoopJob& job) { run_any_loop(loop, job); }
#endif

}  // namespace

// The widest instruction set this processor has, unless SURVPLAN_SIMD names a narrower one (for benchmarks).
const LoopEngine& loop_engine() {
  static const LoopEngine engine = [] {
    const char* forced = std::getenv("SURVPLAN_SIMD");
    const std::string want = forced ? forced : "";
#if defined(__x86_64__)
    if ((want.empty() || want == "avx512") && __builtin_cpu_supports("avx512f")) return LoopEngine{loops_avx512, "avx512"};
    if ((want.empty() || want == "avx512" || want == "avx2") && __builtin_cpu_supports("avx2"))
      return LoopEngine{loops_avx2, "avx2"};
#endif
    return LoopEngine{loops_baseline, "baseline"};
  }();
  return engine;
}

}  // namespace survplan::profile
