#include "solvers/analysis.h"

#include <chrono>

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
  void add(const StaticStats& st) {
    c_.loadSteps += st.loadSteps;
    c_.newtonIterations += st.newton.iterations;
    c_.jacobianUpdates += st.newton.jacobians;
  }
  void add(const IntegratorStats& st) {
    c_.steps += st.steps;
    c_.halvings += st.halvings;
    c_.newtonIterations += st.newton.iterations;
    c_.jacobianUpdates += st.newton.jacobians;
  }
  const Solver& solver_;
  RunCounters& c_;
  Clock::time_point t0_;
};

}  // namespace

bool StaticAnalysis::run(System& sys, State& s, Output& out, RunControl& rc) {
  StaticSolver solver(sys, opt_);
  CounterRecord<StaticSolver> record(solver, rc.counters);
  return solver.solve(
      s,
      [&](const State& x, double factor) {
        const auto w = Clock::now();
        out.staticIncrement(x, factor >= 1.0 - 1e-12);
        record.outputSeconds += seconds(w);
        if (rc.progress) rc.progress(factor, x.t);
      },
      rc.stop);
}

bool DynamicAnalysis::run(System& sys, State& s, Output& out, RunControl& rc) {
  TimeIntegrator ti(sys, opt_);
  CounterRecord<TimeIntegrator> record(ti, rc.counters);
  ti.initialize(s);
  out.dynamicStart(s, tEnd_);
  const double tStart = s.t;
  return ti.run(
      s, tEnd_,
      [&](const State& x) {
        const auto w = Clock::now();
        out.step(x);
        record.outputSeconds += seconds(w);
        if (rc.progress) rc.progress((x.t - tStart) / (tEnd_ - tStart), x.t);
      },
      rc.stop);
}

}  // namespace slidebeam
