#include "tests/support/random_state.h"

#include <gtest/gtest.h>

#include "tests/support/finite_difference.h"

namespace slidebeam::test {

void perturb(const System& sys, State& s, double amp, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  const int nf = sys.dofs().nFree(), nu = sys.nUnknowns();
  for (int i = 0; i < nf; ++i) {
    s.z[i] += u(gen);
    s.zd[i] += u(gen);
    s.zdd[i] += u(gen);
  }
  for (int i = nf; i < nu; ++i) s.z[i] += 100 * u(gen);
}

Eigen::MatrixXd denseJacobian(System& sys, const State& s, const JacobianCoefficients& c) {
  sys.jacobian(s.eval(), c);
  const CscMatrix& A = sys.matrix();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(A.n, A.n);
  for (int j = 0; j < A.n; ++j)
    for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k) J(A.rowIdx[k], j) = A.values[k];
  return J;
}

TangentCheck checkTangents(System& sys, const State& s) {
  const int nu = sys.nUnknowns(), nf = sys.dofs().nFree();
  TangentCheck out;
  for (int part = 0; part < 3; ++part) {
    const JacobianCoefficients c{part == 0 ? 1.0 : 0.0, part == 1 ? 1.0 : 0.0, part == 2 ? 1.0 : 0.0};
    const Eigen::MatrixXd J = denseJacobian(sys, s, c);
    const int n = part == 0 ? nu : nf;  // rates and accelerations exist for coordinates only
    VecFn f = [&](const Eigen::VectorXd& x) {
      State y = s;
      Eigen::VectorXd& v = part == 0 ? y.z : part == 1 ? y.zd : y.zdd;
      v.head(n) = x;
      Eigen::VectorXd r;
      sys.residual(y.eval(), r);
      return Eigen::VectorXd(r.head(nu));
    };
    const Eigen::VectorXd& at = part == 0 ? s.z : part == 1 ? s.zd : s.zdd;
    const Eigen::MatrixXd F = fdJacobian(f, at.head(n), part == 0 ? 1e-7 : 1e-3);
    const double d = relDiff(J.leftCols(n), F);
    (part == 0 ? out.k : part == 1 ? out.d : out.m) = d;
  }
  return out;
}

void expectExactTangents(System& sys, State s, double amp, unsigned seed, double k, double dm) {
  perturb(sys, s, amp, seed);
  const TangentCheck c = checkTangents(sys, s);
  EXPECT_LT(c.k, k);
  EXPECT_LT(c.d, dm);
  EXPECT_LT(c.m, dm);
}

}  // namespace slidebeam::test
