// system/src/child_process.cpp: how the project starts children.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string>
#include <filesystem>
#include <fstream>

#include "survplan/system/child_process.hpp"

namespace survplan {
namespace {

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  return status;
}

TEST(ChildProcess, TheBodysValueIsTheExitCodeAndAThrowIsOne) {
  EXPECT_EQ(describe_exit(wait_for(spawn_child({}, [] { return 7; }))), "exited with status 7");
  EXPECT_EQ(describe_exit(wait_for(spawn_child({}, []() -> int { throw 1; }))), "exited with status 1");
  const std::string killed = describe_exit(wait_for(spawn_child({}, [] {
    ::raise(SIGKILL);
    return 0;
  })));
  EXPECT_EQ(killed.rfind("was killed by signal 9", 0), 0u) << killed;
}

TEST(ChildProcess, ItRunsInItsFolderWithItsStreamsAndLeadsItsGroup) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "survplan-test-child";
  fs::create_directories(dir);
  const fs::path out = dir / "out.txt";
  const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  ChildSetup setup;
  setup.own_group = true;
  setup.folder = dir.string();
  setup.stdout_fd = fd;
  const pid_t pid = spawn_child(setup, [] {
    const bool leader = ::getpgid(0) == ::getpid();
    const bool in_folder = std::filesystem::current_path().filename() == "survplan-test-child";
    std::printf("%d %d\n", leader ? 1 : 0, in_folder ? 1 : 0);
    std::fflush(stdout);
    return 0;
  });
  ::close(fd);
  EXPECT_EQ(describe_exit(wait_for(pid)), "exited with status 0");
  std::ifstream in(out);
  int leader = 0, in_folder = 0;
  in >> leader >> in_folder;
  EXPECT_EQ(leader, 1);
  EXPECT_EQ(in_folder, 1);
  setup.folder = (dir / "missing").string();
  EXPECT_EQ(describe_exit(wait_for(spawn_child(setup, [] { return 0; }))), "exited with status 127");
  fs::remove_all(dir);
}


// Issue #24, finding 4: a signal that ends the command line stops the registered guards at once, and is kept for
// the waiting loop to unwind; the guard kills what its program started, also in another session, and ends.
TEST(ChildProcess, ATerminationSignalStopsTheRegisteredGuardsAndIsKept) {
  install_termination_handlers();
  const std::string guard = guard_program();
  const std::string parent = std::to_string(::getpid());
  ChildSetup setup;
  setup.own_group = true;
  const pid_t pid = spawn_child(setup, [&] {
    ::execl(guard.c_str(), guard.c_str(), parent.c_str(), "-", "--", "sh", "-c", "setsid sleep 30.0917 & sleep 31.0917",
            static_cast<char*>(nullptr));
    return 127;
  });
  register_guard(pid);
  ::usleep(200'000);  // the shell has started both sleeps
  ::raise(SIGTERM);
  EXPECT_EQ(termination_signal(), SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_EQ(describe_exit(status), "exited with status " + std::to_string(128 + SIGTERM));
  unregister_guard(pid);
  // Durations no other program on the machine sleeps for (a `sleep 30` of anyone else's made this fail).
  EXPECT_NE(std::system("pgrep -f '^sleep 3[01]\\.0917$' > /dev/null"), 0) << "a sleep outlived its guard";
}

// The guard's exit is its program's: the same code, or death by the same signal.
TEST(ChildProcess, TheGuardEndsAsItsProgram) {
  const std::string guard = guard_program();
  const std::string parent = std::to_string(::getpid());
  auto run = [&](const char* script) {
    return describe_exit(wait_for(spawn_child({}, [&] {
      ::execl(guard.c_str(), guard.c_str(), parent.c_str(), "-", "--", "sh", "-c", script,
              static_cast<char*>(nullptr));
      return 127;
    })));
  };
  EXPECT_EQ(run("exit 5"), "exited with status 5");
  EXPECT_EQ(run("kill -SEGV $$").rfind("was killed by signal 11", 0), 0u);
  EXPECT_EQ(run("exec /nonexistent/program"), "exited with status 127");
}

TEST(ChildProcess, WithNoGuardATerminationSignalEndsTheProcess) {
  EXPECT_EXIT(
      {
        install_termination_handlers();
        ::raise(SIGINT);
      },
      testing::KilledBySignal(SIGINT), "");
}

}  // namespace
}  // namespace survplan
