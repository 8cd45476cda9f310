// libFuzzer target: the experiment reader and the trial expansion. Instance paths resolve against the folder of
// the committed instances (SURVPLAN_INSTANCES), so that valid files can be found.
#include <cstddef>
#include <cstdint>
#include <string>

#include "survplan/system/error.hpp"
#include "survplan/sweep/experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const survplan::sweep::Experiment e = survplan::sweep::parse_experiment(text, "fuzz.json", SURVPLAN_INSTANCES);
    if (e.solvers.size() * e.instances.size() * e.delta.size() < 10000) (void)survplan::sweep::expand_trials(e);
  } catch (const survplan::InputError&) {
  }
  return 0;
}
