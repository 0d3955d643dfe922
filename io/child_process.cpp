#include "io/child_process.hpp"

#include <signal.h>
#include <spawn.h>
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

int run_program(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0].empty() || argv[0][0] != '/')
    throw std::runtime_error("run_program: expected an absolute program path");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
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
    err = posix_spawn(&pid, args[0], nullptr, &attr, args.data(), environ);
    if (err == 0) running.push_back(pid);
  }
  posix_spawnattr_destroy(&attr);
  if (err != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  int st = 0;
  while (waitpid(pid, &st, 0) < 0)
    if (errno != EINTR) {
      forget(pid);
      throw std::runtime_error("waiting for " + argv[0] + ": " + std::strerror(errno));
    }
  forget(pid);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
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
