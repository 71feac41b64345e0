// Whole runs: the dynamic spaghetti (600 elements, static state, then 8000 steps), the
// axial rod with SBF and GEBT side by side, the cantilever under sudden gravity, and the
// step predictor's variants side by side. The reported time is the solver
// time (analysis loops without output); counters give per-step figures. The spaghetti run also checks that its tip at t
// = 4 s still equals the value computed before the performance work, to within the Newton tolerance.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <chrono>

#include "solvers/analysis.h"

#include "bench/bench_support.h"
#include "elements/sliding_beam2d.h"

namespace slidebeam::bench {
namespace {

// Tip of the dynamic spaghetti at t = 4 s before any optimization (commit "Paper models:
// axial rod SBF, sliding spaghetti static and dynamic, axially moving beam").
constexpr double kTipU1 = -3.02009558913, kTipU2 = -0.279534337586;

void report(benchmark::State& st, const RunCounters& c, double seconds) {
  st.SetIterationTime(seconds);
  st.counters["steps"] = static_cast<double>(c.steps);
  st.counters["newton_per_step"] = c.steps ? static_cast<double>(c.newtonIterations) / c.steps : 0;
  st.counters["jacobians"] = static_cast<double>(c.jacobianUpdates);
  st.counters["us_per_step"] = c.steps ? 1e6 * seconds / c.steps : 0;
}

void BM_SpaghettiDynamic(benchmark::State& st) {
  for (auto _ : st) {
    Scene sc = load("models/paper/sliding_spaghetti.xml");
    RunCounters c;
    std::string dir;
    const double t = run(sc, &c, &dir);
    report(st, c, t);
    const double u1 = lastValue(dir, "tip.u1"), u2 = lastValue(dir, "tip.u2");
    st.counters["tip_u1_change"] = std::abs(u1 - kTipU1);
    st.counters["tip_u2_change"] = std::abs(u2 - kTipU2);
    // Each step is converged to 1e-10 (weighted), so over 8000 steps the states of two
    // correct runs may drift apart by up to ~8000 · 1e-10 · |x| ≈ 1e-6.
    if (std::abs(u1 - kTipU1) > 1e-6 || std::abs(u2 - kTipU2) > 1e-6) {
      char msg[160];
      std::snprintf(msg, sizeof msg, "tip at t = 4 s moved: u1 %.12g (was %.12g), u2 %.12g (was %.12g)", u1, kTipU1, u2,
                    kTipU2);
      st.SkipWithError(msg);
    }
  }
}
BENCHMARK(BM_SpaghettiDynamic)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

void rod(benchmark::State& st, const char* model) {
  for (auto _ : st) {
    Scene sc = load(model, {{"n", std::to_string(st.range(0))}});
    RunCounters c;
    report(st, c, run(sc, &c));
  }
}
void BM_AxialRodGEBT(benchmark::State& st) { rod(st, "models/paper/axial_rod_gebt.xml"); }
void BM_AxialRodSBF(benchmark::State& st) { rod(st, "models/paper/axial_rod_sbf.xml"); }
BENCHMARK(BM_AxialRodGEBT)->Arg(8)->Arg(256)->Arg(4096)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_AxialRodSBF)->Arg(8)->Arg(256)->Arg(4096)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

// The 600-element cantilever under sudden gravity of issue 15 (8000 steps).
void BM_CantileverSuddenGravity(benchmark::State& st) {
  for (auto _ : st) {
    Scene sc = load("models/benchmarks/cantilever_sudden_gravity.xml");
    RunCounters c;
    report(st, c, run(sc, &c));
  }
}
BENCHMARK(BM_CantileverSuddenGravity)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace slidebeam::bench

namespace slidebeam::bench {
namespace {

// Time per dynamic step of the spaghetti against the element count: 40 steps after the
// static state; neither the static solve nor the consistent initial conditions (one
// saddle-point factorization) are timed, so this is the marginal cost of a step.
void BM_SpaghettiTimePerStep(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  for (auto _ : st) {
    Scene sc = load("models/paper/sliding_spaghetti.xml",
                    {{"n_in", std::to_string(n / 6)}, {"n_out", std::to_string(n - n / 6)}});
    State s = sc.model.system().makeState(sc.model.startTime());
    StaticSolver(sc.model.system(), StaticOptions{10}).solve(s);
    const auto& dyn = dynamic_cast<const DynamicAnalysis&>(*sc.model.analyses().at(1));
    TimeIntegrator ti(sc.model.system(), dyn.options());
    ti.initialize(s);
    const long it0 = ti.stats().newton.iterations, j0 = ti.stats().newton.jacobians;
    const auto t0 = std::chrono::steady_clock::now();
    ti.run(s, s.t + 40 * dyn.options().dt, nullptr);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    RunCounters c;
    c.steps = ti.stats().steps;
    c.newtonIterations = ti.stats().newton.iterations - it0;
    c.jacobianUpdates = ti.stats().newton.jacobians - j0;
    report(st, c, sec);
  }
  st.counters["elements"] = n;
}
BENCHMARK(BM_SpaghettiTimePerStep)
    ->Arg(1200)
    ->Arg(3000)
    ->Arg(12000)
    ->Arg(30000)
    ->Arg(102000)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// Cost of one topology event (docs/theory.md §T-14) on the static spaghetti of n
// elements: the re-referencing itself (transfer, renumbering, binding, the new pattern)
// and the integrator's restart (the projection of the positions onto the constraints
// (T-34a) when the second argument is 1, then consistent accelerations: one saddle-point
// factorization each), each timed; compare with `step_ms`, the cost of one step.
void BM_RereferencingEvent(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const bool project = st.range(1) != 0;
  double violation = 0;
  for (auto _ : st) {
    Scene sc = load("models/paper/sliding_spaghetti.xml",
                    {{"n_in", std::to_string(n / 2)}, {"n_out", std::to_string(n - n / 2)}});
    System& sys = sc.model.system();
    State s = sys.makeState(sc.model.startTime());
    StaticSolver(sys, StaticOptions{10}).solve(s);
    auto& beam = static_cast<SlidingBeam2D&>(*sys.find("beam"));
    SlidingBeam2D::Rereferencing r = beam.rereferencing();
    r.ratio = 1.01;  // n/2 + n/2 elements over 1 + 5 m (ratio 5): due now, to n/6 + 5n/6
    beam.setRereferencing(r);
    const auto& dyn = dynamic_cast<const DynamicAnalysis&>(*sc.model.analyses().at(1));
    TimeIntegrator warm(sys, dyn.options());
    warm.initialize(s);
    const auto t0 = std::chrono::steady_clock::now();
    warm.run(s, s.t + 10 * dyn.options().dt, nullptr);
    const double step = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 10;
    if (!sys.topologyDue(s.eval())) st.SkipWithError("no event due");
    const auto t1 = std::chrono::steady_clock::now();
    sys.adaptTopology(s);
    const auto t2 = std::chrono::steady_clock::now();
    IntegratorOptions o = dyn.options();
    o.projectOntoConstraints = project;
    TimeIntegrator ti(sys, o);
    ti.initialize(s);
    const auto t3 = std::chrono::steady_clock::now();
    violation = ti.lastProjection().violation;
    const double adapt = std::chrono::duration<double>(t2 - t1).count();
    const double restart = std::chrono::duration<double>(t3 - t2).count();
    st.SetIterationTime(adapt + restart);
    st.counters["adapt_ms"] = 1e3 * adapt;
    st.counters["restart_ms"] = 1e3 * restart;
    st.counters["step_ms"] = 1e3 * step;
    st.counters["event_in_steps"] = (adapt + restart) / step;
  }
  st.counters["elements"] = n;
  st.counters["projected_m"] = violation;
}
BENCHMARK(BM_RereferencingEvent)
    ->ArgsProduct({{600, 6000, 60000}, {0, 1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The predictor of (T-56) side by side: the pseudo-accelerations held (a_n, the
// predictor before session 20; predictorExtrapolations = 2) against all its
// extrapolations (4), on the smooth sliding beam, its GEBT twin, the pendulum (multipliers
// that ring) and the dynamic spaghetti.
void BM_Predictor(benchmark::State& st) {
  struct Case {
    const char* model;
    Overrides overrides;
    const char* name;
  };
  static const Case cases[] = {{"models/paper/axially_moving_beam.xml", {{"v0", "0"}}, "moving beam v0 = 0 (SBF)"},
                               {"models/benchmarks/axially_moving_beam_gebt.xml", {}, "moving beam (GEBT twin)"},
                               {"models/benchmarks/pendulum.xml", {}, "pendulum"},
                               {"models/paper/sliding_spaghetti.xml", {}, "dynamic spaghetti"}};
  const Case& c = cases[st.range(0)];
  const int extrapolations = static_cast<int>(st.range(1));
  for (auto _ : st) {
    Scene sc = load(c.model, c.overrides);
    for (auto& a : sc.model.analyses())
      if (auto* d = dynamic_cast<DynamicAnalysis*>(a.get())) d->options().predictorExtrapolations = extrapolations;
    RunCounters counters;
    report(st, counters, run(sc, &counters));
  }
  st.SetLabel(std::string(c.name) + (extrapolations == 2 ? ", a_n held" : ", extrapolated"));
}
BENCHMARK(BM_Predictor)
    ->ArgsProduct({{0, 1, 2, 3}, {2, 4}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace slidebeam::bench
