#include "survplan/system/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "survplan/system/error.hpp"

namespace survplan {

namespace {

// Writes `text` into the file at `path` as it is, truncating it: for what a rename would replace (a device, a pipe,
// the caller's redirected stdout).
void write_in_place(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!(out << text) || !out.flush()) throw InputError(fmt::format("{}: write failed", path));
}

// The standard stream (1 or 2) behind the file `st`, or -1.
int standard_stream(const struct stat& st) {
  for (const int fd : {1, 2}) {
    struct stat s {};
    if (::fstat(fd, &s) == 0 && s.st_dev == st.st_dev && s.st_ino == st.st_ino) return fd;
  }
  return -1;
}

// Writes `text` through the stream itself, after what it holds already: what the command prints next follows it.
void write_to_stream(int fd, const std::string& path, const std::string& text) {
  std::fflush(nullptr);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(fmt::format("{}: write failed: {}", path, std::strerror(errno)));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

// A path with a NUL byte names its prefix to the system: refused, not shortened (issue #35, from Python).
void refuse_nul(const std::string& path) {
  if (path.find('\0') != std::string::npos)
    throw InputError(fmt::format("'{}': a path with a NUL byte in it", path.substr(0, path.find('\0'))));
}

void write_file_atomically(const std::string& path, const std::string& text) {
  refuse_nul(path);
  namespace fs = std::filesystem;
  std::error_code ec;
  // The output policy (docs/reliability.md): a symbolic link is followed and the file it names is replaced, never the
  // link; a device, a pipe, anything under /dev or /proc, or the file behind the caller's own stdout or stderr
  // (`--out /dev/stdout > mission.txt`) is written in place: renaming over /dev/stdout replaced the machine's link.
  fs::path target(path);
  struct stat link {};
  if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
    const fs::path resolved = fs::weakly_canonical(target, ec);
    if (ec) throw InputError(fmt::format("{}: cannot follow the link: {}", path, ec.message()));
    target = resolved;
  }
  const std::string where = target.string();
  const auto status = fs::status(target, ec);
  struct stat existing {};
  if (::stat(target.c_str(), &existing) == 0)
    if (const int fd = standard_stream(existing); fd >= 0) return write_to_stream(fd, path, text);
  if (where.rfind("/dev/", 0) == 0 || where.rfind("/proc/", 0) == 0) return write_in_place(path, text);
  if (fs::is_directory(status)) throw InputError(fmt::format("{}: is a directory, not a file to write", path));
  if (fs::exists(status) && !fs::is_regular_file(status)) return write_in_place(path, text);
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
  if (::stat(target.c_str(), &st) == 0) {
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
  if (::rename(name.data(), target.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(name.data());
    throw InputError(fmt::format("{}: cannot replace: {}", path, reason));
  }
}

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  refuse_nul(path);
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
