// The child-process helper against /bin/sh scripts whose output and exit are known: lines through
// the pipe, output files, exit codes, signals, and a bounded wait that gives up.
#include "child_process.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace strider::testing {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("strider_child_process_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(ChildProcess, PipeModeReadsLinesThenTheEndAndTheExitCode) {
  ChildProcess sh({"/bin/sh", "-c", "echo first; printf 'second\\nthird'; exit 3"});
  EXPECT_EQ(sh.read_line(10.0), "first");
  EXPECT_EQ(sh.read_line(10.0), "second");
  EXPECT_EQ(sh.read_line(10.0), std::nullopt);  // "third" has no newline, then the pipe ends
  EXPECT_EQ(sh.wait_exit(10.0), 3);
  EXPECT_FALSE(sh.running());
  EXPECT_THROW((void)sh.out(), std::logic_error);
}

TEST(ChildProcess, FileModeKeepsStdoutAndStderrApart) {
  const fs::path dir = temp_dir("files");
  ChildProcess sh({"/bin/sh", "-c", "echo to-out; echo to-err >&2"}, dir);
  EXPECT_EQ(sh.wait_exit(10.0), 0);
  EXPECT_EQ(sh.out(), "to-out\n");
  EXPECT_EQ(sh.err(), "to-err\n");
  EXPECT_EQ(read_text(dir / "stdout.txt"), "to-out\n");
  EXPECT_THROW((void)sh.read_line(0.1), std::logic_error);
  fs::remove_all(dir);
}

TEST(ChildProcess, ABoundedWaitGivesUpAndASignalEndsTheChild) {
  ChildProcess sleeper({"/bin/sh", "-c", "exec sleep 30"});
  EXPECT_EQ(sleeper.wait_exit(0.05), std::nullopt);
  EXPECT_TRUE(sleeper.running());
  EXPECT_TRUE(sleeper.signal(SIGTERM));
  EXPECT_EQ(sleeper.wait_exit(10.0), 128 + SIGTERM);
  EXPECT_FALSE(sleeper.signal(SIGTERM));  // nothing left to signal
}

TEST(ChildProcess, AReadLineTimesOutOnASilentChild) {
  ChildProcess sleeper({"/bin/sh", "-c", "exec sleep 30"});
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(sleeper.read_line(0.1), std::nullopt);
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(waited_s, 0.1);
  EXPECT_LT(waited_s, 5.0);
}  // the destructor kills the sleeper

TEST(ChildProcess, AProgramThatCannotStartThrows) {
  EXPECT_THROW(ChildProcess({"/nonexistent/strider-test-program"}), std::runtime_error);
  EXPECT_THROW(ChildProcess({"/nonexistent/strider-test-program"}, temp_dir("missing")), std::runtime_error);
  EXPECT_THROW(ChildProcess(std::vector<std::string>{}), std::invalid_argument);
  fs::remove_all(temp_dir("missing"));
}

}  // namespace
}  // namespace strider::testing
