// Shared set-up for the benchmarks: shipped models loaded with overrides.
#pragma once
#include <string>

#include "scene/loader.h"

namespace slidebeam::bench {

/// Loads models/<rel> with overrides (all tags registered).
Scene load(const std::string& rel, const Overrides& o = {});
/// Runs a loaded scene quietly into a temporary directory; returns the solver seconds
/// and fills the counters. Throws std::runtime_error unless it completes.
double run(Scene& scene, RunCounters* counters = nullptr, std::string* outDir = nullptr);
/// The last value of a sensors.csv column of a finished run.
double lastValue(const std::string& outDir, const std::string& column);

}  // namespace slidebeam::bench
