// Dual<N> (core/dual.h): the beams' element tangents through it equal Eigen's AutoDiff
// ones to round-off (docs/theory.md §T-8.4).
#include "core/dual.h"

#include <gtest/gtest.h>

#include <random>

#include "core/autodiff.h"
#include "elements/beam_ge2d.h"
#include "elements/sliding_element.h"

namespace slidebeam {
namespace {

class DualTangents : public ::testing::Test {
 protected:
  BeamSection sec{2.0e6, 8.333e5, 6.667e3, 200.0, 0.6667};
  double irho[3] = {200.0, 200.0, 0.6667};
  JacobianCoefficients coeffs{1.0, 4e3, 1.6e7};  // trapezoidal at h = 5e-4
  std::mt19937 gen{23};
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  // Largest |J_dual − J_ad| over the block, against its largest entry.
  template <int N>
  static double relativeDifference(const double* a, const double* b) {
    double diff = 0, size = 0;
    for (int k = 0; k < N * N; ++k) {
      diff = std::max(diff, std::abs(a[k] - b[k]));
      size = std::max(size, std::abs(b[k]));
    }
    return diff / size;
  }
};

TEST_F(DualTangents, ArithmeticFollowsTheDerivativeRules) {
  using D = Dual<2>;
  const D x = D::seed(0.7, 0, 1.0), y = D::seed(-1.3, 1, 1.0);
  const D f = (x * y - 2.0 * x) / (y + 3.0) + 1.0 / x - y / 4.0;
  // ∂f/∂x = (y − 2)/(y + 3) − 1/x², ∂f/∂y = (x(y + 3) − (xy − 2x))/(y + 3)² − 1/4.
  const double xv = 0.7, yv = -1.3;
  EXPECT_NEAR(f.value(), (xv * yv - 2 * xv) / (yv + 3) + 1 / xv - yv / 4, 1e-15);
  EXPECT_NEAR(f.derivative(0), (yv - 2) / (yv + 3) - 1 / (xv * xv), 1e-14);
  EXPECT_NEAR(f.derivative(1), (xv * (yv + 3) - (xv * yv - 2 * xv)) / ((yv + 3) * (yv + 3)) - 0.25, 1e-14);
  D s, c;
  sinCos(x * y, s, c);
  EXPECT_NEAR(s.derivative(0), std::cos(xv * yv) * yv, 1e-15);
  EXPECT_NEAR(c.derivative(1), -std::sin(xv * yv) * xv, 1e-15);
}

TEST_F(DualTangents, SlidingElementTangentEqualsAutoDiffs) {
  for (int trial = 0; trial < 50; ++trial) {
    const double xi0 = u(0.0, 1.0), xi1 = xi0 + u(1.0, 5.0), xa = u(xi0, xi1 - 0.1);
    const SlidingElementConstants E = SlidingElementConstants::make(xa, xa + u(0.01, 0.1), xi0, xi1);
    double q[8], qd[8], qdd[8];
    for (int j = 0; j < 8; ++j) {
      q[j] = u(-0.2, 0.2);
      qd[j] = u(-1, 1);
      qdd[j] = u(-1, 1);
    }
    q[6] = xi1 + u(-0.3, 0.3);
    q[7] = xi0 + u(-0.05, 0.05);
    auto kernel = [&](const auto* x, const auto* xd, const auto* xdd, auto* r) {
      kernels::slidingResidual(E, sec, irho, x, xd, xdd, r);
    };
    double Jad[64], Jdual[64];
    localJacobian<8>(q, qd, qdd, coeffs, kernel, Jad);
    localJacobian<8, Dual<8>>(q, qd, qdd, coeffs, kernel, Jdual);
    EXPECT_LT(relativeDifference<8>(Jdual, Jad), 1e-14) << "trial " << trial;
  }
}

TEST_F(DualTangents, GeElementTangentEqualsAutoDiffs) {
  for (int trial = 0; trial < 50; ++trial) {
    const double h = u(0.005, 0.2), beta = u(-3, 3), cb = std::cos(beta), sb = std::sin(beta);
    double q[6], qd[6], qdd[6];
    for (int j = 0; j < 6; ++j) {
      q[j] = u(-0.3, 0.3);
      qd[j] = u(-1, 1);
      qdd[j] = u(-5, 5);
    }
    auto kernel = [&](const auto* x, const auto*, const auto* xdd, auto* r) {
      kernels::geResidual(sec, h, beta, cb, sb, irho, x, xdd, r);
    };
    double Jad[36], Jdual[36];
    localJacobian<6>(q, qd, qdd, coeffs, kernel, Jad);
    localJacobian<6, Dual<6>>(q, qd, qdd, coeffs, kernel, Jdual);
    EXPECT_LT(relativeDifference<6>(Jdual, Jad), 1e-14) << "trial " << trial;
  }
}

}  // namespace
}  // namespace slidebeam
