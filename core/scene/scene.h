// A loaded scene: the model, its sensors, the analyses to run and the output settings.
#pragma once
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/expression.h"
#include "core/output.h"
#include "core/sensor.h"
#include "core/system.h"

namespace slidebeam {

struct Scene;

/// Counters a run reports in its summary.
struct RunCounters {
  long steps = 0, newtonIterations = 0, jacobianUpdates = 0, loadSteps = 0, halvings = 0;
  double solverSeconds = 0;
};

/// Progress of a run, for progress bars: fraction in [0, 1] of the current analysis.
struct RunControl {
  const std::atomic<bool>* stop = nullptr;
  std::function<void(double fraction, double t)> progress;
  RunCounters counters;
};

/// One analysis step of a scene (static or dynamic), run in document order.
class Analysis {
 public:
  virtual ~Analysis() = default;
  virtual std::string kind() const = 0;
  /// Runs from state s. Returns false when stopped by the user (RunControl::stop).
  /// Throws NumericalError on failure.
  virtual bool run(Scene& scene, State& s, Output& out, RunControl& rc) = 0;
  /// Time at which this analysis ends [s].
  virtual double endTime(double tStart) const = 0;
};

struct Scene {
  std::string file;  ///< path of the scene file
  std::string name;  ///< <scene name=...>
  std::string stem;  ///< file name without directory and extension
  ParameterSet params;
  std::unique_ptr<System> system = std::make_unique<System>();
  std::vector<std::unique_ptr<Sensor>> sensors;
  std::vector<std::unique_ptr<Analysis>> analyses;
  OutputOptions output;
  double t0 = 0;  ///< start time [s]
};

}  // namespace slidebeam
