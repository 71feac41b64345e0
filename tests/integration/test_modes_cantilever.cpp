// Bending modes of a clamped cantilever (models/benchmarks/cantilever_modes.xml) against
// the exact Timoshenko frequencies, computed here by a transfer matrix, and in the
// slender limit against Euler-Bernoulli; second-order convergence in the element count
// (docs/theory.md §T-12, docs/validation.md "Linearized analysis").
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <unsupported/Eigen/MatrixFunctions>

#include "elements/beam2d.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

// The section of the model for slenderness s (L = EI = rhoA = 1).
struct Section {
  double EI = 1, rhoA = 1, EA, GA, rhoI;
  explicit Section(double s) : EA(s * s), GA(5.0 / 6.0 * s * s / 2.6), rhoI(1.0 / (s * s)) {}
};

// Clamped-free Timoshenko beam, harmonic motion w, ψ ~ e^{iωt}:
//   GA (w'' − ψ') + ρA ω² w = 0,   EI ψ'' + GA (w' − ψ) + ρI ω² ψ = 0.
// Y = [w, w', ψ, ψ'], Y(L) = exp(A(ω) L) Y(0); clamped: w = ψ = 0 at 0; free: the
// shear force GA (w' − ψ) and the moment EI ψ' vanish at L. The frequency equation is
// the determinant of those two rows on the two free initial values.
double frequencyDeterminant(const Section& c, double w, double L = 1) {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 1) = 1;
  A(1, 0) = -c.rhoA * w * w / c.GA;
  A(1, 3) = 1;
  A(2, 3) = 1;
  A(3, 1) = -c.GA / c.EI;
  A(3, 2) = (c.GA - c.rhoI * w * w) / c.EI;
  const Eigen::Matrix4d F = (A * L).exp();
  const double a = F(1, 1) - F(2, 1), b = F(1, 3) - F(2, 3);
  return a * F(3, 3) - b * F(3, 1);
}

// The first `count` roots by a scan and bisection.
std::vector<double> exactTimoshenko(const Section& c, int count) {
  std::vector<double> roots;
  const double dw = 0.01;
  double w0 = dw, f0 = frequencyDeterminant(c, w0);
  while (static_cast<int>(roots.size()) < count) {
    const double w1 = w0 + dw, f1 = frequencyDeterminant(c, w1);
    if (f0 * f1 < 0) {
      double a = w0, b = w1, fa = f0;
      for (int i = 0; i < 200 && b - a > 1e-14 * b; ++i) {
        const double m = 0.5 * (a + b), fm = frequencyDeterminant(c, m);
        if (fa * fm <= 0) {
          b = m;
        } else {
          a = m;
          fa = fm;
        }
      }
      roots.push_back(0.5 * (a + b));
    }
    w0 = w1;
    f0 = f1;
  }
  return roots;
}

// Euler-Bernoulli: cos βL cosh βL = −1, ω = (βL)² for L = EI = ρA = 1.
std::vector<double> exactEulerBernoulli(int count) {
  std::vector<double> w;
  for (int k = 1; k <= count; ++k) {
    double b = (k - 0.5) * M_PI;  // Newton from the asymptote
    for (int i = 0; i < 50; ++i) {
      const double f = std::cos(b) * std::cosh(b) + 1;
      const double df = -std::sin(b) * std::cosh(b) + std::cos(b) * std::sinh(b);
      b -= f / df;
    }
    w.push_back(b * b);
  }
  return w;
}

class CantileverModes : public ::testing::Test {
 protected:
  // The lowest `count` bending frequencies [rad/s] of the model: modes whose shapes move
  // transversely more than axially (axial modes are in the spectrum too).
  static std::vector<double> bendingFrequencies(double s, int n, int count) {
    Scene sc = test::loadModel("models/benchmarks/cantilever_modes.xml",
                               {{"s", test::formatNumber(s)}, {"n", std::to_string(n)}, {"modes", "12"}});
    const EigenResult r = test::modesOf(sc);
    const auto& beam = dynamic_cast<const Beam2D&>(*sc.model.find("beam"));
    std::vector<double> w;
    for (const auto& m : r.modes) {
      double axial = 0, transverse = 0;
      for (int node = 1; node < beam.numNodes(); ++node) {
        axial += std::norm(m.shape[beam.index(node, 0)]);
        transverse += std::norm(m.shape[beam.index(node, 1)]);
      }
      EXPECT_LT(std::abs(m.lambda.real()), 1e-9 * std::abs(m.lambda)) << "undamped: λ = iω";
      if (transverse > axial && static_cast<int>(w.size()) < count) w.push_back(m.lambda.imag());
    }
    EXPECT_EQ(static_cast<int>(w.size()), count);
    return w;
  }
};

TEST_F(CantileverModes, SlenderLimitIsEulerBernoulli) {
  const std::vector<double> eb = exactEulerBernoulli(5);
  const double bl[5] = {1.8751, 4.6941, 7.8548, 10.9955, 14.1372};  // the classical values
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(std::sqrt(eb[k]), bl[k], 5e-5);
  // The finite elements at n = 128, extrapolated (Richardson, order 2, as shown by the
  // thick case below) with n = 64. The bound 2e-5: at s = 1e4 the Timoshenko correction
  // of mode 5, (β₅r)²(1 + E/κG)/2, is 4e-6; the extrapolation leaves O(h⁴).
  const auto w64 = bendingFrequencies(1e4, 64, 5), w128 = bendingFrequencies(1e4, 128, 5);
  for (int k = 0; k < 5; ++k) {
    const double extrapolated = (4 * w128[k] - w64[k]) / 3;
    std::printf("[table] cantilever EB mode %d: exact %.6f, n=128 %.6f (%.1e), extrapolated %.6f (%.1e)\n", k + 1,
                eb[k], w128[k], w128[k] / eb[k] - 1, extrapolated, extrapolated / eb[k] - 1);
    EXPECT_LT(std::abs(extrapolated / eb[k] - 1), 2e-5) << "mode " << k + 1;
  }
}

TEST_F(CantileverModes, ThickBeamConvergesAtSecondOrderToTimoshenko) {
  const double s = 20;  // r/L = 0.05: shear and rotary inertia lower mode 5 by about 20 %
  const std::vector<double> exact = exactTimoshenko(Section(s), 5);
  const std::vector<double> eb = exactEulerBernoulli(5);
  EXPECT_LT(exact[4] / eb[4], 0.9) << "the thick case must differ clearly from Euler-Bernoulli";
  std::vector<std::vector<double>> err;
  for (int n : {16, 32, 64, 128}) {
    const auto w = bendingFrequencies(s, n, 5);
    std::vector<double> e;
    for (int k = 0; k < 5; ++k) e.push_back(std::abs(w[k] / exact[k] - 1));
    err.push_back(e);
  }
  for (int k = 0; k < 5; ++k) {
    const double p1 = std::log2(err[1][k] / err[2][k]), p2 = std::log2(err[2][k] / err[3][k]);
    std::printf(
        "[table] cantilever s=20 mode %d: exact %.6f, rel. error n=16..128 %.2e %.2e %.2e %.2e, order %.2f %.2f\n",
        k + 1, exact[k], err[0][k], err[1][k], err[2][k], err[3][k], p1, p2);
    EXPECT_NEAR(p2, 2.0, 0.1) << "mode " << k + 1;
    EXPECT_LT(err[3][k], 2e-3) << "mode " << k + 1;
  }
}

}  // namespace
}  // namespace slidebeam
