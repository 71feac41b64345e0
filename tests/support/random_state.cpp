#include "tests/support/random_state.h"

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

}  // namespace slidebeam::test
