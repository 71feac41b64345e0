// The eigen analysis at scale: 20 modes (linearization, shift-invert factorization and
// Arnoldi iteration) as a function of the element count, for the undamped path (a
// clamped BeamGE2D cantilever), the first-order path of a gyroscopic problem (the
// travelling beam, SlidingBeam2D, v = 1) and the SBF spaghetti about its initial state
// (guide constraints and a free boundary).
#include <benchmark/benchmark.h>

#include <chrono>

#include "bench/bench_support.h"
#include "solvers/eigen_solver.h"
#include "solvers/linearization.h"

namespace slidebeam::bench {
namespace {

void modes(benchmark::State& st, const char* model, Overrides o) {
  Scene sc = load(model, o);
  sc.model.finalize();
  State s = sc.model.system().makeState(0.0);
  EigenOptions eo;
  eo.modes = 20;
  eo.shift = -0.01;
  EigenResult r;
  double lin = 0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    const Linearization l = linearize(sc.model.system(), s);
    lin += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r = solveModes(l, eo);
    benchmark::DoNotOptimize(r.modes.data());
  }
  st.counters["unknowns"] = sc.model.system().nUnknowns();
  st.counters["modes"] = static_cast<double>(r.modes.size());
  st.counters["operations"] = r.operations;
  st.counters["restarts"] = r.restarts;
  st.counters["linearize_ms"] = 1e3 * lin / static_cast<double>(st.iterations());
  st.counters["factor_ms"] = 1e3 * r.factorSeconds;
  st.counters["vectors_ms"] = 1e3 * r.vectorSeconds;
  st.counters["solve_ms"] = 1e3 * r.seconds;
  st.SetLabel(r.method);
}

void BM_ModesCantilever(benchmark::State& st) {
  modes(st, "models/benchmarks/cantilever_modes.xml", {{"n", std::to_string(st.range(0))}});
}
void BM_ModesTravellingBeam(benchmark::State& st) {
  modes(st, "models/benchmarks/travelling_beam_modes.xml", {{"n", std::to_string(st.range(0))}, {"v", "1"}});
}
void BM_ModesSpaghetti(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  modes(st, "models/paper/sliding_spaghetti_modes.xml",
        {{"n_in", std::to_string(n / 6)}, {"n_out", std::to_string(n - n / 6)}});
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {1000, 10000, 100000}) b->Arg(n);
  b->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(false);
}
BENCHMARK(BM_ModesCantilever)->Apply(sizes);
BENCHMARK(BM_ModesTravellingBeam)->Apply(sizes);
BENCHMARK(BM_ModesSpaghetti)->Apply(sizes);

}  // namespace
}  // namespace slidebeam::bench
