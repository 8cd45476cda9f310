#include "survplan/core/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "survplan/core/error.hpp"

namespace survplan {

void write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  const auto status = fs::status(target, ec);
  if (fs::is_directory(status)) throw InputError(fmt::format("{}: is a directory, not a file to write", path));
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    // A device or a pipe (/dev/stdout, /dev/null): written in place; renaming over it would replace it.
    std::ofstream out(path, std::ios::binary);
    if (!(out << text) || !out.flush()) throw InputError(fmt::format("{}: write failed", path));
    return;
  }
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string pattern = (folder / fmt::format(".{}.XXXXXX", target.filename().string())).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw InputError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    ::unlink(name.data());
    throw InputError(fmt::format("{}: {}: {}", path, what, reason));
  };
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write failed");
    done += static_cast<std::size_t>(n);
  }
  // Keep the permissions an existing file had; a new one gets the usual 0644 less the umask.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    ::fchmod(fd, st.st_mode & 07777);
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0644 & ~mask);
  }
  if (::fsync(fd) != 0) fail("flush failed");
  if (::close(fd) != 0) {
    ::unlink(name.data());
    throw InputError(fmt::format("{}: close failed: {}", path, std::strerror(errno)));
  }
  if (::rename(name.data(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(name.data());
    throw InputError(fmt::format("{}: cannot replace: {}", path, reason));
  }
}

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (fs::is_directory(status)) throw InputError(fmt::format("{}: is a directory; expected {}", path, what));
  // A device or a pipe could stream forever (/dev/zero): only regular files are read.
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw InputError(fmt::format("{}: not a regular file; expected {}", path, what));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open {}", path, what));
  const auto size = fs::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(fmt::format("{}: {} bytes, more than the {} bytes the program reads as {}", path, size, max_bytes, what));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: cannot read {}", path, what));
  return text.str();
}

}  // namespace survplan
