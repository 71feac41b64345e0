// Element residual and tangent evaluation per element (ns per element), BeamGE2D and
// SlidingBeam2D on the same 600-element straight beam, assembled through the System.
#include <benchmark/benchmark.h>

#include "bench/bench_support.h"

namespace slidebeam::bench {
namespace {

Scene sceneFor(bool sliding) {
  // The spaghetti beam (600 elements) as SBF, or the same mesh as BeamGE2D.
  if (sliding) return load("models/paper/sliding_spaghetti_static.xml");
  return load("models/paper/axial_rod_gebt.xml", {{"n", "600"}});
}

void residual(benchmark::State& st, bool sliding) {
  Scene sc = sceneFor(sliding);
  Component& beam = *sc.model.system().components().front();
  State s = sc.model.system().makeState();
  for (int i = 0; i < sc.model.system().dofs().nFree(); ++i) s.z[i] += 1e-3 * std::sin(0.37 * i);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(sc.model.system().size());
  const Eval e = s.eval();
  for (auto _ : st) {
    beam.addResidual(e, r.data());
    benchmark::DoNotOptimize(r.data());
  }
  st.counters["ns_per_element"] = benchmark::Counter(static_cast<double>(st.iterations()) * 600,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The assembled iteration matrix (element AD tangents plus, for the sliding beam, its
// guide and load), per element.
void tangent(benchmark::State& st, bool sliding) {
  Scene sc = sceneFor(sliding);
  System& sys = sc.model.system();
  State s = sys.makeState();
  for (int i = 0; i < sys.dofs().nFree(); ++i) s.z[i] += 1e-3 * std::sin(0.37 * i);
  for (auto _ : st) {
    sys.jacobian(s.eval(), {1.0, 4e3, 1.6e7});
    benchmark::DoNotOptimize(sys.matrix().values.data());
  }
  st.counters["ns_per_element"] = benchmark::Counter(static_cast<double>(st.iterations()) * 600,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ResidualBeamGE2D(benchmark::State& st) { residual(st, false); }
void BM_ResidualSlidingBeam2D(benchmark::State& st) { residual(st, true); }
void BM_TangentBeamGE2D(benchmark::State& st) { tangent(st, false); }
void BM_TangentSlidingBeam2D(benchmark::State& st) { tangent(st, true); }
BENCHMARK(BM_ResidualBeamGE2D);
BENCHMARK(BM_ResidualSlidingBeam2D);
BENCHMARK(BM_TangentBeamGE2D);
BENCHMARK(BM_TangentSlidingBeam2D);

}  // namespace
}  // namespace slidebeam::bench

namespace slidebeam::bench {
namespace {

// Residual of each component of the dynamic spaghetti model (600 elements), in order.
void BM_SpaghettiComponentResidual(benchmark::State& st) {
  Scene sc = load("models/paper/sliding_spaghetti.xml");
  State s = sc.model.system().makeState();
  Component& c = *sc.model.system().components().at(st.range(0));
  st.SetLabel(c.typeName() + " '" + c.name() + "'");
  Eigen::VectorXd r = Eigen::VectorXd::Zero(sc.model.system().size());
  for (auto _ : st) {
    c.addResidual(s.eval(), r.data());
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_SpaghettiComponentResidual)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace slidebeam::bench

#include <filesystem>

#include "output/drawing.h"
#include "output/vtk_series_writer.h"

namespace slidebeam::bench {
namespace {

// Output cost of one frame of the spaghetti: drawing the model, and writing the .vtu.
void BM_SpaghettiDrawFrame(benchmark::State& st) {
  Scene sc = load("models/paper/sliding_spaghetti.xml");
  State s = sc.model.system().makeState();
  for (auto _ : st) {
    Drawing d;
    drawSystem(sc.model.system(), s.eval(), d);
    benchmark::DoNotOptimize(d.numPoints());
  }
}
void BM_SpaghettiWriteFrame(benchmark::State& st) {
  Scene sc = load("models/paper/sliding_spaghetti.xml");
  State s = sc.model.system().makeState();
  Drawing d;
  drawSystem(sc.model.system(), s.eval(), d);
  const std::string dir = std::filesystem::temp_directory_path().string();
  VtkSeriesWriter w(dir, "bench_frame");
  for (auto _ : st) w.write(0.0, d);
}
BENCHMARK(BM_SpaghettiDrawFrame)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpaghettiWriteFrame)->Unit(benchmark::kMicrosecond)->Iterations(100);

}  // namespace
}  // namespace slidebeam::bench

// The step predictor's own work per step (T-56): the guess and, after the step, judging
// its four extrapolations, on n free coordinates (the 102 000-element spaghetti has
// 306 000): one pass over the past accelerations.
#include "solvers/step_predictor.h"

namespace slidebeam::bench {
namespace {

void BM_StepPredictor(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  StepPredictor p;
  Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0), lambda = Eigen::VectorXd::Zero(3), q = a, g, l;
  p.start(a, lambda);
  NewtonOptions o;
  int k = 0;
  for (auto _ : st) {
    p.guess(g, l);
    a = (0.5 + 0.5 * std::sin(0.01 * ++k)) * q;
    p.accept(a, lambda, q, o);
    benchmark::DoNotOptimize(g.data());
  }
  st.counters["ns_per_coordinate"] = benchmark::Counter(
      static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StepPredictor)->Arg(3000)->Arg(306000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace slidebeam::bench
