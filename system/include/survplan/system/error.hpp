#pragma once
// The one exception type for bad input: files, flags and parameters. Its message names what is wrong and where.
#include <stdexcept>
#include <string>

namespace survplan {

class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace survplan
