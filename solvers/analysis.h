// Analyses: what a model runs, in order (statics, dynamics, ...). An analysis advances
// a state of a System and reports accepted states to an Output; it knows neither the
// scene format nor the model's component types.
#pragma once
#include <atomic>
#include <functional>
#include <string>

#include "core/system.h"
#include "output/output.h"
#include "solvers/path_following.h"
#include "solvers/static_solver.h"
#include "solvers/time_integrator.h"

namespace slidebeam {

/// Counters a run reports in its summary and in run.json. They are recorded the same
/// way whether an analysis completes or fails.
struct RunCounters {
  long steps = 0, newtonIterations = 0, jacobianUpdates = 0, loadSteps = 0, halvings = 0;
  long borderUpdates = 0;        ///< kept matrices whose border alone was renewed (T-65)
  long residualEvaluations = 0;  ///< of the Newton iterations (the border's columns included)
  /// With NewtonOptions::auditAcceptance (SLIDEBEAM_AUDIT_NEWTON=1): accepted iterates
  /// audited, those more than one tolerance from their step's solution, the largest
  /// distance [tolerances of (T-35)].
  long auditedAccepts = 0, auditBeyondTolerance = 0;
  double auditMaxDistance = 0;
  long topologyEvents = 0;               ///< re-referencings, domain deaths and births (docs/theory.md §T-14)
  double transferEnergy = 0;             ///< [J] their total change of kinetic + strain energy
  std::vector<std::string> topologyLog;  ///< one line per change, "t = ...: ..." (at most 1000)
  /// Largest constraint violation removed from the positions at a start or a restart
  /// (T-34a), in the constraint rows' unit (a length for position rows); logged in topologyLog.
  double projectedViolation = 0;
  /// The same for the velocities (T-34b) [the rows' unit per second].
  double projectedRateViolation = 0;
  double solverSeconds = 0;               ///< [s] wall time in the solvers, output excluded
  std::vector<PathEvent> criticalPoints;  ///< limit and bifurcation points met by path following
  std::string pathStop;                   ///< what ended a path-following analysis
};

/// What a running analysis reads and reports: the stop flag (set by a signal handler),
/// a progress callback (fraction of the analysis in [0, 1], time [s]) and the counters.
struct RunControl {
  const std::atomic<bool>* stop = nullptr;
  std::function<void(double fraction, double t)> progress;
  RunCounters counters;
};

class Analysis {
 public:
  virtual ~Analysis() = default;
  /// "static", "dynamic", ... (progress bars, messages).
  virtual std::string name() const = 0;
  /// Runs from state s. Returns false when stopped by the user (RunControl::stop).
  /// Throws NumericalError on failure; the counters are recorded in rc either way.
  virtual bool run(System& sys, State& s, Output& out, RunControl& rc) = 0;
  /// Time at which this analysis ends when it starts at tStart [s].
  virtual double endTime(double tStart) const = 0;
};

/// Static equilibrium with load increments (StaticSolver).
class StaticAnalysis final : public Analysis {
 public:
  explicit StaticAnalysis(StaticOptions opt = {}) : opt_(opt) {}
  std::string name() const override { return "static"; }
  bool run(System& sys, State& s, Output& out, RunControl& rc) override;
  double endTime(double tStart) const override { return tStart; }
  const StaticOptions& options() const { return opt_; }

 private:
  StaticOptions opt_;
};

/// Static path following (PathFollower): displacement control or arc length. Its name
/// is "static" (it is statics: the ordering rules and the lambda column apply); every
/// converged increment is a row and a frame.
class PathFollowingAnalysis final : public Analysis {
 public:
  explicit PathFollowingAnalysis(PathOptions opt) : opt_(std::move(opt)) {}
  std::string name() const override { return "static"; }
  bool run(System& sys, State& s, Output& out, RunControl& rc) override;
  double endTime(double tStart) const override { return tStart; }
  const PathOptions& options() const { return opt_; }

 private:
  PathOptions opt_;
};

/// Time integration to tEnd [s] (TimeIntegrator).
class DynamicAnalysis final : public Analysis {
 public:
  DynamicAnalysis(IntegratorOptions opt, double tEnd) : opt_(opt), tEnd_(tEnd) {}
  std::string name() const override { return "dynamic"; }
  bool run(System& sys, State& s, Output& out, RunControl& rc) override;
  double endTime(double) const override { return tEnd_; }
  const IntegratorOptions& options() const { return opt_; }
  IntegratorOptions& options() { return opt_; }

 private:
  // Performs a topology event at s and logs it.
  static void topologyEvent(System& sys, State& s, RunCounters& c);
  /// Logs what a (re)start's projections onto the constraints (T-34a), (T-34b) moved.
  static void logProjection(const ConstraintProjection& positions, const ConstraintProjection& velocities, double t,
                            RunCounters& c);
  IntegratorOptions opt_;
  double tEnd_;
};

}  // namespace slidebeam
