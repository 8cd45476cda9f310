// libFuzzer target: the results CSV reader and the summary of what it read; the bounds file's reader and the
// summary's gap to what it read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "survplan/system/error.hpp"
#include "survplan/sweep/bounds_file.hpp"
#include "survplan/sweep/results_file.hpp"
#include "survplan/sweep/summary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  namespace sw = survplan::sweep;
  std::vector<sw::SettingSummary> settings;
  try {
    const sw::ResultFile file = sw::parse_results(text, "fuzz.csv");
    settings = sw::summarise(file.records);
    (void)sw::format_summary(settings);
  } catch (const survplan::InputError&) {
  }
  try {
    const auto bounds = sw::parse_bounds(text, "fuzz-bounds.csv");
    sw::attach_bounds(settings, bounds);
    (void)sw::format_summary(settings);
  } catch (const survplan::InputError&) {
  }
  return 0;
}
