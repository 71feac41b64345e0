// The C++ model-building API: a Model is what a scene describes (components, sensors,
// analyses, output settings), built in code. It reads like a scene:
//
//   Model m;
//   auto& beam = m.add<SlidingBeam2D>("beam", section, domains, std::nullopt, 0.0, 0.0, 0.0);
//   m.add<PrismaticGuide>("guide", beam, 0, FrameSpec::ground(1, 0, 0), PrismaticGuide::Options{});
//   m.addSensor<BeamSensor>("tip", beam, BeamSensor::Where::Xi, 6.0, {"u1", "u2"});
//   m.addDynamic(options, 4.0);
//   RunResult r = m.run();             // no files unless RunSettings::outDir is given
//   std::vector<double> u2 = r.sensors.column("tip.u2");
//
// Components whose constructor ends with a DofMap& get the model's numbering passed
// by add<>() (nobody passes a DofMap by hand). The XML scene layer builds a Model in
// exactly this way, so a model built here and the same scene give the same results.
#pragma once
#include <array>
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/errors.h"
#include "core/system.h"
#include "output/output.h"
#include "output/sensor.h"
#include "output/sensor_table.h"
#include "solvers/analysis.h"
#include "solvers/eigen_analysis.h"

namespace slidebeam {

/// How a run ended.
enum class RunStatus { Completed, Failed, Interrupted };
/// What made a failed run fail (the CLI's exit codes 2, 3 and 1).
enum class FailureKind { None, Input, Numerical, Other };

/// Receives the events of a run (the CLI draws progress bars and writes run.json).
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// The output is open and the initial state is set; nothing solved yet.
  virtual void started(const Output&, const State&) {}
  virtual void analysisStarted(const Analysis&) {}
  /// Fraction in [0, 1] of the current analysis, at time t [s].
  virtual void progress(double fraction, double t) {}
  virtual void analysisFinished(const Analysis&) {}
};

struct RunSettings {
  /// Output directory for sensors.csv and the ParaView series; it must exist. "" writes
  /// no files (sensors are still returned as arrays).
  std::string outDir;
  std::string stem = "model";               ///< name of the .pvd series
  bool allLoadSteps = false;                ///< a row and a frame for every static load increment
  const std::atomic<bool>* stop = nullptr;  ///< checked after every step (signals)
  bool keepTable = true;                    ///< return the sensor rows in RunResult::sensors (memory grows with rows)
  RunObserver* observer = nullptr;
};

struct RunResult {
  RunStatus status = RunStatus::Completed;
  FailureKind failure = FailureKind::None;
  std::string reason;      ///< why it failed or stopped ("" when completed)
  double time = 0;         ///< last time reached [s]
  double failureTime = 0;  ///< [s] where a numerical failure happened
  RunCounters counters;
  SensorTable sensors;  ///< every row written, as arrays
  long rows = 0;
  int frames = 0;
  std::string csvPath, pvdPath;
  bool ok() const { return status == RunStatus::Completed; }
  /// Throws the failure again as NumericalError or InputError (for callers that prefer
  /// exceptions); does nothing for a completed run.
  void throwIfFailed() const;
};

class Model {
 public:
  Model();
  Model(Model&&) = default;
  Model& operator=(Model&&) = default;

  System& system() { return *system_; }
  const System& system() const { return *system_; }

  /// Adds a component built from `args`, followed by the model's DofMap when T's
  /// constructor takes one. Returns it (valid for the model's lifetime).
  template <class T, class... Args>
  T& add(Args&&... args) {
    if constexpr (std::is_constructible_v<T, Args&&..., DofMap&>)
      return system_->add(std::make_unique<T>(std::forward<Args>(args)..., system_->dofs()));
    else
      return system_->add(std::make_unique<T>(std::forward<Args>(args)...));
  }
  /// Adds a component built elsewhere.
  Component& add(std::unique_ptr<Component> c) { return system_->add(std::move(c)); }
  /// Gravity g [m/s²] (global) on every component with mass added so far (each gives
  /// its own weight); the loads are named "<name>:<component>". Returns how many.
  int addGravity(std::array<double, 2> g, TimeFunctionPtr scale = nullptr, const std::string& name = "gravity");
  /// Component by name, or nullptr.
  Component* find(const std::string& name) const { return system_->find(name); }

  /// Adds a sensor (its name names the columns `<name>.<component>`); names are unique
  /// (InputError otherwise).
  template <class T, class... Args>
  T& addSensor(Args&&... args) {
    auto s = std::make_unique<T>(std::forward<Args>(args)...);
    T& ref = *s;
    addSensor(std::move(s));
    return ref;
  }
  void addSensor(std::unique_ptr<Sensor> s);
  const std::vector<std::unique_ptr<Sensor>>& sensors() const { return sensors_; }

  /// Analyses run in the order added; a static analysis must come before a dynamic one
  /// (InputError otherwise).
  StaticAnalysis& addStatic(StaticOptions o = {});
  /// Time integration to tEnd [s] > the end of the previous analysis (InputError).
  DynamicAnalysis& addDynamic(IntegratorOptions o, double tEnd);
  /// Modes about the state the previous analysis leaves (or the initial state when none
  /// precedes). Accelerations and multipliers are made consistent first unless a dynamic
  /// run precedes (EigenAnalysisOptions::consistent).
  EigenAnalysis& addEigen(EigenAnalysisOptions o = {});
  Analysis& addAnalysis(std::unique_ptr<Analysis> a);
  const std::vector<std::unique_ptr<Analysis>>& analyses() const { return analyses_; }
  /// True when sensors.csv gets the column `lambda` (the load factor) after `t`: the
  /// model has a static analysis.
  bool writesLoadFactor() const;
  /// Time at which the next analysis would start [s].
  double endTime() const;

  /// Sampling of the output (sensorEvery, vtkEvery, vtk); the directory and stem are set
  /// by run().
  OutputOptions& output() { return output_; }
  const OutputOptions& output() const { return output_; }
  double startTime() const { return t0_; }
  void setStartTime(double t0) { t0_ = t0; }

  /// Where component `name` was defined (e.g. "scene.xml:12: <fix> 'f'"), so that an
  /// error it raises while the model is built or started names that place.
  void setSource(const std::string& name, const std::string& where) { sources_[name] = where; }
  /// `e` with the source of the component that raised it in front, when one is known.
  InputError located(const InputError& e) const;

  /// The initial state at startTime(), with every component's checks of it; their input
  /// errors come back located(). Finalizes first if needed.
  State initialState();

  /// Numbers the coordinates and builds the matrix pattern (run() does it if needed).
  /// Throws InputError for an inconsistent model (located() when its source is known).
  void finalize();
  /// Runs every analysis from the initial state. Never throws for a failure of the run
  /// (bad initial state, Newton failure, I/O): the result says what happened, and the
  /// output written up to then stays valid. Throws PreconditionError without analyses.
  RunResult run(const RunSettings& settings = {});

 private:
  std::unique_ptr<System> system_;
  std::vector<std::unique_ptr<Sensor>> sensors_;
  std::vector<std::unique_ptr<Analysis>> analyses_;
  OutputOptions output_;
  double t0_ = 0;
  std::map<std::string, std::string> sources_;
};

}  // namespace slidebeam
