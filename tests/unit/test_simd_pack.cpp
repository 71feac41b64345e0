// Pack4 (core/simd_pack.h): four elements evaluated together must give each lane what
// the double kernel gives its element (docs/theory.md §T-7.4).
#include "core/simd_pack.h"

#include <gtest/gtest.h>

#include "elements/beam_ge2d.h"
#include "tests/support/element_samples.h"

namespace slidebeam {
namespace {

class PackedKernels : public test::ElementSamples {
 protected:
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
  Sliding el[4];
  SlidingElementConstants E[4];
  for (int i = 0; i < 4; ++i) E[i] = (el[i] = sliding()).E;
  for (unsigned omit : {0u, unsigned(kOmitStretchRate | kOmitCoriolis)}) {
    Pack4 PQ[8], PQd[8], PQdd[8], Pr[8];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 8; ++j) {
        PQ[j][i] = el[i].q[j];
        PQd[j][i] = el[i].qd[j];
        PQdd[j][i] = el[i].qdd[j];
      }
    kernels::slidingResidual(packConstants(E), sec, irho, PQ, PQd, PQdd, Pr, omit);
    for (int i = 0; i < 4; ++i) {
      double r[8] = {0, 0, 0, 0, 0, 0, 0, 0}, size = 0;
      kernels::slidingResidual(E[i], sec, irho, el[i].q, el[i].qd, el[i].qdd, r, omit);
      for (double v : r) size = std::max(size, std::abs(v));
      for (int j = 0; j < 8; ++j) expectClose(Pr[j][i], r[j], size);
    }
  }
}

TEST_F(PackedKernels, GeResidualLanesAreTheElementsResiduals) {
  Ge el[4];
  Pack4 q[6], qdd[6], r[6], h, beta, cb, sb;
  for (int i = 0; i < 4; ++i) {
    el[i] = ge();
    h[i] = el[i].h;
    beta[i] = el[i].beta;
    cb[i] = el[i].cb;
    sb[i] = el[i].sb;
    for (int j = 0; j < 6; ++j) {
      q[j][i] = el[i].q[j];
      qdd[j][i] = el[i].qdd[j];
    }
  }
  kernels::geResidual(sec, h, beta, cb, sb, irho, q, qdd, r);
  for (int i = 0; i < 4; ++i) {
    double ri[6] = {0, 0, 0, 0, 0, 0}, size = 0;
    kernels::geResidual(sec, el[i].h, el[i].beta, el[i].cb, el[i].sb, irho, el[i].q, el[i].qdd, ri);
    for (double v : ri) size = std::max(size, std::abs(v));
    for (int j = 0; j < 6; ++j) expectClose(r[j][i], ri[j], size);
  }
}

}  // namespace
}  // namespace slidebeam
