// The linearized matrices M = ∂r/∂z̈, D = ∂r/∂ż, K = ∂r/∂z (constraint Jacobians
// included, docs/theory.md §T-12.1) against central differences of the residual on
// random states of every shipped model, and the eigen solver's sparse paths against its
// dense QZ path (§T-12.3).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "scene/standard_tags.h"
#include "solvers/eigen_solver.h"
#include "solvers/linearization.h"
#include "tests/support/finite_difference.h"
#include "tests/support/model_run.h"
#include "tests/support/random_state.h"

namespace slidebeam {
namespace {

Eigen::MatrixXd dense(const CscMatrix& A) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(A.n, A.n);
  for (int j = 0; j < A.n; ++j)
    for (int p = A.colPtr[j]; p < A.colPtr[j + 1]; ++p) D(A.rowIdx[p], j) = A.values[p];
  return D;
}

struct ShippedModel {
  const char* file;
  Overrides overrides;
};

// Every component type the scene format builds appears in one of these.
const std::vector<ShippedModel> kModels = {
    {"models/benchmarks/cantilever_tip_load.xml", {{"n", "4"}}},
    {"models/benchmarks/moving_load_bridge.xml", {{"n", "6"}}},
    {"models/benchmarks/pendulum.xml", {}},
    {"models/benchmarks/spin_up.xml", {{"n", "4"}}},
    {"models/benchmarks/travelling_beam_modes.xml", {{"n", "6"}, {"v", "1.5"}, {"P", "2"}}},
    {"models/demos/rotating_deployment.xml", {{"n_in", "3"}, {"n_out", "3"}}},
    {"models/demos/vehicle_bridge.xml", {{"n", "6"}}},
    {"models/paper/axial_rod_sbf.xml", {{"n", "4"}}},
    {"models/paper/axially_moving_beam.xml", {{"n1", "3"}, {"n2", "3"}}},
    {"models/paper/sliding_spaghetti.xml", {{"n_in", "2"}, {"n_out", "4"}}},
    {"models/paper/sliding_spaghetti_static.xml", {{"n_in", "2"}, {"n_out", "4"}}},
};

class LinearizationOfShippedModels : public ::testing::TestWithParam<ShippedModel> {};

TEST_P(LinearizationOfShippedModels, MatricesAreTheResidualsDerivatives) {
  Scene sc = test::loadModel(GetParam().file, GetParam().overrides);
  sc.model.finalize();
  System& sys = sc.model.system();
  State s = sys.makeState(0.3, false);
  test::perturb(sys, s, 0.02, 5);
  const Linearization lin = linearize(sys, s);
  const int n = lin.size(), nf = lin.nFree;
  ASSERT_EQ(n, sys.nUnknowns());
  for (int part = 0; part < 3; ++part) {
    const int ncol = part == 0 ? n : nf;  // rates and accelerations exist for coordinates only
    test::VecFn f = [&](const Eigen::VectorXd& x) {
      State y = s;
      (part == 0 ? y.z : part == 1 ? y.zd : y.zdd).head(ncol) = x;
      Eigen::VectorXd r;
      sys.residual(y.eval(), r);
      return Eigen::VectorXd(r.head(n));
    };
    const Eigen::VectorXd& at = part == 0 ? s.z : part == 1 ? s.zd : s.zdd;
    const Eigen::MatrixXd F = test::fdJacobian(f, at.head(ncol), part == 0 ? 1e-7 : 1e-3);

    const Eigen::MatrixXd A = dense(part == 0 ? lin.K : part == 1 ? lin.D : lin.M);
    // r is at most quadratic in ż and linear in z̈, so the central difference is exact up to
    // round-off, eps·|r|/h relative to the matrix scale; in z the truncation error h²
    // adds (the same bounds as the element tangent tests).
    Eigen::VectorXd r;
    sys.residual(s.eval(), r);
    const double h = part == 0 ? 1e-7 : 1e-3;
    const double roundOff =
        100 * 2.2e-16 * r.head(n).cwiseAbs().maxCoeff() / h / std::max(1.0, F.cwiseAbs().maxCoeff());
    EXPECT_LT(test::relDiff(A.leftCols(ncol), F), std::max(part == 0 ? 1e-6 : 1e-9, roundOff)) << "matrix "
                                                                                               << "KDM"[part];
    if (part > 0 && n > nf) {
      EXPECT_EQ(A.rightCols(n - nf).cwiseAbs().maxCoeff(), 0.0) << "multiplier columns of "
                                                                << "KDM"[part];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, LinearizationOfShippedModels, ::testing::ValuesIn(kModels), [](const auto& p) {
  std::string s = p.param.file;
  s = s.substr(s.rfind('/') + 1);
  s = s.substr(0, s.find('.'));
  return s;
});

class EigenSolverPaths : public ::testing::Test {
 protected:
  // The linearization of a shipped model at its consistent initial state.
  static Linearization linearized(const char* model, const Overrides& o) {
    Scene sc = test::loadModel(model, o);
    sc.model.finalize();
    State s = sc.model.system().makeState(0.0);
    return linearize(sc.model.system(), s);
  }
  static void expectSameEigenvalues(const Linearization& lin, EigenOptions::Method sparse, const char* expected) {
    EigenOptions o;
    o.modes = 6;
    o.shift = -0.01;
    o.method = sparse;
    const EigenResult a = solveModes(lin, o);
    o.method = EigenOptions::Method::Dense;
    const EigenResult b = solveModes(lin, o);
    EXPECT_EQ(a.method, expected);
    ASSERT_EQ(a.modes.size(), 6u);
    ASSERT_EQ(b.modes.size(), 6u);
    for (int k = 0; k < 6; ++k) {
      const double scale = std::abs(b.modes[k].lambda);
      EXPECT_LT(std::abs(a.modes[k].lambda - b.modes[k].lambda), 1e-10 * scale) << "mode " << k + 1;
      EXPECT_LT(a.modes[k].residual, 1e-8) << "mode " << k + 1;
    }
  }
};

TEST_F(EigenSolverPaths, UndampedSparseEqualsDense) {
  const Linearization lin = linearized("models/benchmarks/cantilever_modes.xml", {{"n", "12"}, {"s", "50"}});
  EXPECT_TRUE(lin.undamped());
  EXPECT_TRUE(lin.symmetric());
  expectSameEigenvalues(lin, EigenOptions::Method::Auto, "undamped");
  expectSameEigenvalues(lin, EigenOptions::Method::Quadratic, "quadratic");
}

TEST_F(EigenSolverPaths, GyroscopicSparseEqualsDense) {
  const Linearization lin =
      linearized("models/benchmarks/travelling_beam_modes.xml", {{"n", "12"}, {"v", "2"}, {"P", "3"}, {"EA", "1e4"}});
  EXPECT_FALSE(lin.undamped());  // transport gives gyroscopic coupling
  expectSameEigenvalues(lin, EigenOptions::Method::Auto, "quadratic");
}

TEST_F(EigenSolverPaths, FrequencyTargetNeedsAnUndampedProblem) {
  const Linearization lin =
      linearized("models/benchmarks/travelling_beam_modes.xml", {{"n", "12"}, {"v", "2"}, {"EA", "1e4"}});
  EigenOptions o;
  o.frequency = 5;
  EXPECT_THROW(solveModes(lin, o), InputError);
}

TEST_F(EigenSolverPaths, ShiftOnARigidBodyModeIsReported) {
  // A free-free beam: λ = 0 is an eigenvalue, so the shift 0 is singular.
  const std::string xml = R"(<scene name="free">
    <beam name="b" start="0 0" end="1 0" elements="8" EA="100" GA="100" EI="1" rhoA="1" rhoI="1e-3"/>
    <eigen modes="4"/></scene>)";
  Scene free = loadSceneText(xml, "free.xml", {}, allTags());
  free.model.finalize();
  State s = free.model.system().makeState(0.0);
  const Linearization lin = linearize(free.model.system(), s);
  EigenOptions o;
  o.modes = 4;
  EXPECT_THROW(solveModes(lin, o), NumericalError);
  o.shift = -0.5;
  const EigenResult r = solveModes(lin, o);
  ASSERT_EQ(r.modes.size(), 4u);
  for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(r.modes[k].lambda), 1e-6) << "three rigid-body modes";
  EXPECT_GT(std::abs(r.modes[3].lambda), 1.0);
}

}  // namespace
}  // namespace slidebeam
