#include <fmt/format.h>

#include <filesystem>

#include "commands.hpp"
#include "survplan/system/error.hpp"

namespace survplan::app {
namespace {

// Two names of one file: equivalent() when both exist, else the same absolute normal form.
bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::absolute(a, ec).lexically_normal() == fs::absolute(b, ec).lexically_normal();
}

}  // namespace

void refuse_same_paths(const std::vector<std::pair<std::string, std::string>>& inputs,
                       const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [flag, path] = outputs[i];
    if (path.empty()) continue;
    for (const auto& [input, in_path] : inputs)
      if (!in_path.empty() && same_file(path, in_path))
        throw InputError(fmt::format("{} {}: that is the {} it reads; choose another file", flag, path, input));
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].second.empty() && same_file(path, outputs[j].second))
        throw InputError(fmt::format("{} and {} name the same file {}; choose two files", outputs[j].first, flag, path));
  }
}

std::string solution_instance(const std::string& given, const std::string& solution_file, const std::string& written) {
  if (!given.empty()) return given;
  if (written.empty()) throw InputError(fmt::format("{}: names no instance; give --instance", solution_file));
  namespace fs = std::filesystem;
  std::error_code ec;
  return fs::exists(written, ec) ? written : (fs::path(solution_file).parent_path() / written).string();
}

}  // namespace survplan::app
