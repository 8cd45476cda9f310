// The slowdown check's yardstick (scripts/slowdown.sh): chains of square roots over an array, the kind of work the
// velocity profile's passes do, compiled by the script itself with fixed flags so that no build setting or code of
// survplan changes it. Prints its CPU time [s].
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

int main() {
  std::vector<double> v(1 << 16);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1.0 + static_cast<double>(i % 97) * 0.01;
  timespec start{}, end{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &start);
  double sum = 0.0;
  for (int rep = 0; rep < 500; ++rep) {
    double w = 0.0;
    const double scale = 1.0 + rep * 1e-6;
    for (const double x : v) {
      w = std::sqrt(0.5 * w + x * scale);
      sum += w;
    }
  }
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &end);
  const double seconds = static_cast<double>(end.tv_sec - start.tv_sec) + 1e-9 * static_cast<double>(end.tv_nsec - start.tv_nsec);
  std::printf("%.6f\n", seconds);
  return sum == 42.0 ? 1 : 0;  // uses the sum, so the loop stays
}
