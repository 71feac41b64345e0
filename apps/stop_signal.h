// SIGINT and SIGTERM for the command line. While a run solves, a signal sets the stop
// flag: the analysis finishes its step, writes a valid output and ends with 130. A step
// can take minutes on a model of millions of elements (one factorization, one frame), so
// the signal also starts a grace period (10 s, or SLIDEBEAM_STOP_GRACE seconds rounded up
// to whole seconds): a run
// still going when it ends, or a second signal, ends the process inside the step, as
// during set-up (reading the scene, numbering and allocating a large model, where no step
// comes to check the flag): it removes the file being written, if any (a frame must not
// lie torn beside the listed ones), replaces run.json (when one was claimed) by a prepared
// "interrupted" status, prints why and exits with 130. Only async-signal-safe calls
// (open, write, rename, unlink, alarm, _exit) run in the handlers.
#pragma once
#include <atomic>
#include <string>

namespace slidebeam {

/// Installs the handlers for SIGINT, SIGTERM and SIGALRM; `flag` is set by a signal while
/// solving.
void installStopSignals(std::atomic<bool>* flag);
/// From now on a signal exits at once: it writes `statusJson` to `runJson` (none when
/// empty) via `runJson + ".tmp"` and a rename, prints `message` and exits with 130.
void exitOnSignalDuringSetup(const std::string& runJson, const std::string& statusJson, const std::string& message);
/// Set-up is over: a signal sets the flag, and the same exit as during set-up, with these
/// texts, follows when the grace period ends or a second signal comes.
void stopOnSignalWhileSolving(const std::string& runJson, const std::string& statusJson, const std::string& message);
/// The grace period between the first signal while solving and the exit inside a step [s].
double stopGraceSeconds();

}  // namespace slidebeam
