#include "io/child_process.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>

extern char** environ;

namespace tideplan {
namespace {

std::mutex mutex;
std::vector<pid_t> running;

void forget(pid_t pid) {
  std::lock_guard<std::mutex> lock(mutex);
  running.erase(std::remove(running.begin(), running.end(), pid), running.end());
}

// Spawns argv (listed in `running`), its stdin `stdin_fd` when >= 0 (and `close_fd` closed in
// the child when >= 0); throws when it cannot.
pid_t spawn(const std::vector<std::string>& argv, int stdin_fd = -1, int close_fd = -1) {
  if (argv.empty() || argv[0].empty() || argv[0][0] != '/')
    throw std::runtime_error("run_program: expected an absolute program path");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  if (stdin_fd >= 0) posix_spawn_file_actions_adddup2(&files, stdin_fd, 0);
  if (close_fd >= 0) posix_spawn_file_actions_addclose(&files, close_fd);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, stops;
  sigemptyset(&none);
  sigemptyset(&stops);
  for (const int sig : {SIGTERM, SIGINT, SIGHUP, SIGPIPE}) sigaddset(&stops, sig);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &stops);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = 0;
  int err = 0;
  {
    std::lock_guard<std::mutex> lock(mutex);  // listed before a signal can ask for it
    err = posix_spawn(&pid, args[0], &files, &attr, args.data(), environ);
    if (err == 0) running.push_back(pid);
  }
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&files);
  if (err != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  return pid;
}

int wait_for(pid_t pid, const std::string& program) {
  int st = 0;
  while (waitpid(pid, &st, 0) < 0)
    if (errno != EINTR) {
      forget(pid);
      throw std::runtime_error("waiting for " + program + ": " + std::strerror(errno));
    }
  forget(pid);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

}  // namespace

void end_child_processes(double grace_s) {
  std::vector<pid_t> pids;
  {
    std::lock_guard<std::mutex> lock(mutex);
    pids = running;
  }
  for (const pid_t p : pids) kill(p, SIGTERM);
  for (double waited = 0; waited < grace_s && !pids.empty(); waited += 0.05) {
    usleep(50000);
    pids.erase(std::remove_if(pids.begin(), pids.end(),
                              [](pid_t p) {  // reaped here, or by run_program's own wait
                                const pid_t r = waitpid(p, nullptr, WNOHANG);
                                return r == p || (r < 0 && errno == ECHILD);
                              }),
               pids.end());
  }
  for (const pid_t p : pids) kill(p, SIGKILL);
}

int run_program(const std::vector<std::string>& argv) { return wait_for(spawn(argv), argv[0]); }

StartedProgram::StartedProgram(const std::vector<std::string>& argv) : program_(argv.empty() ? "" : argv[0]) {
  // A socket, not a pipe: send() with MSG_NOSIGNAL cannot raise SIGPIPE when the child has
  // ended early (the stage guard's signal handling stays as it is).
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw std::runtime_error("cannot start " + program_ + ": socketpair: " + std::strerror(errno));
  try {
    pid_ = spawn(argv, fds[1], fds[0]);
  } catch (...) {
    close(fds[0]);
    close(fds[1]);
    throw;
  }
  close(fds[1]);
  socket_ = fds[0];
}

StartedProgram::~StartedProgram() {
  if (socket_ >= 0) close(socket_);
  if (pid_ < 0) return;
  kill(pid_, SIGTERM);
  try {
    wait_for(pid_, program_);
  } catch (...) {  // a destructor does not throw; the child was reaped elsewhere
  }
}

void StartedProgram::tell(const std::string& line) {
  if (socket_ < 0) return;
  const std::string text = line + "\n";
  std::size_t sent = 0;
  while (sent < text.size()) {
    const ssize_t n = send(socket_, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child has gone: wait() tells how
    sent += static_cast<std::size_t>(n);
  }
  close(socket_);
  socket_ = -1;
}

int StartedProgram::wait() {
  if (socket_ >= 0) close(socket_), socket_ = -1;
  const pid_t pid = pid_;
  pid_ = -1;
  return wait_for(pid, program_);
}

std::string shown_command(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) {
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789-_./=+:,@%") == std::string::npos;
    if (!out.empty()) out += ' ';
    if (plain) {
      out += a;
      continue;
    }
    out += '\'';
    for (const char c : a) {
      if (c == '\'') {
        out += "'\\''";
      } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {  // a log record stays one line
        char hex[8];
        std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(c));
        out += hex;
      } else {
        out += c;
      }
    }
    out += '\'';
  }
  return out;
}

}  // namespace tideplan
