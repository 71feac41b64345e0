// SIGINT and SIGTERM for the command line. While a run solves, a signal only sets the
// stop flag: the analysis finishes its step, writes a valid output and ends with 130.
// During set-up (reading the scene, numbering and allocating a large model), where no
// step comes to check the flag, a signal ends the process at once with 130, and replaces
// run.json (when one was claimed) by a prepared "interrupted" status: only
// async-signal-safe calls (open, write, rename, _exit) run in the handler.
#pragma once
#include <atomic>
#include <string>

namespace slidebeam {

/// Installs the handlers for SIGINT and SIGTERM; `flag` is set by a signal while solving.
void installStopSignals(std::atomic<bool>* flag);
/// From now on a signal exits at once: it writes `statusJson` to `runJson` (none when
/// empty) via `runJson + ".tmp"` and a rename, prints `message` and exits with 130.
void exitOnSignalDuringSetup(const std::string& runJson, const std::string& statusJson, const std::string& message);
/// Set-up is over: a signal sets the flag again.
void stopOnSignalWhileSolving();

}  // namespace slidebeam
