#include "pipeline/stage/stage_guard.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <thread>

#include "io/atomic_output.hpp"
#include "io/child_process.hpp"
#include "io/log.hpp"
#include "io/open_inputs.hpp"

namespace tideplan {
namespace {

sigset_t stops;
using Clock = std::chrono::steady_clock;
std::atomic<Clock::rep> deadline{std::numeric_limits<Clock::rep>::max()};
std::mutex text_mutex;
std::string limit_text;

std::atomic<bool> ending{false};

[[noreturn]] void end_stage(const std::string& why, int status) {
  ending = true;
  const std::string reading = input_being_read();
  Log::error(why + (reading.empty() ? "" : " while reading " + reading) +
             "; the stage is ended and its unfinished outputs removed");
  end_child_processes();
  remove_unfinished_outputs();
  _exit(status);  // not exit(): the main thread may be inside a library that never returns
}

void guard() {
  for (;;) {
    // Woken at least every 0.2 s to look at the clock: the limit may be set after the start.
    timespec wait{0, 200000000};
    siginfo_t info;
    const int sig = sigtimedwait(&stops, &info, &wait);
    if (sig > 0) end_stage(std::string("stopped by ") + (sig == SIGTERM ? "SIGTERM" : sig == SIGINT ? "SIGINT" : "SIGHUP"),
                           128 + sig);
    if (Clock::now().time_since_epoch().count() > deadline.load()) {
      std::string shown;
      {
        std::lock_guard<std::mutex> lock(text_mutex);
        shown = limit_text;
      }
      end_stage("run.stage_timeout (" + shown + ") reached", 1);
    }
  }
}

}  // namespace

void start_stage_guard() {
  sigemptyset(&stops);
  for (const int sig : {SIGTERM, SIGINT, SIGHUP}) sigaddset(&stops, sig);
  pthread_sigmask(SIG_BLOCK, &stops, nullptr);
  std::thread(guard).detach();
}

void wait_if_stage_ending() {
  while (ending) std::this_thread::sleep_for(std::chrono::seconds(1));
}

void set_stage_timeout(double seconds, const std::string& shown) {
  {
    std::lock_guard<std::mutex> lock(text_mutex);
    limit_text = shown;
  }
  const auto limit = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  deadline = (Clock::now() + limit).time_since_epoch().count();
}

}  // namespace tideplan
