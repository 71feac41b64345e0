// LinearSolver::determinantSign (KLU from its permutations and U's diagonal, UMFPACK
// from umfpack_get_determinant, the bordered band from its swaps, U and the Schur LU) against the dense determinant, on
// random sparse matrices and on saddle-point matrices like the constrained iteration matrices (docs/theory.md §T-13.3).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "tests/support/dense_csc.h"

#include "solvers/linear_solver.h"

namespace slidebeam {
namespace {

using test::toCsc;

int denseSign(const Eigen::MatrixXd& A) { return A.partialPivLu().determinant() < 0 ? -1 : 1; }

class DeterminantSign : public ::testing::TestWithParam<LinearSolverKind> {};

TEST_P(DeterminantSign, RandomSparseMatricesMatchTheDenseDeterminant) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int negative = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 3 + trial % 25;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      A(i, i) = u(gen);
      for (int k = 0; k < 2; ++k) A(i, std::uniform_int_distribution<int>(0, n - 1)(gen)) = u(gen);
    }
    if (std::abs(A.determinant()) < 1e-8) continue;
    auto s = makeLinearSolver(GetParam());
    const CscMatrix c = toCsc(A);
    s->analyze(c);
    s->factorize(c);
    EXPECT_EQ(s->determinantSign(), denseSign(A)) << "trial " << trial;
    negative += denseSign(A) < 0;
  }
  EXPECT_GT(negative, 10) << "both signs must occur";
}

TEST_P(DeterminantSign, SaddlePointMatrixFollowsTheReducedStiffness) {
  // [K Cᵀ; C 0] with K = diag(k1, 2, 3), C = [0 1 0]: det = −det(K reduced to the null
  // space of C) = −k1·3: the sign flips when k1 crosses zero, as at a limit point.
  for (double k1 : {1.0, -1.0}) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
    A(0, 0) = k1;
    A(1, 1) = 2;
    A(2, 2) = 3;
    A(1, 3) = A(3, 1) = 1;
    auto s = makeLinearSolver(GetParam());
    const CscMatrix c = toCsc(A);
    s->analyze(c);
    s->factorize(c);
    EXPECT_EQ(s->determinantSign(), k1 > 0 ? -1 : 1);
    EXPECT_EQ(s->determinantSign(), denseSign(A));
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, DeterminantSign,
                         ::testing::Values(LinearSolverKind::Klu, LinearSolverKind::Umfpack, LinearSolverKind::Banded),
                         [](const auto& p) {
                           return p.param == LinearSolverKind::Klu       ? "klu"
                                  : p.param == LinearSolverKind::Umfpack ? "umfpack"
                                                                         : "banded";
                         });

}  // namespace
}  // namespace slidebeam
