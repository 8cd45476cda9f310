// libFuzzer target: the instance reader (text format and TSPLIB) on any bytes. Bad input must be an InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "survplan/system/error.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const survplan::Instance instance = survplan::parse_instance(text, "fuzz.txt");
    survplan::Problem problem{instance, 1.0, {}};
    problem.validate();
    for (std::size_t i = 0; i < instance.size(); ++i) (void)problem.into_neighbourhood(i, instance.depot());
  } catch (const survplan::InputError&) {
  }
  return 0;
}
