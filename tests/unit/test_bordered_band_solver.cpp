// BorderedBandSolver (solvers/bordered_band_solver.h) against dense LU on matrices shaped
// like the iteration matrices of beam chains: block-tridiagonal node couplings, saddle-
// point multipliers with a zero diagonal, and a dense row and column (a free boundary).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "tests/support/dense_csc.h"

#include "core/errors.h"
#include "solvers/bordered_band_solver.h"

namespace slidebeam {
namespace {

using test::toCsc;

// An n × n matrix holding `nodes` nodes of 3 coordinates (unknowns 0 … 3 nodes − 1)
// coupled to their neighbours, and nodes / 5 multipliers from `firstMultiplier` on, each
// fixing the first coordinate of every fifth node.
Eigen::MatrixXd nodeChain(int nodes, int n, int firstMultiplier, std::mt19937& gen,
                          std::uniform_real_distribution<double>& u) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int a = 0; a < nodes; ++a)
    for (int b = std::max(0, a - 1); b <= std::min(nodes - 1, a + 1); ++b)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) A(3 * a + i, 3 * b + j) = u(gen) + (a == b && i == j ? 4.0 : 0.0);
  for (int k = 0; k < nodes / 5; ++k) A(firstMultiplier + k, 15 * k) = A(15 * k, firstMultiplier + k) = 1.0 + 0.1 * k;
  return A;
}

// nodeChain with its multipliers numbered after all coordinates (as the DofMap does),
// and a last unknown coupled to every coordinate (the dense border).
Eigen::MatrixXd beamChain(int nodes, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const int nq = 3 * nodes, nl = nodes / 5, n = nq + nl + 1;
  Eigen::MatrixXd A = nodeChain(nodes, n, nq, gen, u);
  for (int i = 0; i < nq; ++i) {
    A(n - 1, i) = 0.01 * u(gen);
    A(i, n - 1) = 0.01 * u(gen);
  }
  A(n - 1, n - 1) = 2.0;
  return A;
}

double relativeError(BorderedBandSolver& s, const Eigen::MatrixXd& A, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd b(A.rows());
  for (int i = 0; i < b.size(); ++i) b[i] = u(gen);
  const Eigen::VectorXd exact = A.partialPivLu().solve(b);
  Eigen::VectorXd x = b;
  s.solve(x.data());
  return (x - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
}

TEST(BorderedBandSolver, SolvesABeamChainWithMultipliersAndABorderToRoundOff) {
  for (int nodes : {30, 200}) {
    const Eigen::MatrixXd A = beamChain(nodes, 3 + nodes);
    const CscMatrix c = toCsc(A);
    BorderedBandSolver s;
    s.analyze(c);
    s.factorize(c);
    EXPECT_FALSE(s.fellBack());
    EXPECT_EQ(s.structure().border, 1) << "the dense unknown";
    EXPECT_LE(s.structure().maxLevel, 8) << "levels of a node or two, not the whole matrix";
    const double e = relativeError(s, A, 7);
    EXPECT_LT(e, 1e-12) << nodes << " nodes";
    EXPECT_EQ(s.determinantSign(), A.partialPivLu().determinant() < 0 ? -1 : 1);
    // A second factorization of new values on the same pattern.
    Eigen::MatrixXd B = A;
    B.diagonal().head(3 * nodes) *= -1.0;
    const CscMatrix cb = toCsc(B);
    s.factorize(cb);
    EXPECT_LT(relativeError(s, B, 8), 1e-12);
    EXPECT_EQ(s.determinantSign(), B.partialPivLu().determinant() < 0 ? -1 : 1);
  }
}

// nodeChain with the dense unknown a coordinate (numbered after the
// nodes, before the multipliers, as a free boundary is) and a symmetric coupling to the
// nodes; its row also has entries in the multipliers' columns.
Eigen::MatrixXd borderedChain(int nodes, unsigned seed, int& nq) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const int nn = 3 * nodes, nl = nodes / 5, n = nn + 1 + nl;
  nq = nn + 1;
  Eigen::MatrixXd A = nodeChain(nodes, n, nq, gen, u);
  for (int i = 0; i < nn; ++i) A(nn, i) = A(i, nn) = 0.01 * u(gen);
  for (int k = 0; k < nl; ++k) A(nn, nq + k) = A(nq + k, nn) = 0.5;
  A(nn, nn) = 2.0;
  return A;
}

// (T-65): the border's columns renewed, its rows their transposes over the coordinates
// and kept in the multipliers' columns, the interior's factors kept.
TEST(BorderedBandSolver, ARenewedBorderSolvesTheMatrixWithThatBorderToRoundOff) {
  int nq = 0;
  const Eigen::MatrixXd A = borderedChain(60, 11, nq);
  const int n = static_cast<int>(A.rows()), b = nq - 1;
  BorderedBandSolver s;
  s.analyze(toCsc(A));
  s.factorize(toCsc(A));
  ASSERT_FALSE(s.fellBack());
  ASSERT_EQ(s.borderUnknowns(), std::vector<int>{b});
  Eigen::MatrixXd B = A;  // another border: column, and row over the coordinates
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < b; ++i) B(i, b) = B(b, i) = 0.05 * u(gen);
  B(b, b) = 3.0;
  for (int i = nq; i < n; ++i) B(i, b) = 0.25;  // multiplier rows of the column: from the column
  Eigen::VectorXd column = B.col(b);
  ASSERT_TRUE(s.replaceBorder(column.data(), nq));
  EXPECT_LT(relativeError(s, B, 9), 1e-12) << "the matrix with the renewed border";
  EXPECT_GT(relativeError(s, A, 9), 1e-4) << "not the old one";
  // A border row that is not the column's transpose is taken as if it were.
  Eigen::MatrixXd C = B;
  for (int i = 0; i < b; ++i) C(b, i) += 0.01;
  ASSERT_TRUE(s.replaceBorder(column.data(), nq));
  EXPECT_LT(relativeError(s, B, 10), 1e-12);
  EXPECT_GT(relativeError(s, C, 10), 1e-6);
}

TEST(BorderedBandSolver, ABorderThatMakesTheMatrixSingularIsRefusedUntilTheNextFactorization) {
  int nq = 0;
  const Eigen::MatrixXd A = borderedChain(40, 12, nq);
  const int b = nq - 1;
  BorderedBandSolver s;
  s.analyze(toCsc(A));
  s.factorize(toCsc(A));
  // Corner d = cᵀ A_II⁻¹ c over the interior makes the Schur complement zero.
  Eigen::VectorXd column = A.col(b);
  std::vector<int> interior;
  for (int i = 0; i < A.rows(); ++i)
    if (i != b) interior.push_back(i);
  Eigen::MatrixXd AII(interior.size(), interior.size());
  Eigen::VectorXd c(interior.size()), rT(interior.size());
  for (std::size_t p = 0; p < interior.size(); ++p) {
    c[p] = A(interior[p], b);
    rT[p] = interior[p] < nq ? A(interior[p], b) : A(b, interior[p]);  // the row replaceBorder forms
    for (std::size_t q = 0; q < interior.size(); ++q) AII(p, q) = A(interior[p], interior[q]);
  }
  column[b] = rT.dot(AII.partialPivLu().solve(c));
  EXPECT_FALSE(s.replaceBorder(column.data(), nq));
  Eigen::VectorXd x = Eigen::VectorXd::Ones(A.rows());
  EXPECT_THROW(s.solve(x.data()), PreconditionError) << "no solve with a singular border";
  EXPECT_TRUE(s.borderUnknowns().empty());
  s.factorize(toCsc(A));
  EXPECT_LT(relativeError(s, A, 3), 1e-12);
}

// The linearized stiffness of a slender half-circle arch of `nodes` nodes (EA/EI = 10⁹:
// a node's block mixes scales of 10¹² and 10², turned by the element's angle so that
// the soft directions hide in dense blocks of stiff entries), clamped by three
// multipliers numbered last, shifted by −σ M with a lumped mass: σ above the lowest
// eigenvalues makes it indefinite, as in a shift-invert eigen analysis.
Eigen::MatrixXd slenderArch(int nodes, double sigma) {
  const int nq = 3 * nodes, n = nq + 3;
  const double h = M_PI / (nodes - 1), EA = 1e9, GA = 3e8, EI = 1.0, rhoA = 1.0, rhoI = 1e-7;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::Matrix<double, 3, 6> B;  // ε, γ, κ of the element from (u1, u2, θ) in its frame
  B << -1 / h, 0, 0, 1 / h, 0, 0, 0, -1 / h, -0.5, 0, 1 / h, -0.5, 0, 0, -1 / h, 0, 0, 1 / h;
  const Eigen::Matrix<double, 6, 6> Kl = h * B.transpose() * Eigen::Vector3d(EA, GA, EI).asDiagonal() * B;
  for (int e = 0; e + 1 < nodes; ++e) {
    const double beta = M_PI / 2 - (e + 0.5) * h, c = std::cos(beta), s = std::sin(beta);
    Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Identity();  // global → element frame
    for (int a = 0; a < 2; ++a) T.block<2, 2>(3 * a, 3 * a) << c, s, -s, c;
    A.block<6, 6>(3 * e, 3 * e) += T.transpose() * Kl * T;
  }
  for (int a = 0; a < nodes; ++a) {
    const double w = (a == 0 || a == nodes - 1 ? 0.5 : 1.0) * h;
    A(3 * a, 3 * a) -= sigma * rhoA * w;
    A(3 * a + 1, 3 * a + 1) -= sigma * rhoA * w;
    A(3 * a + 2, 3 * a + 2) -= sigma * rhoI * w;
  }
  for (int c = 0; c < 3; ++c) A(nq + c, c) = A(c, nq + c) = 1.0;
  return A;
}

TEST(BorderedBandSolver, SolvesStiffIndefiniteBeamMatricesBackwardStably) {
  // Backward error |A x − b| / (|A| |x| + |b|) at round-off (measured 3.9e-16, 7.4e-16 and
  // 4.1e-21 for σ = 0, 1e3 and 1e6 in session 12; the bound 1e-15 is 4.5 ε), and
  // the determinant's sign that path following reads. (Explicitly inverted blocks, an
  // earlier version, passed here but lost the deep arch's limit point and the modes'
  // accuracy: tests/integration/test_path_following.cpp, test_modes_*.cpp.)
  for (double sigma : {0.0, 1e3, 1e6}) {
    const Eigen::MatrixXd A = slenderArch(120, sigma);
    const CscMatrix c = toCsc(A);
    BorderedBandSolver s;
    s.analyze(c);
    s.factorize(c);
    ASSERT_FALSE(s.fellBack()) << sigma;
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0), x = b;
    s.solve(x.data());
    const double backward =
        (A * x - b).cwiseAbs().maxCoeff() /
        (A.cwiseAbs().rowwise().sum().maxCoeff() * x.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff());
    EXPECT_LT(backward, 1e-15) << "sigma " << sigma;
    EXPECT_EQ(s.determinantSign(), A.partialPivLu().determinant() < 0 ? -1 : 1) << sigma;
  }
}

TEST(BorderedBandSolver, FallsBackToKluWhenTheBandAloneIsSingular) {
  // Coordinate 4 is coupled only to the border: A_II has a zero row and column, A does
  // not. The band's pivot fails, KLU factors the whole matrix and the answer stays exact.
  Eigen::MatrixXd A = beamChain(40, 5);
  const int n = static_cast<int>(A.rows());
  A.row(4).setZero();
  A.col(4).setZero();
  A(4, n - 1) = A(n - 1, 4) = 1.0;
  const CscMatrix c = toCsc(A);
  BorderedBandSolver s;
  s.analyze(c);
  s.factorize(c);
  EXPECT_TRUE(s.fellBack());
  EXPECT_LT(relativeError(s, A, 9), 1e-12);
}

TEST(BorderedBandSolver, ASingularMatrixIsReported) {
  Eigen::MatrixXd A = beamChain(20, 6);
  A.row(7).setZero();
  A.col(7).setZero();
  const CscMatrix c = toCsc(A);
  BorderedBandSolver s;
  s.analyze(c);
  EXPECT_THROW(s.factorize(c), SingularMatrixError);
}

TEST(BorderedBandSolver, AutoKeepsKluWhereTheBandDoesNotPay) {
  // A dense 80 × 80 matrix: a band as wide as the matrix; Auto stays with KLU and solves.
  std::mt19937 gen(2);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd A(80, 80);
  for (int i = 0; i < 80; ++i)
    for (int j = 0; j < 80; ++j) A(i, j) = u(gen) + (i == j ? 10.0 : 0.0);
  EXPECT_FALSE(BorderedBandSolver::pays(BorderedBandSolver::structureOf(toCsc(A))));
  auto s = makeLinearSolver(LinearSolverKind::Auto);
  const CscMatrix c = toCsc(A);
  s->analyze(c);
  s->factorize(c);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(80), x = b;
  s->solve(x.data());
  EXPECT_LT((A * x - b).cwiseAbs().maxCoeff(), 1e-12);
  // Forced (`linearSolver="banded"`): a level of 79 unknowns is wider than the block
  // solve takes, so the factorization is KLU's.
  BorderedBandSolver forced;
  forced.analyze(c);
  forced.factorize(c);
  EXPECT_TRUE(forced.fellBack());
  x = b;
  forced.solve(x.data());
  EXPECT_LT((A * x - b).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace slidebeam
