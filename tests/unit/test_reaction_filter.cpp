// The filter of constraint forces in time (output/reaction_filter.h, docs/theory.md
// (T-33a)): it removes the modes (−1)^n and n(−1)^n of the trapezoidal rule exactly,
// reproduces a quadratic in time exactly for any step sizes, and passes resolved content.
#include "output/reaction_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

namespace slidebeam {
namespace {

TEST(ReactionFilter, EqualStepsGiveTheDocumentedWeights) {
  const double h = 2.5e-3, t[5] = {1.0, 1.0 - h, 1.0 - 2 * h, 1.0 - 3 * h, 1.0 - 4 * h};
  const std::vector<double> w = ReactionFilter::weights(t);
  const double expected[5] = {11.0 / 16, 12.0 / 16, -6.0 / 16, -4.0 / 16, 3.0 / 16};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(w[k], expected[k], 1e-12) << k;
}

// Irregular steps (a halving among them): the quadratic comes through exactly, and the
// parasitic modes, counted in states, vanish.
TEST(ReactionFilter, RemovesBothModesAndKeepsAQuadraticForAnySteps) {
  const double times[] = {0.0, 0.01, 0.02, 0.025, 0.03, 0.04, 0.05, 0.0625, 0.07};
  const auto smooth = [](double t) { return 3.0 - 2.0 * t + 40.0 * t * t; };
  ReactionFilter f;
  std::vector<double> out;
  for (int n = 0; n < 9; ++n) {
    const double sign = n % 2 ? -1.0 : 1.0;
    f.record(times[n], {smooth(times[n]) + sign * (0.7 + 0.3 * n), smooth(times[n])});
    if (n < 4) {
      EXPECT_FALSE(f.filtered(out)) << n;
      continue;
    }
    ASSERT_TRUE(f.filtered(out));
    EXPECT_NEAR(out[0], smooth(times[n]), 1e-12) << "the modes are left at n = " << n;
    EXPECT_NEAR(out[1], smooth(times[n]), 1e-12) << "the quadratic is changed at n = " << n;
  }
}

TEST(ReactionFilter, AColumnWithAValueThatIsNotFiniteStaysRaw) {
  ReactionFilter f;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int n = 0; n < 5; ++n) f.record(0.1 * n, {n == 1 ? nan : 1.0 + n, 2.0 + (n % 2)});
  std::vector<double> out;
  ASSERT_TRUE(f.filtered(out));
  EXPECT_EQ(out[0], 5.0);  // raw: one of its five values is NaN
  EXPECT_NE(out[1], 2.0);  // filtered: (−1)^n removed
  EXPECT_NEAR(out[1], 2.5, 1e-14);
}

TEST(ReactionFilter, AClearedHistoryStartsAgainAndARepeatedTimeReplaces) {
  ReactionFilter f;
  for (int n = 0; n < 5; ++n) f.record(0.1 * n, {1.0});
  EXPECT_TRUE(f.ready());
  f.clear();
  EXPECT_FALSE(f.ready());
  for (int n = 0; n < 4; ++n) f.record(1.0 + 0.1 * n, {1.0});
  f.record(1.3, {7.0});  // the same time again: replaces, does not add
  EXPECT_FALSE(f.ready());
}

// Resolved content passes: at 20 steps per period (ωh = 0.31) the gain is within 1 %,
// at the Nyquist frequency it is 0 (docs/theory.md (T-33a) gives the curve).
TEST(ReactionFilter, PassesResolvedFrequenciesAndStopsTheNyquistOne) {
  const double t[5] = {0.0, -1.0, -2.0, -3.0, -4.0};
  const std::vector<double> w = ReactionFilter::weights(t);
  const auto gain = [&](double wh) {
    std::complex<double> H = 0;
    for (int k = 0; k < 5; ++k) H += w[k] * std::polar(1.0, -k * wh);
    return std::abs(H);
  };
  EXPECT_NEAR(gain(2 * M_PI / 20), 1.0, 0.01);
  EXPECT_NEAR(gain(M_PI), 0.0, 1e-14);
}

}  // namespace
}  // namespace slidebeam
