#pragma once
// Reading and writing whole files. Every file the program writes whole goes through write_file_atomically: a
// temporary file in the same folder, flushed to disk, then renamed over the target, so a kill at any moment leaves
// either the old file or the complete new one.
#include <cstddef>
#include <string>

namespace survplan {

/// Writes `text` to `path` atomically. Throws InputError naming the path when it cannot.
void write_file_atomically(const std::string& path, const std::string& text);

/// The largest input file the program reads (instances, solutions, experiments, results, trajectories).
inline constexpr std::size_t kMaxInputBytes = std::size_t{1} << 30;

/// The whole file; `what` names it in the message ("<path>: cannot open the instance file", "is a directory;
/// expected the instance file"). Files above max_bytes are refused before they are read.
std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes = kMaxInputBytes);

}  // namespace survplan
