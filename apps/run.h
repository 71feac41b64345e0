// `slidebeam run` and `slidebeam check` as callable functions (used by main and tests).
#pragma once
#include <atomic>
#include <string>

#include "scene/loader.h"

namespace slidebeam {

struct RunOptions {
  std::string scene;
  std::string outDir;  ///< default output/<stem>
  Overrides overrides;
  bool quiet = false;
  bool allLoadSteps = false;
};

/// Exit codes of the program.
enum ExitCode { kOk = 0, kOtherError = 1, kInputError = 2, kNumericalError = 3, kInterrupted = 130 };

/// Runs a scene; messages go to stderr, the summary to stdout. Returns an ExitCode.
int runScene(const RunOptions& opt, const std::atomic<bool>* stop);
/// Runs an already loaded scene (which callers may modify first, e.g. tests);
/// opt.scene only labels the run. Returns an ExitCode.
int runLoadedScene(Scene& scene, const RunOptions& opt, const std::atomic<bool>* stop);
/// Loads and validates a scene without solving. Returns an ExitCode.
int checkScene(const std::string& path, const Overrides& overrides);

}  // namespace slidebeam
