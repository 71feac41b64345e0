// The sliding-beam element (docs/theory.md §T-3–T-4): exact Euler–Lagrange residual, exact
// tangents, symmetric augmented mass matrix equal to the Hessian of the kinetic energy.
#include <gtest/gtest.h>

#include <random>

#include "core/autodiff.h"
#include "elements/sliding_element.h"
#include "tests/support/finite_difference.h"

namespace slidebeam {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Fixture {
  BeamSection sec{2.0e6, 8.333e5, 6.667e3, 200.0, 0.6667};
  double irho[3] = {200.0, 200.0, 0.6667};
  double xi_i = 1.0, xi_i1 = 6.0;  // domain
  double xa = 2.5, xb = 2.55;      // element inside the domain
  SlidingElementConstants E = SlidingElementConstants::make(xa, xb, xi_i, xi_i1);
  VectorXd Q = VectorXd(8), Qd = VectorXd(8), Qdd = VectorXd(8);

  explicit Fixture(unsigned seed, double xa_ = 2.5, double xb_ = 2.55) : xa(xa_), xb(xb_) {
    E = SlidingElementConstants::make(xa, xb, xi_i, xi_i1);
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 6; ++i) {
      Q[i] = 0.1 * u(g);
      Qd[i] = u(g);
      Qdd[i] = u(g);
    }
    Q[6] = 6.0 + 0.3 * u(g);   // a = X_{i+1}
    Q[7] = 0.9 + 0.05 * u(g);  // b = X_i
    Qd[6] = -0.7 + 0.2 * u(g);
    Qd[7] = -1.1 + 0.2 * u(g);  // boundaries moving (Ẋ ≠ 0)
    Qdd[6] = 0.5 * u(g);
    Qdd[7] = 0.5 * u(g);  // and accelerating (Ẍ ≠ 0)
  }

  VectorXd residual(const VectorXd& q, const VectorXd& qd, const VectorXd& qdd, unsigned omit = 0) const {
    double r[8] = {0};
    kernels::slidingResidual(E, sec, irho, q.data(), qd.data(), qdd.data(), r, omit);
    return Eigen::Map<VectorXd>(r, 8);
  }

  // Kinetic energy by direct 3-point Gauss quadrature of the material velocity
  // U̇ = N q̇ + N' q [ȧ(ξ_i − ξ) − ḃ(ξ_{i+1} − ξ)]/l, independent of the M..T matrices.
  double kinetic(const VectorXd& q, const VectorXd& qd) const {
    const double h = xb - xa, l = q[6] - q[7], l0 = xi_i1 - xi_i;
    const double gp[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    double T = 0;
    for (int k = 0; k < 3; ++k) {
      const double s = 0.5 * (1 + gp[k]), xi = xa + s * h, w = 0.5 * h * gw[k];
      const double c = (qd[6] * (xi_i - xi) - qd[7] * (xi_i1 - xi)) / l;
      for (int comp = 0; comp < 3; ++comp) {
        const double Ud = (1 - s) * qd[comp] + s * qd[3 + comp] + (q[3 + comp] - q[comp]) / h * c;
        T += 0.5 * w * irho[comp] * Ud * Ud * (l / l0);
      }
    }
    return T;
  }
  double strain(const VectorXd& q) const {
    double f[6], W, lW;
    kernels::internalForces(sec, xb - xa, 0.0, 1.0, 0.0, q.data(), (xi_i1 - xi_i) / (q[6] - q[7]), f, W, lW);
    return W;
  }
};

VectorXd grad(const std::function<double(const VectorXd&)>& f, const VectorXd& x, double h) {
  VectorXd g(x.size());
  for (int j = 0; j < x.size(); ++j) {
    VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    g[j] = (f(xp) - f(xm)) / (2 * h);
  }
  return g;
}

// r equals d/dt ∂T/∂Q̇ − ∂T/∂Q + ∂W/∂Q with T and W evaluated independently.
TEST(SlidingElement, ResidualIsEulerLagrangeOfTheLagrangian) {
  for (unsigned seed : {1u, 2u, 3u}) {
    for (auto [xa, xb] : {std::pair{2.5, 2.55}, std::pair{1.0, 1.05}, std::pair{5.95, 6.0}}) {
      Fixture F(seed, xa, xb);
      auto p = [&](const VectorXd& q, const VectorXd& qd) {
        return grad([&](const VectorXd& v) { return F.kinetic(q, v); }, qd, 1e-3);  // T quadratic in Q̇: exact
      };
      const double tau = 1e-5;
      const VectorXd dpdt =
          (p(F.Q + tau * F.Qd, F.Qd + tau * F.Qdd) - p(F.Q - tau * F.Qd, F.Qd - tau * F.Qdd)) / (2 * tau);
      const VectorXd dTdQ = grad([&](const VectorXd& q) { return F.kinetic(q, F.Qd); }, F.Q, 1e-6);
      const VectorXd dWdQ = grad([&](const VectorXd& q) { return F.strain(q); }, F.Q, 1e-7);
      const VectorXd el = dpdt - dTdQ + dWdQ;
      const VectorXd r = F.residual(F.Q, F.Qd, F.Qdd);
      EXPECT_LT(test::relDiff(r, el), 2e-7) << "seed " << seed << " element [" << xa << "," << xb << "]\n"
                                            << r.transpose() << "\n"
                                            << el.transpose();
    }
  }
}

TEST(SlidingElement, AugmentedMassIsSymmetricHessianOfKineticEnergy) {
  Fixture F(7);
  double J[64];
  localJacobian<8>(
      F.Q.data(), F.Qd.data(), F.Qdd.data(), {0, 0, 1},
      [&](const auto* q, const auto* qd, const auto* qdd, auto* r) {
        kernels::slidingResidual(F.E, F.sec, F.irho, q, qd, qdd, r);
      },
      J);
  const MatrixXd M = Eigen::Map<MatrixXd>(J, 8, 8);
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
  // Hessian of T in Q̇ by differences of the independent quadrature (exact for a quadratic).
  MatrixXd H(8, 8);
  for (int j = 0; j < 8; ++j) {
    VectorXd e = VectorXd::Zero(8);
    e[j] = 1e-3;
    H.col(j) = (grad([&](const VectorXd& v) { return F.kinetic(F.Q, v); }, F.Qd + e, 1e-3) -
                grad([&](const VectorXd& v) { return F.kinetic(F.Q, v); }, F.Qd - e, 1e-3)) /
               2e-3;
  }
  EXPECT_LT(test::relDiff(M, H), 1e-8);
  // And ½ Q̇ᵀ M Q̇ = T.
  EXPECT_NEAR(0.5 * F.Qd.dot(M * F.Qd), F.kinetic(F.Q, F.Qd), 1e-10 * F.kinetic(F.Q, F.Qd));
  EXPECT_NEAR(kernels::slidingKinetic(F.E, F.irho, F.Q.data(), F.Qd.data()), F.kinetic(F.Q, F.Qd),
              1e-10 * F.kinetic(F.Q, F.Qd));
}

TEST(SlidingElement, TangentsMatchFiniteDifferences) {
  for (unsigned seed : {11u, 12u}) {
    Fixture F(seed);
    const std::array<JacobianCoefficients, 3> parts{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    const std::array<test::VecFn, 3> fns{[&](const VectorXd& x) { return F.residual(x, F.Qd, F.Qdd); },
                                         [&](const VectorXd& x) { return F.residual(F.Q, x, F.Qdd); },
                                         [&](const VectorXd& x) { return F.residual(F.Q, F.Qd, x); }};
    const std::array<const VectorXd*, 3> at{&F.Q, &F.Qd, &F.Qdd};
    for (int k = 0; k < 3; ++k) {
      double J[64];
      localJacobian<8>(
          F.Q.data(), F.Qd.data(), F.Qdd.data(), parts[k],
          [&](const auto* q, const auto* qd, const auto* qdd, auto* r) {
            kernels::slidingResidual(F.E, F.sec, F.irho, q, qd, qdd, r);
          },
          J);
      const MatrixXd A = Eigen::Map<MatrixXd>(J, 8, 8);
      // r is quadratic in Q̇ and linear in Q̈: central differences are exact there up to
      // round-off, so a large step is best; in Q a small one.
      const double h = k == 0 ? 1e-7 : 1e-2;
      EXPECT_LT(test::relDiff(A, test::fdJacobian(fns[k], *at[k], h)), 1e-6) << "tangent part " << k;
    }
  }
}

TEST(SlidingElement, StaticStiffnessIsSymmetric) {
  Fixture F(21);
  const VectorXd zero = VectorXd::Zero(8);
  double J[64];
  localJacobian<8>(
      F.Q.data(), zero.data(), zero.data(), {1, 0, 0},
      [&](const auto* q, const auto* qd, const auto* qdd, auto* r) {
        kernels::slidingResidual(F.E, F.sec, F.irho, q, qd, qdd, r);
      },
      J);
  const MatrixXd K = Eigen::Map<MatrixXd>(J, 8, 8);
  EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-10 * K.cwiseAbs().maxCoeff());
}

TEST(SlidingElement, AblationFlagsRemoveOnlyTheirTerm) {
  Fixture F(5);
  const VectorXd full = F.residual(F.Q, F.Qd, F.Qdd);
  EXPECT_GT((full - F.residual(F.Q, F.Qd, F.Qdd, kOmitStretchRate)).norm(), 1e-6);
  EXPECT_GT((full - F.residual(F.Q, F.Qd, F.Qdd, kOmitCoriolis)).norm(), 1e-6);
  // Without boundary motion both terms vanish.
  VectorXd qd = F.Qd;
  qd[6] = qd[7] = 0;
  EXPECT_LT((F.residual(F.Q, qd, F.Qdd) - F.residual(F.Q, qd, F.Qdd, kOmitStretchRate | kOmitCoriolis)).norm(), 1e-12);
}

}  // namespace
}  // namespace slidebeam
