#pragma once
// Child processes from an argument vector, never through a shell: no text of a scenario, a
// path or $FORECAST is ever parsed as a command line (docs/operations.md, "Threat model").
#include <string>
#include <vector>

namespace tideplan {

// Runs argv[0] (an absolute path; no PATH search) with the remaining arguments as they are,
// sharing stdin/stdout/stderr, and waits for it. Returns its exit status, or 128 + the signal
// that ended it. Throws std::runtime_error when it cannot be started.
// The child starts with no signal blocked and default dispositions, whatever the stage
// blocks (pipeline/stage/stage_guard.hpp), so that SIGTERM ends it.
int run_program(const std::vector<std::string>& argv);

// A child started now and told to go on later: its stdin is a socket this process writes one
// line to (`tell`), so that a child with a slow start (Python importing matplotlib and GDAL,
// 0.4-0.6 s) can make it while the caller is still writing what the child reads. The child
// starts as in run_program. Not told, it is ended when the handle goes (SIGTERM, reaped): a
// caller that failed half-way leaves no child behind.
class StartedProgram {
 public:
  // Throws std::runtime_error when it cannot be started.
  explicit StartedProgram(const std::vector<std::string>& argv);
  ~StartedProgram();
  StartedProgram(const StartedProgram&) = delete;
  StartedProgram& operator=(const StartedProgram&) = delete;
  // Writes `line` and a newline to the child's stdin and closes it (a child that has already
  // ended is not an error here: wait() tells its status).
  void tell(const std::string& line);
  // Waits for the child; its exit status, or 128 + the signal that ended it.
  int wait();

 private:
  std::string program_;
  int pid_ = -1;
  int socket_ = -1;
};

// Ends the children run_program and StartedProgram are waiting for: SIGTERM, then SIGKILL to those still running
// after `grace_s`. For a stage ended by a signal or its time limit, so that no child (export's
// make_figures.py) keeps running after it.
void end_child_processes(double grace_s = 2);

// "/usr/bin/python3 script.py 'a b'" for log records: each argument that is not a plain word
// is shown in single quotes, control characters as \xNN (only shown, never run).
std::string shown_command(const std::vector<std::string>& argv);

}  // namespace tideplan
