// The axial rod (docs/theory.md §T-11.1) with BeamGE2D elements against its exact modal
// solution, and the trapezoidal rule's energy balance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/support/axial_rod_exact.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

TEST(AxialRodGebt, TipAgainstExactSolutionAtN256) {
  const auto c = test::runModel("models/paper/axial_rod_gebt.xml", {{"n", "256"}});
  const auto t = c.col("t"), u = c.col("tip.u1");
  ASSERT_EQ(t.size(), 2001u);
  test::AxialRod exact;
  double emax = 0, e2 = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double e = u[i] - exact.u(2.0, t[i]);
    emax = std::max(emax, std::abs(e));
    e2 += e * e;
  }
  const double rms = std::sqrt(e2 / t.size());
  std::printf("[table] axial rod GEBT n=256: tip error max %.3e rms %.3e\n", emax, rms);
  EXPECT_LE(emax, 1.5e-3);
  EXPECT_LE(rms, 2e-4);
}

TEST(AxialRodGebt, TrapezoidalRuleConservesEnergyOfTheLinearRod) {
  // For a linear model the trapezoidal rule conserves T + W_int − W_ext exactly; what
  // remains is round-off accumulated over 2000 steps (about 1e-13 of the energy here).
  const auto c = test::runModel("models/paper/axial_rod_gebt.xml", {{"n", "64"}});
  const auto bal = c.col("energy.balance"), work = c.col("energy.work_load");
  double emax = 0, scale = 0;
  for (std::size_t i = 0; i < bal.size(); ++i) {
    emax = std::max(emax, std::abs(bal[i]));
    scale = std::max(scale, std::abs(work[i]));
  }
  EXPECT_GT(scale, 0.5);
  EXPECT_LT(emax / scale, 1e-10);
}

TEST(AxialRodGebt, ExactSolutionIsConsistent) {
  // The reference itself: at rest and undeformed at t = 0, static deflection as mean.
  test::AxialRod r;
  EXPECT_NEAR(r.u(2.0, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(r.u(1.0, 0.0), 0.0, 1e-9);
  // The period of the fundamental mode is 4L/c; the tip response repeats.
  const double T = 4 * r.L / std::sqrt(r.EA / r.rhoA);
  EXPECT_NEAR(r.u(2.0, 0.3), r.u(2.0, 0.3 + T), 1e-9);
}

}  // namespace
}  // namespace slidebeam
