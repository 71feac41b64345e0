#include "tests/support/finite_difference.h"

#include <cmath>

namespace slidebeam::test {

Eigen::MatrixXd fdJacobian(const VecFn& f, const Eigen::VectorXd& x, double h) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (int j = 0; j < x.size(); ++j) {
    const double d = h * std::max(1.0, std::abs(x[j]));
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += d;
    xm[j] -= d;
    J.col(j) = (f(xp) - f(xm)) / (2 * d);
  }
  return J;
}

double relDiff(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  return (A - B).cwiseAbs().maxCoeff() / std::max(1.0, B.cwiseAbs().maxCoeff());
}

}  // namespace slidebeam::test
