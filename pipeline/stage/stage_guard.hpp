#pragma once
// A stage's signals and time limit (docs/operations.md, "Time limits and signals").
// SIGTERM, SIGINT and SIGHUP are blocked in every thread and taken by one guard thread, which
// also ends the stage once run.stage_timeout has passed: a corrupted HDF5 file can hang the
// library inside a call that no signal handler may safely leave. Either way the stage says so
// in one log line naming the input it was reading, ends its child processes (export's
// make_figures.py), removes its unfinished .tmp-PID-* outputs and exits: with 128 + the
// signal, or with 1 after the time limit.
#include <string>

namespace tideplan {

// First thing in run_stage: the mask is inherited only by threads created after it.
void start_stage_guard();
// From the scenario; `shown` is the value as written ("1h"), for the message.
void set_stage_timeout(double seconds, const std::string& shown);

// Never returns once the guard is ending the stage: the main thread calls it before it
// reports or exits, so that a child the guard ended is not reported as a failure of its own
// and the stage's status is the guard's.
void wait_if_stage_ending();

}  // namespace tideplan
