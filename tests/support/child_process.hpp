#pragma once
// A program run as a child process by a test (the app binaries: strider-agent, strider-sim), with
// bounded waits: started with posix_spawn, killed (SIGKILL, by its pid) and reaped on destruction
// if it is still running. Its output goes either
//  - through a pipe that read_line() reads (stdout; stderr stays the test's, so it shows in the
//    test log): for a test that talks to the child while it runs, or
//  - into the files output_dir/stdout.txt and output_dir/stderr.txt, read with out() and err():
//    nothing blocks however much the child writes, and the text stays for the assertions.
// Header-only, so a test needs only strider::testing.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace strider::testing {

// The whole content of a text file (empty if it cannot be read).
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class ChildProcess {
 public:
  // argv[0] is the program's path. stdout through a pipe (read_line); throws if it cannot start.
  explicit ChildProcess(const std::vector<std::string>& argv) {
    require_program(argv);
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);  // dup2 drops O_CLOEXEC
    const int rc = spawn(argv, actions);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (rc != 0) {
      ::close(fds[0]);
      throw std::runtime_error("cannot start " + argv.at(0));
    }
    out_fd_ = fds[0];
  }

  // argv[0] is the program's path. stdout and stderr into output_dir (out, err); throws if it
  // cannot start.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& output_dir)
      : out_path_(output_dir / "stdout.txt"), err_path_(output_dir / "stderr.txt") {
    require_program(argv);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = spawn(argv, actions);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("cannot start " + argv.at(0));
  }

  ~ChildProcess() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
    if (out_fd_ >= 0) ::close(out_fd_);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Whether the child has not exited yet (reaps it once it has).
  bool running() {
    if (exit_status_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return false;
    }
    return true;
  }

  // The exit status within timeout_s: the exit code, or 128 + the signal that ended it; nothing
  // if it is still running then (it keeps running; the destructor kills it).
  std::optional<int> wait_exit(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (running()) {
      if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return exit_status_;
  }

  // Sends sig to the child if it is still running; whether it was sent.
  bool signal(int sig) { return running() && ::kill(pid_, sig) == 0; }

  // The next line of stdout within timeout_s (without the newline), or nothing (also at the end
  // of the output). Only with the pipe.
  std::optional<std::string> read_line(double timeout_s) {
    if (out_fd_ < 0) throw std::logic_error("read_line: this child's stdout goes to a file (use out())");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
        std::string line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        return line;
      }
      const double left_s = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left_s <= 0) return std::nullopt;
      pollfd p{out_fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left_s * 1000) + 1) <= 0) continue;
      char buf[512];
      const ssize_t n = ::read(out_fd_, buf, sizeof buf);
      if (n <= 0) return std::nullopt;
      buffer_.append(buf, static_cast<std::size_t>(n));
    }
  }

  // What the child has written to stdout / stderr so far. Only with the output files.
  std::string out() const { return read_text(output_file(out_path_)); }
  std::string err() const { return read_text(output_file(err_path_)); }

 private:
  static void require_program(const std::vector<std::string>& argv) {
    if (argv.empty()) throw std::invalid_argument("ChildProcess: no program");
  }

  int spawn(const std::vector<std::string>& argv, const posix_spawn_file_actions_t& actions) {
    std::vector<std::string> args = argv;
    std::vector<char*> pointers;
    for (std::string& a : args) pointers.push_back(a.data());
    pointers.push_back(nullptr);
    return posix_spawn(&pid_, args[0].c_str(), &actions, nullptr, pointers.data(), environ);
  }

  static const std::filesystem::path& output_file(const std::filesystem::path& p) {
    if (p.empty()) throw std::logic_error("out/err: this child's output goes to a pipe (use read_line())");
    return p;
  }

  pid_t pid_ = -1;
  int out_fd_ = -1;  // the pipe's read end (pipe mode)
  std::string buffer_;  // read from the pipe, not yet returned as a line
  std::filesystem::path out_path_;  // the output files (file mode)
  std::filesystem::path err_path_;
  std::optional<int> exit_status_;
};

}  // namespace strider::testing
