// Finite-difference helpers for tangent tests.
#pragma once
#include <Eigen/Core>
#include <functional>

namespace slidebeam::test {

using VecFn = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// Central-difference Jacobian of f at x with relative step h.
Eigen::MatrixXd fdJacobian(const VecFn& f, const Eigen::VectorXd& x, double h = 1e-6);

/// Max |A − B| relative to max(1, max |B|).
double relDiff(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

}  // namespace slidebeam::test
