// How fast a kept iteration matrix goes stale, part by part (a measurement for
// docs/performance.md, not a benchmark). For the trapezoidal iteration matrix
// J = K + (2/h) D + (4/h²) M of a run (docs/theory.md (T-55)), at converged states s_n and
// s_{n+k}, the contraction a matrix kept from s_n gives Newton at step n+k along the
// step's own correction d (the converged q_{n+k} less its predictor (T-56)):
//
//   θ_P = ‖J_n⁻¹ (P_{n+k} − P_n) d‖_W / ‖d‖_W,   P = K, (2/h) D, (4/h²) M and J itself,
//
// in the weights W of the increment norm (T-35). Usage:
//   matrix_drift MODEL [name=value ...]   (MODEL relative to the source tree)
// prints the median θ over every fifth step of the middle fifth of the model's first
// <dynamic> analysis (trapezoidal), for k = 1 and k = 10.
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "bench/bench_support.h"
#include "elements/sliding_beam2d.h"
#include "solvers/analysis.h"
#include "solvers/linear_solver.h"
#include "solvers/newton.h"
#include "solvers/time_integrator.h"

namespace slidebeam::bench {
namespace {

// The part of the iteration matrix with coefficients c at state s, multiplier rows and
// columns scaled by 1/(βh²) as the step problem scales them.
CscMatrix part(System& sys, const State& s, JacobianCoefficients c, double scale) {
  sys.jacobian(s.eval(), c);
  CscMatrix J;
  scaleMultiplierBlock(sys.matrix(), sys.dofs().nFree(), scale, J);
  return J;
}

// y = (A − diag(rowScale) B) x for two matrices of one pattern, without the entries in
// the rows and columns flagged in `skip` (the block solver's border, which renewBorder
// refreshes).
Eigen::VectorXd differenceTimes(const CscMatrix& A, const CscMatrix& B, const Eigen::VectorXd& x,
                                const std::vector<bool>& skip, const Eigen::VectorXd& rowScale) {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(A.n);
  for (int j = 0; j < A.n; ++j)
    for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k) {
      const int i = A.rowIdx[k];
      if (!skip[j] && !skip[i]) y[i] += (A.values[k] - rowScale[i] * B.values[k]) * x[j];
    }
  return y;
}

// Row scales l_i(b)/l_i(a) of the sliding beam's node rows (the inertia of an element
// is proportional to its domain's material length, (T-11)); a node shared by two domains
// gets the mean; 1 elsewhere, or everywhere without a sliding beam (the model's first).
Eigen::VectorXd lengthScales(System& sys, const State& a, const State& b) {
  Eigen::VectorXd s = Eigen::VectorXd::Ones(a.z.size());
  const SlidingBeam2D* beam = nullptr;
  for (const auto& c : sys.components())
    if (!beam) beam = dynamic_cast<const SlidingBeam2D*>(c.get());
  if (!beam) return s;
  std::vector<double> sum(beam->numNodes(), 0.0), count(beam->numNodes(), 0.0);
  for (int e = 0; e < beam->numElements(); ++e) {
    const auto& el = beam->element(e);
    const double r = beam->domainLength(el.domain, b.eval()) / beam->domainLength(el.domain, a.eval());
    for (int n : {el.a, el.b}) {
      sum[n] += r;
      count[n] += 1;
    }
  }
  for (int n = 0; n < beam->numNodes(); ++n)
    for (int c = 0; c < 3; ++c) {
      const int i = beam->index(n, c);
      if (i < sys.nUnknowns()) s[i] = sum[n] / count[n];
    }
  return s;
}

double weighted(const Eigen::VectorXd& d, const Eigen::VectorXd& x, int nq, const NewtonOptions& o) {
  double m = 0;
  for (int i = 0; i < nq; ++i) m = std::max(m, std::abs(d[i]) / toleratedError(o, x[i]));
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: matrix_drift MODEL [name=value ...]\n");
    return 2;
  }
  Overrides ov;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    if (eq == std::string::npos) return 2;
    ov.push_back({a.substr(0, eq), a.substr(eq + 1)});
  }
  Scene sc = load(argv[1], ov);
  Model& m = sc.model;
  if (!m.system().finalized()) m.finalize();
  System& sys = m.system();
  const DynamicAnalysis* dyn = nullptr;
  for (const auto& a : m.analyses())
    if (!dyn) dyn = dynamic_cast<const DynamicAnalysis*>(a.get());
  if (!dyn || dyn->options().scheme != IntegratorOptions::Scheme::Trapezoidal) {
    std::fprintf(stderr, "matrix_drift: %s has no trapezoidal <dynamic> analysis\n", argv[1]);
    return 2;
  }
  IntegratorOptions o = dyn->options();
  o.newton.modified = false;
  const double h = o.dt, kd = 2.0 / h, km = 4.0 / (h * h), scale = km;
  TimeIntegrator ti(sys, o);
  State s = sys.makeState(m.startTime());
  ti.initialize(s);
  // The middle fifth of the run.
  const double t0 = m.startTime(), tEnd = dyn->endTime(t0);
  const double tFrom = t0 + 0.4 * (tEnd - t0), tTo = t0 + 0.6 * (tEnd - t0);
  const int nf = sys.dofs().nFree(), nu = sys.nUnknowns();
  std::vector<State> states;
  while (s.t < tTo + 11 * h - 1e-12) {
    ti.step(s);
    if (s.t > tFrom - 1e-12) states.push_back(s);
  }
  const char* names[4] = {"K", "(2/h) D", "(4/h^2) M", "J"};
  const JacobianCoefficients coeffs[4] = {{1, 0, 0}, {0, kd, 0}, {0, 0, km}, {1, kd, km}};
  auto lin = makeLinearSolver(LinearSolverKind::Klu);
  // The border of the block solver on this pattern (none when it is not a chain).
  std::vector<bool> none(nu, false), border(nu, false);
  {
    auto banded = makeLinearSolver(LinearSolverKind::Banded);
    const CscMatrix J0 = part(sys, states.front(), {1, kd, km}, scale);
    banded->analyze(J0);
    banded->factorize(J0);
    for (int i : banded->borderUnknowns()) border[i] = true;
    std::printf("border: %zu unknowns\n", banded->borderUnknowns().size());
  }
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(nu + sys.dofs().nDriven());
  for (int k : {1, 10})
    for (int variant : {0, 1, 2, 3}) {
      const bool skipBorder = variant == 1 || variant == 2, rescale = variant >= 2;
      std::vector<double> theta[4];
      const std::size_t stride = std::max<std::size_t>(1, states.size() / 200);
      for (std::size_t n = 0; n + k < states.size() && states[n].t <= tTo; n += stride) {
        const State &a = states[n], &b = states[n + k], &before = states[n + k - 1];
        // The correction Newton finds at step n+k: q less its predictor q + h v + h²/2 a.
        Eigen::VectorXd d = Eigen::VectorXd::Zero(nu);
        d.head(nf) = b.z.head(nf) - (before.z.head(nf) + h * before.zd.head(nf) + 0.5 * h * h * before.zdd.head(nf));
        d.segment(nf, nu - nf) = (b.z.segment(nf, nu - nf) - before.z.segment(nf, nu - nf)) / scale;
        const CscMatrix Jn = part(sys, a, coeffs[3], scale);
        lin->analyze(Jn);
        lin->factorize(Jn);
        const double dn = weighted(d, b.z, nf, o.newton);
        for (int p = 0; p < 4; ++p) {
          const CscMatrix Pa = part(sys, a, coeffs[p], scale), Pb = part(sys, b, coeffs[p], scale);
          Eigen::VectorXd y = differenceTimes(Pb, Pa, d, skipBorder ? border : none,
                                              rescale && p >= 2 ? lengthScales(sys, a, b) : ones);
          lin->solve(y.data());
          theta[p].push_back(weighted(y, b.z, nf, o.newton) / dn);
        }
      }
      std::printf("%s, k = %d steps kept%s, median over %zu steps in t = [%g, %g]:", argv[1], k,
                  rescale && skipBorder ? ", border renewed, rows rescaled"
                  : rescale             ? ", rows rescaled"
                  : skipBorder          ? ", border renewed"
                                        : "",
                  theta[0].size(), tFrom, tTo);
      for (int p = 0; p < 4; ++p) std::printf("  theta_%s %.3e", names[p], median(theta[p]));
      std::printf("\n");
    }
  return 0;
}

}  // namespace
}  // namespace slidebeam::bench

int main(int argc, char** argv) { return slidebeam::bench::main(argc, argv); }
