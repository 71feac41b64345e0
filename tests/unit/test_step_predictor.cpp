// The predictor of a time step (docs/theory.md (T-56)): the extrapolations it chooses
// among, and the rule that chooses, on sequences whose best extrapolation is known.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "solvers/step_predictor.h"

namespace slidebeam {
namespace {

Eigen::VectorXd scalar(double v) { return Eigen::VectorXd::Constant(1, v); }

// Σ_k c_k p(−k): the extrapolation applied to samples p(−k) of a function of the time in
// steps, s = (t − t_n)/h; the exact value at t_{n+1} is p(1).
template <class F>
double apply(const StepExtrapolation& e, F p) {
  double v = 0;
  for (int k = 0; k < e.depth; ++k) v += e.weights[k] * p(-k);
  return v;
}

TEST(StepExtrapolations, EachIsExactForThePolynomialsOfItsOrder) {
  // none: −a_n; held: degree 0; linear: degree 1; quadratic: degree 2.
  EXPECT_EQ(apply(kStepExtrapolation[0], [](int) { return 1.0; }), -1.0);
  const int order[kStepExtrapolations] = {-1, 0, 1, 2};
  for (int e = 1; e < kStepExtrapolations; ++e)
    for (int d = 0; d <= order[e]; ++d)
      EXPECT_NEAR(apply(kStepExtrapolation[e], [d](int s) { return std::pow(s, d); }), 1.0, 1e-14)
          << "extrapolation " << e << ", degree " << d;
  // ... and not beyond (else a cheaper one would do).
  EXPECT_GT(std::abs(apply(kStepExtrapolation[2], [](int s) { return double(s * s); }) - 1.0), 0.5);
}

TEST(StepExtrapolations, TheLinearAndQuadraticAreBlindToTheAlternatingMode) {
  // (−1)^k is the parasitic mode of the multipliers (T-33a): extrapolated it would be
  // amplified (2a_n − a_{n−1} = 3a_n, the plain quadratic 7a_n); these predict zero.
  for (int e = 2; e < kStepExtrapolations; ++e)
    EXPECT_NEAR(apply(kStepExtrapolation[e], [](int s) { return s % 2 == 0 ? 1.0 : -1.0; }), 0.0, 1e-14);
}

class StepPredictorTest : public ::testing::Test {
 protected:
  StepPredictorTest() { o_.atol = 1.0, o_.rtol = 0.0; }  // misses in units of the values
  void accept(StepPredictor& p, double a, double lambda = 0.0) {
    Eigen::VectorXd av = scalar(a);
    p.accept(av, scalar(lambda), scalar(0.0), o_);
  }
  static double guessed(const StepPredictor& p, double* lambda = nullptr) {
    Eigen::VectorXd a, l;
    p.guess(a, l);
    if (lambda) *lambda = l[0];
    return a[0];
  }
  NewtonOptions o_;
};

TEST_F(StepPredictorTest, AStartIsNotExtrapolated) {
  StepPredictor p;
  p.start(scalar(3.0), scalar(5.0));
  double lambda = 0;
  EXPECT_EQ(guessed(p, &lambda), -3.0);  // q_n + h v_n for the trapezoidal rule
  EXPECT_EQ(lambda, 5.0);                // held
  EXPECT_EQ(p.acceleration()[0], 3.0);
}

TEST_F(StepPredictorTest, SmoothMotionIsPredictedToThirdOrder) {
  // a(t) = sin t and λ(t) = cos t at steps h: once four steps are known the quadratic is
  // chosen, and its miss falls like h³ (8× per halving).
  double miss[2];
  for (int run = 0; run < 2; ++run) {
    const double h = 0.05 / (1 << run);
    StepPredictor p;
    p.start(scalar(std::sin(0.0)), scalar(std::cos(0.0)));
    for (int n = 1; n <= 6; ++n) accept(p, std::sin(n * h), std::cos(n * h));
    EXPECT_EQ(p.extrapolation(), 3);
    double lambda = 0;
    miss[run] = std::abs(guessed(p, &lambda) - std::sin(7 * h));
    EXPECT_LT(std::abs(lambda - std::cos(7 * h)), 2 * std::pow(h, 3));
  }
  EXPECT_GT(miss[0] / miss[1], 7.0);
  EXPECT_LT(miss[0] / miss[1], 9.0);
}

TEST_F(StepPredictorTest, AnAlternatingSequenceIsNotExtrapolated) {
  StepPredictor p;
  p.start(scalar(1.0), scalar(0.0));
  for (int n = 1; n <= 6; ++n) accept(p, n % 2 == 0 ? 1.0 : -1.0);
  EXPECT_EQ(p.extrapolation(), 0);
  EXPECT_EQ(guessed(p), -1.0);  // a_6 = 1: −a_n predicts a_7 exactly
}

TEST_F(StepPredictorTest, AHigherOrderReplacesALowerOnlyWhereItMissesByAThirdOrLess) {
  // History a = 0, 0, 1: held guesses 1, the linear 1.25. a_{n+1} = 1.25 + m.
  auto choiceFor = [&](double m) {
    StepPredictor p;
    p.start(scalar(0.0), scalar(0.0));
    accept(p, 0.0);
    accept(p, 1.0);
    accept(p, 1.25 + m);
    return p.extrapolation();
  };
  EXPECT_EQ(choiceFor(0.1), 2);   // misses 0.35 and 0.1: below a third
  EXPECT_EQ(choiceFor(0.15), 1);  // misses 0.4 and 0.15: not
}

TEST_F(StepPredictorTest, EqualMissesKeepTheLowerOrder) {
  StepPredictor p;
  p.start(scalar(1.0), scalar(0.0));
  for (int n = 1; n <= 5; ++n) accept(p, 1.0);
  EXPECT_EQ(p.extrapolation(), 1);
}

TEST_F(StepPredictorTest, MultipliersFollowTheChosenExtrapolation) {
  StepPredictor p;
  p.start(scalar(0.0), scalar(2.0));
  accept(p, 0.0, 3.0);
  accept(p, 1.0, 7.0);
  accept(p, 1.35, 11.0);  // chooses the linear extrapolation (previous test)
  ASSERT_EQ(p.extrapolation(), 2);
  double lambda = 0;
  guessed(p, &lambda);
  EXPECT_DOUBLE_EQ(lambda, 1.25 * 11.0 + 0.5 * 7.0 - 0.75 * 3.0);
}

TEST_F(StepPredictorTest, ForgettingDropsThePastSteps) {
  StepPredictor p;
  p.start(scalar(0.0), scalar(0.0));
  for (int n = 1; n <= 6; ++n) accept(p, 0.1 * n * n);
  ASSERT_EQ(p.extrapolation(), 3);
  p.forget();  // a halving or a new step size
  EXPECT_EQ(p.extrapolation(), 0);
  EXPECT_NEAR(guessed(p), -3.6, 1e-12);  // −a_n, a_n kept
  accept(p, 4.9);                        // only none and held are known now
  EXPECT_EQ(p.extrapolation(), 1);
}

TEST_F(StepPredictorTest, NoFreeCoordinatesAreNotJudged) {
  StepPredictor p;
  p.start(Eigen::VectorXd(), scalar(1.0));
  for (int n = 1; n <= 5; ++n) {
    Eigen::VectorXd a;
    p.accept(a, scalar(1.0 + n), Eigen::VectorXd(), o_);
  }
  EXPECT_EQ(p.extrapolation(), 0);
  Eigen::VectorXd a, l;
  p.guess(a, l);
  EXPECT_EQ(a.size(), 0);
  EXPECT_EQ(l[0], 6.0);  // held
}

TEST_F(StepPredictorTest, TheChoiceCanBeLimited) {
  StepPredictor p(2);  // none or held only
  p.start(scalar(0.0), scalar(0.0));
  for (int n = 1; n <= 6; ++n) accept(p, std::sin(0.05 * n));
  EXPECT_EQ(p.extrapolation(), 1);
  EXPECT_THROW(StepPredictor(0), PreconditionError);
  EXPECT_THROW(StepPredictor(kStepExtrapolations + 1), PreconditionError);
}

}  // namespace
}  // namespace slidebeam
