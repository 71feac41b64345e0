#include "solvers/linearization.h"

#include <algorithm>
#include <cmath>

namespace slidebeam {
namespace {

double maxAbs(const CscMatrix& A) {
  double m = 0;
  for (double v : A.values) m = std::max(m, std::abs(v));
  return m;
}

// Largest |A(i,j) − A(j,i)| over the stored entries (the pattern is structurally
// symmetric: blocks are square over one index list).
double asymmetry(const CscMatrix& A) {
  double m = 0;
  for (int j = 0; j < A.n; ++j)
    for (int p = A.colPtr[j]; p < A.colPtr[j + 1]; ++p)
      m = std::max(m, std::abs(A.values[p] - A.coeff(j, A.rowIdx[p])));
  return m;
}

}  // namespace

Linearization linearize(System& sys, const State& s) {
  Linearization lin;
  lin.nFree = sys.dofs().nFree();
  lin.nMult = sys.dofs().nMult();
  const Eval e = s.eval();
  sys.jacobian(e, {1.0, 0.0, 0.0});
  lin.K = sys.matrix();
  sys.jacobian(e, {0.0, 1.0, 0.0});
  lin.D = sys.matrix();
  sys.jacobian(e, {0.0, 0.0, 1.0});
  lin.M = sys.matrix();
  // Rates and accelerations of multipliers do not exist; clear any round-off there.
  for (CscMatrix* A : {&lin.D, &lin.M})
    for (int j = lin.nFree; j < A->n; ++j)
      for (int p = A->colPtr[j]; p < A->colPtr[j + 1]; ++p) A->values[p] = 0;
  Eigen::VectorXd r;
  sys.residual(e, r);
  lin.residual = lin.size() > 0 ? r.head(lin.size()).cwiseAbs().maxCoeff() : 0.0;
  return lin;
}

bool Linearization::undamped(double tol) const { return maxAbs(D) <= tol * std::max({maxAbs(K), maxAbs(M), 1e-300}); }

bool Linearization::symmetric(double tol) const {
  return asymmetry(K) <= tol * std::max(maxAbs(K), 1e-300) && asymmetry(M) <= tol * std::max(maxAbs(M), 1e-300);
}

void combine(const Linearization& lin, double a, double b, CscMatrix& P) {
  P = lin.K;
  for (std::size_t p = 0; p < P.values.size(); ++p) P.values[p] += a * lin.D.values[p] + b * lin.M.values[p];
}

}  // namespace slidebeam
