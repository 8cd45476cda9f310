// libFuzzer target: the results CSV reader and the summary of what it read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "survplan/core/error.hpp"
#include "survplan/sweep/results_file.hpp"
#include "survplan/sweep/summary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const survplan::sweep::ResultFile file = survplan::sweep::parse_results(text, "fuzz.csv");
    (void)survplan::sweep::format_summary(survplan::sweep::summarise(file.records));
  } catch (const survplan::InputError&) {
  }
  return 0;
}
