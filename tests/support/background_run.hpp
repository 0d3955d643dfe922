#pragma once
// A command started in its own process group with its output (stdout and stderr) on a pipe,
// so that a test can wait for a line, signal the whole run (as cron's timeout or an operator
// would) and collect its exit status.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

namespace tideplan::test {

class BackgroundRun {
 public:
  explicit BackgroundRun(const std::vector<std::string>& argv) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork");
    if (pid_ == 0) {
      setpgid(0, 0);
      dup2(fds[1], 1);
      dup2(fds[1], 2);
      close(fds[0]);
      close(fds[1]);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
    setpgid(pid_, pid_);  // also here, so that the group exists before any signal
    close(fds[1]);
    fd_ = fds[0];
  }
  ~BackgroundRun() {
    if (pid_ > 0 && status_ == -2) {
      kill(-pid_, SIGKILL);
      wait_exit();
    }
    if (fd_ >= 0) close(fd_);
  }
  BackgroundRun(const BackgroundRun&) = delete;
  BackgroundRun& operator=(const BackgroundRun&) = delete;

  // Reads output until it contains `text`; false after `timeout_s` or at end of output.
  bool wait_for(const std::string& text, double timeout_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (output_.find(text) == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      if (left.count() <= 0 || !read_some(static_cast<int>(left.count()))) return false;
    }
    return true;
  }
  void signal_group(int sig) { kill(-pid_, sig); }
  pid_t pid() const { return pid_; }
  // Exit status, or 128 + signal when killed.
  int wait_exit() {
    if (status_ != -2) return status_;
    while (read_some(-1)) {
    }
    int st = 0;
    waitpid(pid_, &st, 0);
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return status_;
  }
  const std::string& output() const { return output_; }

 private:
  bool read_some(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return false;
    char buf[4096];
    const ssize_t got = read(fd_, buf, sizeof buf);
    if (got <= 0) return false;
    output_.append(buf, static_cast<std::size_t>(got));
    return true;
  }
  pid_t pid_ = -1;
  int fd_ = -1;
  int status_ = -2;
  std::string output_;
};

}  // namespace tideplan::test
