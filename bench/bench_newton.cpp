// One Newton iteration of a time step as a function of the element count: the guided
// sliding beam of the spaghetti (1/6 of the elements inside the guide) with a full
// iteration (residual, iteration matrix, numeric factorization, solve) and the modified
// iteration (residual and solve with the kept factorization), with the default linear
// solver (auto: the bordered blocks from the first factorization on).
#include <benchmark/benchmark.h>

#include "bench/bench_support.h"
#include "solvers/linear_solver.h"

namespace slidebeam::bench {
namespace {

struct Setup {
  Scene sc;
  State s;
  std::unique_ptr<LinearSolver> lin;
  Eigen::VectorXd r;
  // The guided sliding beam of the spaghetti with n elements.
  explicit Setup(int n, LinearSolverKind kind = LinearSolverKind::Auto)
      : Setup(load("models/paper/sliding_spaghetti_static.xml",
                   {{"n_in", std::to_string(n / 6)}, {"n_out", std::to_string(n - n / 6)}}),
              kind) {}
  Setup(Scene scene, LinearSolverKind kind) : sc(std::move(scene)), s(sc.model.system().makeState()) {
    lin = makeLinearSolver(kind);
    for (int i = 0; i < sc.model.system().dofs().nFree(); ++i) s.z[i] += 1e-4 * std::sin(0.37 * i);
    sc.model.system().jacobian(s.eval(), coeffs());
    lin->analyze(sc.model.system().matrix());
    lin->factorize(sc.model.system().matrix());
  }
  static JacobianCoefficients coeffs() { return {1.0, 4e3, 1.6e7}; }  // trapezoidal, dt = 5e-4
};

void BM_NewtonIterationFull(benchmark::State& st) {
  Setup u(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    u.sc.model.system().residual(u.s.eval(), u.r);
    u.sc.model.system().jacobian(u.s.eval(), Setup::coeffs());
    u.lin->factorize(u.sc.model.system().matrix());
    u.lin->solve(u.r.data());
    benchmark::DoNotOptimize(u.r.data());
  }
  st.counters["elements"] = static_cast<double>(st.range(0));
  st.counters["unknowns"] = u.sc.model.system().nUnknowns();
  st.counters["nnz_A"] = static_cast<double>(u.sc.model.system().matrix().rowIdx.size());
  st.counters["nnz_LU"] = u.lin->factorSize().nnzL + u.lin->factorSize().nnzU;
  st.counters["us_per_1000_elements"] = benchmark::Counter(static_cast<double>(st.iterations()) * st.range(0) / 1000.0,
                                                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_NewtonIterationModified(benchmark::State& st) {
  Setup u(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    u.sc.model.system().residual(u.s.eval(), u.r);
    u.lin->solve(u.r.data());
    benchmark::DoNotOptimize(u.r.data());
  }
  st.counters["elements"] = static_cast<double>(st.range(0));
  st.counters["us_per_1000_elements"] = benchmark::Counter(static_cast<double>(st.iterations()) * st.range(0) / 1000.0,
                                                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {120, 600, 1200, 3000, 12000, 30000, 102000}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}
BENCHMARK(BM_NewtonIterationFull)->Apply(sizes);
BENCHMARK(BM_NewtonIterationModified)->Apply(sizes);

}  // namespace
}  // namespace slidebeam::bench

namespace slidebeam::bench {
namespace {

// The two halves of a modified iteration, separately: the residual, and one solve with
// the kept factorization.
void timeResiduals(benchmark::State& st, Setup& u) {
  for (auto _ : st) {
    u.sc.model.system().residual(u.s.eval(), u.r);
    benchmark::DoNotOptimize(u.r.data());
  }
}
void timeSolves(benchmark::State& st, Setup& u) {
  u.sc.model.system().residual(u.s.eval(), u.r);
  const Eigen::VectorXd b = u.r.head(u.sc.model.system().nUnknowns());
  Eigen::VectorXd x = b;
  for (auto _ : st) {
    x = b;
    u.lin->solve(x.data());
    benchmark::DoNotOptimize(x.data());
  }
}
void BM_SystemResidual(benchmark::State& st) {
  Setup u(static_cast<int>(st.range(0)));
  timeResiduals(st, u);
}
// One solve and one numeric factorization with KLU (arg 1 = 0) and the bordered block
// solver (1), on the spaghetti's sliding beam (arg 2 = 0) or the cantilever of
// cantilever_sudden_gravity.xml (1), n elements.
Setup solverSetup(const benchmark::State& st) {
  const auto kind = st.range(1) ? LinearSolverKind::Banded : LinearSolverKind::Klu;
  const int n = static_cast<int>(st.range(0));
  if (st.range(2) == 0) return Setup(n, kind);
  return Setup(load("models/benchmarks/cantilever_sudden_gravity.xml", {{"n", std::to_string(n)}}), kind);
}
void solverCounters(benchmark::State& st, const Setup& u) {
  st.counters["unknowns"] = u.sc.model.system().nUnknowns();
  st.counters["nnz_LU"] = u.lin->factorSize().nnzL + u.lin->factorSize().nnzU;
}
void BM_LinearSolve(benchmark::State& st) {
  Setup u = solverSetup(st);
  timeSolves(st, u);
  solverCounters(st, u);
}
void BM_LinearFactorize(benchmark::State& st) {
  Setup u = solverSetup(st);
  for (auto _ : st) u.lin->factorize(u.sc.model.system().matrix());
  solverCounters(st, u);
}
void solverCases(benchmark::internal::Benchmark* b) {
  for (int model : {0, 1})
    for (int n : {600, 6000})
      for (int kind : {0, 1}) b->Args({n, kind, model});
  b->Unit(benchmark::kMicrosecond);
}
// The axially moving beam at v0 = 0 (arg 0 = 0: the sliding beam of
// models/paper/axially_moving_beam.xml) against its GEBT twin (1:
// models/benchmarks/axially_moving_beam_gebt.xml), 128 elements each: the two halves of
// a modified iteration side by side, which set the ratio of their runs' solver times.
Setup movingBeamSetup(const benchmark::State& st) {
  if (st.range(0) == 0)
    return Setup(load("models/paper/axially_moving_beam.xml", {{"v0", "0"}}), LinearSolverKind::Auto);
  return Setup(load("models/benchmarks/axially_moving_beam_gebt.xml"), LinearSolverKind::Auto);
}
void BM_MovingBeamResidual(benchmark::State& st) {
  Setup u = movingBeamSetup(st);
  timeResiduals(st, u);
}
void BM_MovingBeamSolve(benchmark::State& st) {
  Setup u = movingBeamSetup(st);
  timeSolves(st, u);
  solverCounters(st, u);
}
BENCHMARK(BM_MovingBeamResidual)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MovingBeamSolve)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SystemResidual)->Arg(600)->Arg(30000)->Arg(102000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinearSolve)->Apply(solverCases);
BENCHMARK(BM_LinearFactorize)->Apply(solverCases);

}  // namespace
}  // namespace slidebeam::bench
