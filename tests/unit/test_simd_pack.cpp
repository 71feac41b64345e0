// Pack4 (core/simd_pack.h): four elements evaluated together must give each lane what
// the double kernel gives its element (docs/theory.md §T-7.4).
#include "core/simd_pack.h"

#include <gtest/gtest.h>

#include <random>

#include "elements/beam_ge2d.h"
#include "elements/sliding_element.h"

namespace slidebeam {
namespace {

class PackedKernels : public ::testing::Test {
 protected:
  BeamSection sec{2.0e6, 8.333e5, 6.667e3, 200.0, 0.6667};
  double irho[3] = {200.0, 200.0, 0.6667};
  std::mt19937 gen{17};
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  // |a − b| against the size of the residual's entries.
  static void expectClose(double packed, double scalar, double size) {
    EXPECT_LE(std::abs(packed - scalar), 1e-14 * size) << packed << " vs " << scalar;
  }
};

TEST_F(PackedKernels, SinCosLanesAreTheScalarResultBitForBit) {
  for (int k = 0; k < 10000; ++k) {
    Pack4 x, s, c;
    for (int i = 0; i < 4; ++i) x[i] = u(-50.0, 50.0);
    if (k % 100 == 0) x[k % 4] = 3e5 * (k % 3 ? 1 : -1);  // one lane beyond the range
    sinCos(x, s, c);
    for (int i = 0; i < 4; ++i) {
      double si, ci;
      sinCos(x[i], si, ci);
      ASSERT_EQ(s[i], si) << x[i];
      ASSERT_EQ(c[i], ci) << x[i];
    }
  }
}

TEST_F(PackedKernels, SlidingResidualLanesAreTheElementsResiduals) {
  // Four elements of different lengths in different domains, moving boundaries.
  SlidingElementConstants E[4];
  double Q[4][8], Qd[4][8], Qdd[4][8];
  for (int i = 0; i < 4; ++i) {
    const double xi0 = u(0.0, 1.0), xi1 = xi0 + u(1.0, 5.0), xa = u(xi0, xi1 - 0.1);
    E[i] = SlidingElementConstants::make(xa, xa + u(0.01, 0.1), xi0, xi1);
    for (int j = 0; j < 6; ++j) {
      Q[i][j] = u(-0.2, 0.2);
      Qd[i][j] = u(-1, 1);
      Qdd[i][j] = u(-1, 1);
    }
    Q[i][6] = xi1 + u(-0.3, 0.3);
    Q[i][7] = xi0 + u(-0.05, 0.05);
    for (int j = 6; j < 8; ++j) {
      Qd[i][j] = u(-1, 1);
      Qdd[i][j] = u(-1, 1);
    }
  }
  for (unsigned omit : {0u, unsigned(kOmitStretchRate | kOmitCoriolis)}) {
    Pack4 PQ[8], PQd[8], PQdd[8], Pr[8];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 8; ++j) {
        PQ[j][i] = Q[i][j];
        PQd[j][i] = Qd[i][j];
        PQdd[j][i] = Qdd[i][j];
      }
    kernels::slidingResidual(packConstants(E), sec, irho, PQ, PQd, PQdd, Pr, omit);
    for (int i = 0; i < 4; ++i) {
      double r[8] = {0, 0, 0, 0, 0, 0, 0, 0}, size = 0;
      kernels::slidingResidual(E[i], sec, irho, Q[i], Qd[i], Qdd[i], r, omit);
      for (double v : r) size = std::max(size, std::abs(v));
      for (int j = 0; j < 8; ++j) expectClose(Pr[j][i], r[j], size);
    }
  }
}

TEST_F(PackedKernels, GeResidualLanesAreTheElementsResiduals) {
  Pack4 q[6], qdd[6], r[6], h, beta, cb, sb;
  for (int i = 0; i < 4; ++i) {
    h[i] = u(0.005, 0.2);
    beta[i] = u(-3.0, 3.0);
    cb[i] = std::cos(beta[i]);
    sb[i] = std::sin(beta[i]);
    for (int j = 0; j < 6; ++j) {
      q[j][i] = u(-0.3, 0.3);
      qdd[j][i] = u(-5, 5);
    }
  }
  kernels::geResidual(sec, h, beta, cb, sb, irho, q, qdd, r);
  for (int i = 0; i < 4; ++i) {
    double qi[6], qddi[6], ri[6] = {0, 0, 0, 0, 0, 0}, size = 0;
    for (int j = 0; j < 6; ++j) {
      qi[j] = q[j][i];
      qddi[j] = qdd[j][i];
    }
    kernels::geResidual(sec, h[i], beta[i], cb[i], sb[i], irho, qi, qddi, ri);
    for (double v : ri) size = std::max(size, std::abs(v));
    for (int j = 0; j < 6; ++j) expectClose(r[j][i], ri[j], size);
  }
}

}  // namespace
}  // namespace slidebeam
