// Dual<N> (core/dual.h): the beams' element tangents through it equal Eigen's AutoDiff
// ones to round-off (docs/theory.md §T-8.4).
#include "core/dual.h"

#include <gtest/gtest.h>

#include "core/autodiff.h"
#include "elements/beam_ge2d.h"
#include "tests/support/element_samples.h"

namespace slidebeam {
namespace {

class DualTangents : public test::ElementSamples {
 protected:
  JacobianCoefficients coeffs{1.0, 4e3, 1.6e7};  // trapezoidal at h = 5e-4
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
  EXPECT_NEAR(derivative(f, 0), (yv - 2) / (yv + 3) - 1 / (xv * xv), 1e-14);
  EXPECT_NEAR(derivative(f, 1), (xv * (yv + 3) - (xv * yv - 2 * xv)) / ((yv + 3) * (yv + 3)) - 0.25, 1e-14);
  D s, c;
  sinCos(x * y, s, c);
  EXPECT_NEAR(derivative(s, 0), std::cos(xv * yv) * yv, 1e-15);
  EXPECT_NEAR(derivative(c, 1), -std::sin(xv * yv) * xv, 1e-15);
}

TEST_F(DualTangents, SlidingElementTangentEqualsAutoDiffs) {
  for (int trial = 0; trial < 50; ++trial) {
    const Sliding el = sliding();
    auto kernel = [&](const auto* x, const auto* xd, const auto* xdd, auto* r) {
      kernels::slidingResidual(el.E, sec, irho, x, xd, xdd, r);
    };
    double Jad[64], Jdual[64];
    localJacobian<8>(el.q, el.qd, el.qdd, coeffs, kernel, Jad);
    localJacobian<8, Dual<8>>(el.q, el.qd, el.qdd, coeffs, kernel, Jdual);
    EXPECT_LT(relativeDifference<8>(Jdual, Jad), 1e-14) << "trial " << trial;
  }
}

TEST_F(DualTangents, GeElementTangentEqualsAutoDiffs) {
  for (int trial = 0; trial < 50; ++trial) {
    const Ge el = ge();
    auto kernel = [&](const auto* x, const auto*, const auto* xdd, auto* r) {
      kernels::geResidual(sec, el.h, el.beta, el.cb, el.sb, irho, x, xdd, r);
    };
    double Jad[36], Jdual[36];
    localJacobian<6>(el.q, el.qd, el.qdd, coeffs, kernel, Jad);
    localJacobian<6, Dual<6>>(el.q, el.qd, el.qdd, coeffs, kernel, Jdual);
    EXPECT_LT(relativeDifference<6>(Jdual, Jad), 1e-14) << "trial " << trial;
  }
}

}  // namespace
}  // namespace slidebeam
