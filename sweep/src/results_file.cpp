#include "survplan/sweep/results_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"

namespace survplan::sweep {

ResultFile read_results(const std::string& path) { return parse_results(read_text_file(path, "the results file"), path); }

ResultFile parse_results(const std::string& text, const std::string& path) {
  if (text.find('\0') != std::string::npos)
    throw InputError(fmt::format("{}: not a text file (it holds NUL bytes); expected a survplan results CSV", path));
  ResultFile file;
  // A UTF-8 byte-order mark and CR line ends (a file saved by a spreadsheet or an editor on Windows) are read as if
  // absent; rows appended by a resumed sweep end in LF, which reads the same.
  std::size_t pos = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0, line_number = 0;
  const std::vector<std::string>* columns = &result_columns();
  const auto header_of = [](const std::vector<std::string>& names) {
    std::string h;
    for (const auto& c : names) h += (h.empty() ? "" : ",") + c;
    return h;
  };
  while (pos < text.size()) {
    const auto end = text.find('\n', pos);
    if (end == std::string::npos) {
      file.partial_tail = true;
      break;
    }
    ++line_number;
    const std::size_t length = end > pos && text[end - 1] == '\r' ? end - pos - 1 : end - pos;
    const std::string line = text.substr(pos, length);
    pos = end + 1;
    if (line_number == 1) {
      for (const auto& schema : earlier_result_columns())
        if (line == header_of(schema)) columns = &schema, file.legacy = true;
      if (!file.legacy && line + '\n' != csv_header())
        throw InputError(fmt::format("{}:1: the header is not that of a survplan sweep (expected '{}')", path,
                                     csv_header().substr(0, csv_header().size() - 1)));
    } else if (!line.empty()) {
      const auto fields = split_csv_line(line);
      if (fields.size() != columns->size())
        throw InputError(fmt::format("{}:{}: {} fields, expected {}", path, line_number, fields.size(),
                                     columns->size()));
      Fields row;
      for (std::size_t i = 0; i < columns->size(); ++i) row.emplace((*columns)[i], fields[i]);
      file.records.push_back(record_from_fields(row, fmt::format("{}:{}", path, line_number)));
      file.lines.push_back(line_number);
    }
    file.complete_bytes = pos;
  }
  if (line_number == 0) {
    if (!file.partial_tail) throw InputError(fmt::format("{}: empty results file", path));
    if (text.size() > csv_header().size() || csv_header().compare(0, text.size(), text) != 0)
      throw InputError(fmt::format("{}: no header line; not a survplan results file", path));
  }
  return file;
}

std::vector<TrialRecord> read_all_results(const std::vector<std::string>& files, const std::string& command) {
  std::vector<TrialRecord> records;
  for (const auto& f : files) {
    ResultFile file = read_results(f);
    if (file.partial_tail)
      fmt::print(stderr, "survplan {}: {}: ignoring an incomplete last line (resume the sweep to redo it)\n", command, f);
    for (auto& r : file.records) records.push_back(std::move(r));
  }
  return records;
}

// The lock sits beside the file the path resolves to, so that two names of one file (a symbolic link and its
// target) share it: a sweep on link.csv -> two.csv and one on two.csv both ran (issue #24, finding 5).
namespace {
std::string lock_path(const std::string& results_path) {
  std::error_code error;
  const std::filesystem::path target = std::filesystem::weakly_canonical(results_path, error);
  return (error ? std::filesystem::path(results_path) : target).string() + ".lock";
}
}  // namespace

ResultsLock::ResultsLock(const std::string& results_path) : path_(lock_path(results_path)) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(fmt::format("{}: cannot create the lock file: {}", path_, std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    throw InputError(fmt::format("{}: another sweep (pid {}) is writing it; wait for it or choose another --out",
                                 results_path, n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "unknown"));
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The lock is held all the same; the pid is only for the message of a second sweep.
  }
  // A hard link is a second name no path resolves to the first, so each name would get its own lock: a file with
  // more than one name is refused (checked with the lock held, so a link made later is seen by the next sweep).
  struct stat info {};
  if (::stat(results_path.c_str(), &info) == 0 && info.st_nlink > 1) {
    ::unlink(path_.c_str());
    ::close(fd_);
    fd_ = -1;
    throw InputError(fmt::format("{}: the file has {} names (hard links), so that one lock cannot guard it; a sweep "
                                 "writes to a file of one name (remove the other names, or copy it)",
                                 results_path, info.st_nlink));
  }
}

ResultsLock::~ResultsLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

ResultsAppender::ResultsAppender(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(fmt::format("{}: cannot open for writing: {}", path, std::strerror(errno)));
}

ResultsAppender::~ResultsAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsAppender::append(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(fmt::format("{}: write failed: {}", path_, std::strerror(errno)));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace survplan::sweep
