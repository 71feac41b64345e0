// core/sin_cos.h against the C library (docs/theory.md §T-7.4, (T-64)).
#include "core/sin_cos.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/autodiff.h"

namespace slidebeam {
namespace {

// Distance in units of the last place of the C library's value (its ulp, or the ulp of
// 2⁻¹⁰²² for values near zero).
double ulpError(double fast, double ref) {
  const double ulp = std::nextafter(std::abs(ref), std::numeric_limits<double>::infinity()) - std::abs(ref);
  return std::abs(fast - ref) / std::max(ulp, std::numeric_limits<double>::min());
}

class SinCosTest : public ::testing::Test {
 protected:
  // Largest error of sinCos against std::sin / std::cos at x, accumulated.
  void check(double x) {
    double s, c;
    sinCos(x, s, c);
    worst_ = std::max({worst_, ulpError(s, std::sin(x)), ulpError(c, std::cos(x))});
  }
  double worst_ = 0;
};

TEST_F(SinCosTest, WithinTwoUlpOfTheCLibraryOnBeamAngles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-10.0, 10.0);
  for (int i = 0; i < 1000000; ++i) check(angle(rng));
  EXPECT_LE(worst_, 2.0);
}

TEST_F(SinCosTest, WithinTwoUlpUpToTheReductionRange) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-kSinCosRange, kSinCosRange);
  for (int i = 0; i < 200000; ++i) check(angle(rng));
  EXPECT_LE(worst_, 2.0);
}

TEST_F(SinCosTest, SmallAnglesAreExactToTheLastBit) {
  for (double x = 1e-300; x < 1e-3; x *= 3.7) {
    check(x);
    check(-x);
  }
  EXPECT_LE(worst_, 1.0);
}

TEST_F(SinCosTest, NearMultiplesOfHalfPiTheErrorIsThatOfTheThreePartPi) {
  // At x ≈ q π/2 the reduced argument cancels to the last bits of x; π/2 is held to
  // ≈ 10⁻³¹ (P₃'s last place), so the error is ≲ 10⁻³⁰ |q| absolute (plus 2 ulp).
  for (int q = -64; q <= 64; ++q) {
    const double x0 = q * (M_PI / 2);
    for (double x : {x0, std::nextafter(x0, 1e9), std::nextafter(x0, -1e9)}) {
      double s, c;
      sinCos(x, s, c);
      const double allowed = 1e-30 * std::abs(q) + 4.5e-16 * std::max(std::abs(std::sin(x)), 1e-300);
      EXPECT_LE(std::abs(s - std::sin(x)), allowed) << x;
      EXPECT_LE(std::abs(c - std::cos(x)), 1e-30 * std::abs(q) + 4.5e-16 * std::abs(std::cos(x))) << x;
    }
  }
}

TEST_F(SinCosTest, OutsideTheRangeAndNonFiniteArgumentsAreTheCLibrarys) {
  for (double x : {2e5, -3.3e7, 1e300}) {
    double s, c;
    sinCos(x, s, c);
    EXPECT_EQ(s, std::sin(x));
    EXPECT_EQ(c, std::cos(x));
  }
  double s, c;
  sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  sinCos(std::numeric_limits<double>::infinity(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

TEST_F(SinCosTest, AutoDiffDerivativesAreCosAndMinusSin) {
  using S = AD<2>;
  const S x(0.7, Eigen::Vector2d(1.0, -2.0));
  S s, c;
  sinCos(x, s, c);
  EXPECT_DOUBLE_EQ(s.value(), std::sin(0.7));
  EXPECT_DOUBLE_EQ(c.value(), std::cos(0.7));
  EXPECT_DOUBLE_EQ(s.derivatives()(0), std::cos(0.7));
  EXPECT_DOUBLE_EQ(s.derivatives()(1), -2.0 * std::cos(0.7));
  EXPECT_DOUBLE_EQ(c.derivatives()(0), -std::sin(0.7));
  EXPECT_DOUBLE_EQ(c.derivatives()(1), 2.0 * std::sin(0.7));
}

}  // namespace
}  // namespace slidebeam
