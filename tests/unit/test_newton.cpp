// NewtonSolver on problems with known solutions: quadratic convergence of full Newton,
// modified Newton's reuse and refresh of the iteration matrix, and its failure record.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/errors.h"
#include "solvers/newton.h"

namespace slidebeam {
namespace {

// r(x) = A x + c (x_i³) − b with A tridiagonal (2, −1): a discretized nonlinear
// string; records ‖x − x*‖ at every residual evaluation when x* is known.
class CubicProblem final : public NonlinearProblem {
 public:
  CubicProblem(int n, double c, double bScale) : n_(n), c_(c), b_(Eigen::VectorXd::Constant(n, bScale)) {
    J_.n = n;
    for (int j = 0; j < n; ++j) {
      J_.colPtr.push_back(static_cast<int>(J_.rowIdx.size()));
      for (int i = std::max(0, j - 1); i <= std::min(n - 1, j + 1); ++i) J_.rowIdx.push_back(i);
    }
    J_.colPtr.push_back(static_cast<int>(J_.rowIdx.size()));
    J_.values.assign(J_.rowIdx.size(), 0.0);
  }
  int size() const override { return n_; }
  int numCoordinates() const override { return n_; }
  void residual(const Eigen::VectorXd& x, Eigen::VectorXd& r) override {
    r.resize(n_);
    for (int i = 0; i < n_; ++i) {
      r[i] = 2 * x[i] + c_ * x[i] * x[i] * x[i] - b[i];
      if (i > 0) r[i] -= x[i - 1];
      if (i < n_ - 1) r[i] -= x[i + 1];
    }
    if (solution.size()) errors.push_back((x - solution).cwiseAbs().maxCoeff());
  }
  const CscMatrix& jacobian(const Eigen::VectorXd& x) override {
    for (int j = 0; j < n_; ++j)
      for (int k = J_.colPtr[j]; k < J_.colPtr[j + 1]; ++k)
        J_.values[k] = J_.rowIdx[k] == j ? 2 + 3 * c_ * x[j] * x[j] : -1.0;
    return J_;
  }
  Eigen::VectorXd solution;
  std::vector<double> errors;
  Eigen::VectorXd& b = b_;

 private:
  int n_;
  double c_;
  Eigen::VectorXd b_;
  CscMatrix J_;
};

Eigen::VectorXd solveTightly(CubicProblem& p) {
  NewtonOptions o;
  o.modified = false;
  o.rtol = o.atol = 1e-15;
  NewtonSolver s(o, LinearSolverKind::Klu);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.size());
  s.solve(p, x);
  return x;
}

TEST(Newton, FullNewtonConvergesQuadratically) {
  CubicProblem ref(20, 5.0, 1.0);
  const Eigen::VectorXd xs = solveTightly(ref);
  CubicProblem p(20, 5.0, 1.0);
  p.solution = xs;
  NewtonOptions o;
  o.modified = false;
  o.rtol = o.atol = 1e-13;
  NewtonSolver s(o, LinearSolverKind::Klu);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(20);
  s.solve(p, x);
  EXPECT_LT((x - xs).cwiseAbs().maxCoeff(), 1e-12);
  // e_{k+1} ≤ C e_k² once in the basin: the ratio stays bounded while e falls below 1e-3.
  int checked = 0;
  for (std::size_t k = 0; k + 1 < p.errors.size(); ++k) {
    const double e = p.errors[k], e1 = p.errors[k + 1];
    if (e < 0.1 && e1 > 1e-14) {
      EXPECT_LT(e1, 10.0 * e * e) << "iteration " << k;
      ++checked;
    }
  }
  EXPECT_GE(checked, 2);
  EXPECT_EQ(s.stats().jacobians, s.stats().iterations);  // a fresh matrix every iteration
}

TEST(Newton, TheResidualTestEndsALinearProblemAfterOneSolve) {
  // c = 0: r = A x − b is linear, and one solve with the exact matrix leaves a residual at
  // round-off, which (T-57) accepts without a second, confirming solve.
  CubicProblem p(50, 0.0, 1.0);
  NewtonOptions o;
  o.trustPreviousRate = false;  // no rate from earlier solves: the first increment alone decides nothing
  NewtonSolver s(o, LinearSolverKind::Klu);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(50);
  s.solve(p, x);
  EXPECT_EQ(s.stats().iterations, 1) << "solves";
  EXPECT_EQ(s.stats().residuals, 2) << "the second residual is the test";
  o.residualTest = false;
  NewtonSolver without(o, LinearSolverKind::Klu);
  x.setZero();
  without.solve(p, x);
  EXPECT_EQ(without.stats().iterations, 2) << "the increment test needs a second increment";
}

TEST(Newton, TheResidualTestAcceptsOnlyIteratesWithinTheTolerance) {
  // Nonlinear (x ≈ 0.5, 3c x² ≈ 0.07 at the solution) and ill-conditioned (the string's stiffness,
  // condition ≈ 200): the residual test must not accept a residual that looks small in
  // force but hides a coordinate error above tolerance.
  CubicProblem ref(20, 0.1, 0.01);
  const Eigen::VectorXd xs = solveTightly(ref);
  for (bool modified : {false, true}) {
    CubicProblem p(20, 0.1, 0.01);
    NewtonOptions o;
    o.modified = modified;
    o.rtol = o.atol = 1e-8;
    NewtonSolver s(o, LinearSolverKind::Klu);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(20);
    s.solve(p, x);
    for (int i = 0; i < 20; ++i) EXPECT_LT(std::abs(x[i] - xs[i]), 1e-8 * (1 + std::abs(xs[i]))) << i;
  }
}

TEST(Newton, ModifiedNewtonReusesTheMatrixAcrossSolvesWhileItContracts) {
  NewtonOptions o;  // modified, refreshRate 0.02
  NewtonSolver s(o, LinearSolverKind::Klu);
  CubicProblem p(20, 1e-5, 0.01);  // x ≈ 0.5, 3c x² ≈ 1e-5: θ far below the refresh rate
  Eigen::VectorXd x = Eigen::VectorXd::Zero(20);
  s.solve(p, x);
  EXPECT_EQ(s.stats().jacobians, 1);
  p.b *= 1.001;  // the next "step": a nearby problem
  s.solve(p, x);
  EXPECT_EQ(s.stats().jacobians, 1) << "a matrix that contracts fast is kept";
}

TEST(Newton, AStaleMatrixSlowerThanTheRefreshRateIsReplacedForTheNextSolve) {
  NewtonOptions o;
  NewtonSolver s(o, LinearSolverKind::Klu);
  CubicProblem p(20, 1e-3, 0.001);  // x small: the fresh matrix contracts at θ ≈ 3e-4
  Eigen::VectorXd x = Eigen::VectorXd::Zero(20);
  s.solve(p, x);
  ASSERT_EQ(s.stats().jacobians, 1);
  p.b *= 10.0;  // x ≈ 0.5 (3c x² ≈ 1e-3 against 2 − 2cos): the kept matrix at θ ≈ 0.03
  s.solve(p, x);
  EXPECT_EQ(s.stats().jacobians, 1) << "this solve ends with the kept matrix";
  p.b *= 1.001;
  s.solve(p, x);
  EXPECT_EQ(s.stats().jacobians, 2) << "θ > refreshRate and > 2 θ_fresh: a new matrix for the next solve (T-66)";
}

// (T-67): a kept matrix that contracts at θ ≈ 0.03, slower than the fresh one (θ ≈ 3e-4)
// but faster than refreshRate, is bought anew once the solves and residuals it cost
// beyond one each per solve add up to matrixCost.
int matricesAfterNearbySolves(double matrixCost, int solves) {
  NewtonOptions o;
  o.refreshRate = 0.5;  // (T-66) alone would keep the matrix
  o.matrixCost = matrixCost;
  NewtonSolver s(o, LinearSolverKind::Klu);
  CubicProblem p(20, 1e-3, 0.001);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(20);
  s.solve(p, x);
  p.b *= 10.0;  // the kept matrix at θ ≈ 0.03 from here on
  s.solve(p, x);
  for (int k = 0; k < solves; ++k) {
    p.b *= 1.0 + 1e-8;  // a first increment of ~30 tolerances: the fresh matrix would accept after one solve
    s.solve(p, x);
  }
  return static_cast<int>(s.stats().jacobians);
}

TEST(Newton, AKeptMatrixIsReplacedOnceItsExtraSolvesCostANewOne) {
  EXPECT_EQ(matricesAfterNearbySolves(0.0, 8), 1) << "rule off: (T-66) keeps the matrix";
  EXPECT_EQ(matricesAfterNearbySolves(6.0, 1), 1) << "one solve's excess is below the cost";
  EXPECT_GE(matricesAfterNearbySolves(6.0, 8), 2) << "the excess of eight solves buys a new matrix";
}

TEST(Newton, AFreshMatrixSlowedByTheProblemsNonlinearityIsKept) {
  NewtonOptions o;
  NewtonSolver s(o, LinearSolverKind::Klu);
  CubicProblem p(20, 1e-3, 0.01);  // θ ≈ 0.03 > refreshRate already with the fresh matrix
  Eigen::VectorXd x = Eigen::VectorXd::Zero(20);
  s.solve(p, x);
  ASSERT_EQ(s.stats().jacobians, 1);
  for (int step = 0; step < 3; ++step) {
    p.b *= 1.001;  // nearby problems: the kept matrix contracts as a new one would (T-66)
    s.solve(p, x);
  }
  EXPECT_EQ(s.stats().jacobians, 1);
  Eigen::VectorXd r;
  p.residual(x, r);
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Newton, ModifiedNewtonRefreshesAStaleMatrixThatContractsSlowly) {
  NewtonOptions o;
  NewtonSolver s(o, LinearSolverKind::Klu);
  CubicProblem p(5, 5.0, 0.002);  // x ≈ 0.01: θ ≈ 1e-3, the matrix is kept
  Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
  s.solve(p, x);
  ASSERT_EQ(s.stats().jacobians, 1);
  p.b *= 20.0;  // x ≈ 0.2, where 3c x² ≈ 0.5: the stale matrix contracts at θ > 0.2
  const long iterationsBefore = s.stats().iterations;
  s.solve(p, x);
  // Refreshed at the current iterate, and again while the fresh matrix still contracts
  // slower than 0.2: the iteration turns into Newton's and ends in a few iterations.
  EXPECT_GE(s.stats().jacobians, 2);
  EXPECT_LT(s.stats().iterations - iterationsBefore, 10);
  Eigen::VectorXd r;
  p.residual(x, r);
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-9);
}

// The gradient of Π = ½ xᵀT x + ½ z² Σ a_i x_i + ¼ k z⁴ − bᵀx − b_z z over n chain
// coordinates x (T tridiagonal, constant) and one coordinate z coupled to all of them (a
// free boundary): only the border of the matrix, ∂r_i/∂z = a_i z = ∂r_z/∂x_i and
// ∂r_z/∂z = Σ a_i x_i + 3k z², changes with the state.
class BorderedPotential final : public NonlinearProblem {
 public:
  explicit BorderedPotential(int n) : n_(n), a_(n) {
    for (int i = 0; i < n; ++i) a_[i] = 0.1 * std::sin(0.1 * i + 0.2);  // aᵀT⁻¹a < 2k: Π convex in z
    J_.n = n + 1;
    for (int j = 0; j <= n; ++j) {
      J_.colPtr.push_back(static_cast<int>(J_.rowIdx.size()));
      if (j < n) {
        for (int i = std::max(0, j - 1); i <= std::min(n - 1, j + 1); ++i) J_.rowIdx.push_back(i);
        J_.rowIdx.push_back(n);
      } else {
        for (int i = 0; i <= n; ++i) J_.rowIdx.push_back(i);
      }
    }
    J_.colPtr.push_back(static_cast<int>(J_.rowIdx.size()));
    J_.values.assign(J_.rowIdx.size(), 0.0);
  }
  int size() const override { return n_ + 1; }
  int numCoordinates() const override { return n_ + 1; }
  void residual(const Eigen::VectorXd& x, Eigen::VectorXd& r) override {
    r.resize(n_ + 1);
    const double z = x[n_];
    for (int i = 0; i < n_; ++i) {
      r[i] = 3 * x[i] + 0.5 * a_[i] * z * z - 1.0;
      if (i > 0) r[i] -= x[i - 1];
      if (i < n_ - 1) r[i] -= x[i + 1];
    }
    r[n_] = z * a_.dot(x.head(n_)) + k * z * z * z - bz;
  }
  const CscMatrix& jacobian(const Eigen::VectorXd& x) override {
    const double z = x[n_];
    for (int j = 0; j <= n_; ++j)
      for (int p = J_.colPtr[j]; p < J_.colPtr[j + 1]; ++p) {
        const int i = J_.rowIdx[p];
        if (j < n_)
          J_.values[p] = i == n_ ? a_[j] * z : (i == j ? 3.0 : -1.0);
        else
          J_.values[p] = i == n_ ? a_.dot(x.head(n_)) + 3 * k * z * z : a_[i] * z;
      }
    return J_;
  }
  double k = 1.0, bz = 1.0;

 private:
  int n_;
  Eigen::VectorXd a_;
  CscMatrix J_;
};

// (T-65): a kept matrix whose border alone has gone stale gets a renewed border, not a
// new matrix, and converges to the same solutions as full Newton.
TEST(Newton, ModifiedNewtonRenewsAStaleBorderInsteadOfTheWholeMatrix) {
  auto run = [](LinearSolverKind kind, bool modified, std::vector<Eigen::VectorXd>& solutions) {
    NewtonOptions o;
    o.modified = modified;
    o.rtol = o.atol = modified ? 1e-10 : 1e-12;
    NewtonSolver s(o, kind);
    BorderedPotential p(100);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(101);
    x[100] = 1.0;
    for (int step = 0; step < 12; ++step) {  // z grows with b_z
      p.bz = 1.0 + 0.5 * step;
      s.solve(p, x);
      solutions.push_back(x);
    }
    return s.stats();
  };
  std::vector<Eigen::VectorXd> exact, renewed, refactored;
  run(LinearSolverKind::Klu, false, exact);
  const NewtonStats withBorder = run(LinearSolverKind::Banded, true, renewed);
  const NewtonStats withoutBorder = run(LinearSolverKind::Klu, true, refactored);
  EXPECT_GT(withBorder.borderUpdates, 0);
  EXPECT_LT(withBorder.jacobians, withoutBorder.jacobians) << "renewed borders instead of matrices";
  EXPECT_EQ(withoutBorder.borderUpdates, 0) << "KLU has no border";
  for (std::size_t k = 0; k < exact.size(); ++k) {
    EXPECT_LT((renewed[k] - exact[k]).cwiseAbs().maxCoeff(), 1e-8) << "step " << k;
    EXPECT_LT((refactored[k] - exact[k]).cwiseAbs().maxCoeff(), 1e-8) << "step " << k;
  }
}

TEST(Newton, FailureIsAConvergenceErrorWithItsRecord) {
  NewtonOptions o;
  o.modified = false;
  o.maxIterations = 2;
  o.rtol = o.atol = 1e-15;
  NewtonSolver s(o, LinearSolverKind::Klu);
  CubicProblem p(10, 5.0, 50.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(10);
  try {
    s.solve(p, x);
    FAIL() << "converged in 2 iterations";
  } catch (const ConvergenceError& e) {
    EXPECT_NE(std::string(e.why()).find("did not converge in 2 iterations"), std::string::npos) << e.why();
    EXPECT_EQ(e.record().iterations, 2);
    EXPECT_GT(e.record().residual, 0.0);
    EXPECT_GE(e.record().worstIndex, 0);
  }
}

// r(x) = k (x − 1) − w: a spring of stiffness k holding a weight w, with x ≈ 1 (an
// absolute position). Its two terms are the residual scale.
class StiffSpring final : public NonlinearProblem {
 public:
  explicit StiffSpring(double k) : k_(k) {
    J_.n = 1;
    J_.colPtr = {0, 1};
    J_.rowIdx = {0};
    J_.values = {k};
  }
  int size() const override { return 1; }
  int numCoordinates() const override { return 1; }
  void residual(const Eigen::VectorXd& x, Eigen::VectorXd& r) override {
    r.resize(1);
    r[0] = k_ * (x[0] - 1.0) - 9.81;
  }
  const CscMatrix& jacobian(const Eigen::VectorXd&) override { return J_; }
  const CscMatrix* lastJacobian() const override { return &J_; }
  bool residualScale(const Eigen::VectorXd& x, Eigen::VectorXd& scale) override {
    scale = Eigen::VectorXd::Constant(1, std::abs(k_ * (x[0] - 1.0)) + 9.81);
    return true;
  }

 private:
  double k_;
  CscMatrix J_;
};

TEST(Newton, ACorrectionLostToRoundingThatLeavesTheEquationUnbalancedIsRefused) {
  NewtonSolver s(NewtonOptions{}, LinearSolverKind::Klu);
  // k = 1e18: the deflection 9.81e-18 is below half an ulp of 1, so x + Δ == x.
  StiffSpring stiff(1e18);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  try {
    s.solve(stiff, x);
    FAIL() << "accepted x = " << x[0] << " with the weight unbalanced";
  } catch (const ConvergenceError& e) {
    EXPECT_NE(e.why().find("too large for double precision"), std::string::npos) << e.why();
    EXPECT_NEAR(e.record().residual, 9.81, 1e-12);
    EXPECT_EQ(e.record().worstIndex, 0);
  }
  // k = 1e10: resolved, the spring carries the weight to round-off.
  NewtonSolver t(NewtonOptions{}, LinearSolverKind::Klu);
  StiffSpring soft(1e10);
  x = Eigen::VectorXd::Ones(1);
  t.solve(soft, x);
  EXPECT_NEAR(1e10 * (x[0] - 1.0), 9.81, 1e-5);
}

}  // namespace
}  // namespace slidebeam
