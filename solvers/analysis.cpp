#include "solvers/analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace slidebeam {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

// Adds an analysis' solver time and counters to the run's when it ends, normally or by
// an exception, so that a failed analysis reports what it did like a completed one.
template <class Solver>
class CounterRecord {
 public:
  CounterRecord(const Solver& solver, RunCounters& c) : solver_(solver), c_(c), t0_(Clock::now()) {}
  ~CounterRecord() {
    c_.solverSeconds += seconds(t0_) - outputSeconds;
    add(solver_.stats());
  }
  CounterRecord(const CounterRecord&) = delete;
  CounterRecord& operator=(const CounterRecord&) = delete;
  double outputSeconds = 0;

 private:
  void addNewton(const NewtonStats& st) {
    c_.newtonIterations += st.iterations;
    c_.jacobianUpdates += st.jacobians;
    c_.borderUpdates += st.borderUpdates;
    c_.residualEvaluations += st.residuals;
    c_.auditedAccepts += st.audited;
    c_.auditBeyondTolerance += st.auditBeyond;
    c_.auditMaxDistance = std::max(c_.auditMaxDistance, st.auditMax);
  }
  void add(const StaticStats& st) {
    c_.loadSteps += st.loadSteps;
    addNewton(st.newton);
  }
  void add(const PathStats& st) {
    c_.loadSteps += st.increments;
    c_.newtonIterations += st.iterations;
    c_.jacobianUpdates += st.jacobians;
    c_.halvings += st.bisections;
    c_.criticalPoints.insert(c_.criticalPoints.end(), st.events.begin(), st.events.end());
    c_.pathStop = st.stopReason;
  }
  void add(const IntegratorStats& st) {
    c_.steps += st.steps;
    c_.halvings += st.halvings;
    addNewton(st.newton);
  }
  const Solver& solver_;
  RunCounters& c_;
  Clock::time_point t0_;
};

}  // namespace

bool StaticAnalysis::run(System& sys, State& s, Output& out, RunControl& rc) {
  StaticSolver solver(sys, opt_);
  CounterRecord<StaticSolver> record(solver, rc.counters);
  bool wroteLast = false;
  try {
    const bool complete = solver.solve(
        s,
        [&](const State& x, double factor) {
          const auto w = Clock::now();
          wroteLast = factor >= 1.0 - 1e-12 || out.options().allLoadSteps;
          out.staticIncrement(x, factor >= 1.0 - 1e-12);
          record.outputSeconds += seconds(w);
          if (rc.progress) rc.progress(factor, x.t);
        },
        rc.stop);
    // Interrupted: the last converged increment is the row and frame it ends with.
    if (!complete && !wroteLast) out.staticIncrement(s, true);
    return complete;
  } catch (const NumericalError&) {
    // A failed statics keeps what it reached: the last converged increment (s holds it)
    // is a row and a frame, so the output shows where it stopped.
    if (!wroteLast && solver.stats().loadSteps > 0) out.staticIncrement(s, true);
    throw;
  }
}

bool PathFollowingAnalysis::run(System& sys, State& s, Output& out, RunControl& rc) {
  PathFollower pf(sys, opt_);
  CounterRecord<PathFollower> record(pf, rc.counters);
  // The path starts unloaded, at rest; the scene's initial rates are kept for a
  // following dynamic run, as in statics.
  const double l0 = s.loadFactor = 0.0;
  const Eigen::VectorXd rates = s.zd;
  sys.applyDriven(s);
  s.zd.setZero();
  s.zdd.setZero();
  out.pathIncrement(s, 0);
  struct RestoreRates {
    State& s;
    const Eigen::VectorXd& r;
    ~RestoreRates() { s.zd = r; }
  } restore{s, rates};
  auto fraction = [&](const State& x) {
    double f = static_cast<double>(pf.stats().increments) / opt_.maxIncrements;
    if (std::isfinite(opt_.lambdaMax) && opt_.lambdaMax > l0)
      f = std::max(f, (x.loadFactor - l0) / (opt_.lambdaMax - l0));
    if (std::isfinite(opt_.maxPathLength)) f = std::max(f, pf.stats().pathLength / opt_.maxPathLength);
    return std::clamp(f, 0.0, 1.0);
  };
  return pf.run(
      s,
      [&](const State& x) {
        const auto w = Clock::now();
        out.pathIncrement(x, pf.stats().increments);
        record.outputSeconds += seconds(w);
        if (rc.progress) rc.progress(fraction(x), x.t);
      },
      rc.stop);
}

bool DynamicAnalysis::run(System& sys, State& s, Output& out, RunControl& rc) {
  const double tStart = s.t;
  auto accepted = [&](const State& x, CounterRecord<TimeIntegrator>& record) {
    const auto w = Clock::now();
    out.step(x);
    record.outputSeconds += seconds(w);
    if (rc.progress) rc.progress((x.t - tStart) / (tEnd_ - tStart), x.t);
  };
  bool paused = false;
  auto pause = [&](const State& x) { return paused = sys.topologyDue(x.eval()); };
  // A topology event (docs/theory.md §T-14) ends one integrator's run: the system is
  // re-laid out, the state carried over, and a fresh integrator restarts from it with
  // consistent accelerations and multipliers (§T-8.3), as at the start of a run.
  bool due = pause(s);
  auto energy = [&] {
    const ElementEnergy e = sys.energy(s.eval());
    return e.kinetic + e.strain;
  };
  for (bool first = true;; first = false) {
    const double before = due ? energy() : 0.0;
    if (due) topologyEvent(sys, s, rc.counters);
    TimeIntegrator ti(sys, opt_);
    // The states inside halved steps are terms of the energy account's work sums (T-37).
    ti.setSubstepObserver([&](const State& x) { out.substep(x); });
    CounterRecord<TimeIntegrator> record(ti, rc.counters);
    ti.initialize(s);
    logProjection(ti.lastProjection(), ti.lastVelocityProjection(), s.t, rc.counters);
    // The event's energy change includes the rates the restart makes consistent, and the
    // energy account restarts from that state (its work increments use the residual,
    // which holds the multipliers and accelerations).
    if (due) {
      const double dE = energy() - before;
      rc.counters.transferEnergy += dE;
      char line[96];
      std::snprintf(line, sizeof line, "t = %.9g s: energy change of the event %.9g J", s.t, dE);
      if (rc.counters.topologyLog.size() < 1000) rc.counters.topologyLog.push_back(line);
      out.topologyEvent(s, dE);
    }
    if (first) out.dynamicStart(s, tEnd_, opt_.undampedAtInfinity());
    paused = false;
    if (!ti.run(
            s, tEnd_, [&](const State& x) { accepted(x, record); }, rc.stop, pause))
      return false;
    if (!paused) return true;  // tEnd reached
    due = true;
  }
}

void DynamicAnalysis::logProjection(const ConstraintProjection& positions, const ConstraintProjection& velocities,
                                    double t, RunCounters& c) {
  c.projectedViolation = std::max(c.projectedViolation, positions.violation);
  c.projectedRateViolation = std::max(c.projectedRateViolation, velocities.violation);
  const auto log = [&](const ConstraintProjection& p, const char* what, const char* eq) {
    if (p.violation == 0.0) return;
    char line[320];
    std::snprintf(line, sizeof line,
                  "t = %.9g s: %s moved onto the constraints by at most %.3g (violated by %.3g at %s; "
                  "docs/theory.md %s)",
                  t, what, p.correction, p.violation, p.where.c_str(), eq);
    if (c.topologyLog.size() < 1000) c.topologyLog.push_back(line);
  };
  log(positions, "positions", "(T-34a)");
  log(velocities, "velocities", "(T-34b)");
}

void DynamicAnalysis::topologyEvent(System& sys, State& s, RunCounters& c) {
  const std::vector<std::string> log = sys.adaptTopology(s);
  ++c.topologyEvents;
  char t[64];
  std::snprintf(t, sizeof t, "t = %.9g s: ", s.t);
  for (const std::string& line : log)
    if (c.topologyLog.size() < 1000) c.topologyLog.push_back(t + line);
}

}  // namespace slidebeam
