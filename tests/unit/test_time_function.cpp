// Time functions and expressions: derivatives, integrated accelerations, conveniences.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/time_function.h"

namespace slidebeam {
namespace {

TEST(TimeFunction, ExpressionDerivativesByDifferencesAreAccurateForSmoothMotion) {
  ParameterSet p;
  p.set("h0", 0.4);
  ExpressionFunction f("0.5*h0*(1 - cos(pi*t))", p);
  for (double t : {0.1, 0.37, 0.9}) {
    const TimeValue v = f.eval(t);
    EXPECT_NEAR(v.p, 0.2 * (1 - std::cos(M_PI * t)), 1e-15);
    EXPECT_NEAR(v.v, 0.2 * M_PI * std::sin(M_PI * t), 1e-10);
    EXPECT_NEAR(v.a, 0.2 * M_PI * M_PI * std::cos(M_PI * t), 1e-7);
  }
}

TEST(TimeFunction, TheValueAloneIsTheEvaluatedPositionAndRefusedWhereItIs) {
  ParameterSet p;
  ExpressionFunction f("t < 1 ? 0.2*(1 - cos(pi*t)) : 0.4", p), g("sqrt(1 - t)", p);
  for (double t : {0.0, 0.37, 0.999, 1.0, 2.5}) EXPECT_EQ(f.value(t), f.eval(t).p) << t;
  EXPECT_EQ(f(0.37), f.value(0.37));
  EXPECT_THROW(g.value(2.0), NumericalError);  // not finite: an error, never a NaN
  const LinearFunction h(1.0, 2.0);
  EXPECT_EQ(h.value(3.0), 7.0);  // the default: eval's position
}

TEST(TimeFunction, AtTheEndOfItsDomainOneSidedDifferencesAreExactOrRefused) {
  ParameterSet p;
  // sqrt(t)^4 = t² is defined from t = 0 on: at and just after 0 the forward stencils
  // (exact for polynomials of degree 4) give the rates; behind 1 (sqrt(1 - t)^4) the
  // backward ones.
  ExpressionFunction f("sqrt(t)^4", p), g("sqrt(1 - t)^4", p);
  for (double t : {0.0, 1e-4, 1.5e-3}) {
    const TimeValue v = f.eval(t);
    EXPECT_NEAR(v.v, 2 * t, 1e-9) << t;
    EXPECT_NEAR(v.a, 2.0, 1e-6) << t;
    const TimeValue w = g.eval(1.0 - t);
    EXPECT_NEAR(w.v, -2 * t, 1e-9) << t;
    EXPECT_NEAR(w.a, 2.0, 1e-6) << t;
  }
  // sqrt(t) has an infinite rate at 0: refused, not a large finite number.
  ExpressionFunction r("sqrt(t)", p);
  EXPECT_THROW(r.eval(0.0), NumericalError);
  EXPECT_NO_THROW(r.eval(0.5));
}

TEST(TimeFunction, RatesOfAConstantAreRefused) {
  ParameterSet p;
  EXPECT_THROW(ExpressionFunction("2", p, "1"), InputError);
  EXPECT_THROW(ExpressionFunction("2", p, "", "1"), InputError);
}

TEST(TimeFunction, ExplicitDerivativesAreUsedWhenGiven) {
  ExpressionFunction f("t^3", ParameterSet{}, "3*t^2", "6*t");
  const TimeValue v = f.eval(2.0);
  EXPECT_EQ(v.p, 8.0);
  EXPECT_EQ(v.v, 12.0);
  EXPECT_EQ(v.a, 12.0);
}

TEST(TimeFunction, ConstantExpressionHasZeroRates) {
  const TimeValue v = ExpressionFunction("3*pi", ParameterSet{}).eval(1.0);
  EXPECT_NEAR(v.p, 3 * M_PI, 1e-15);
  EXPECT_EQ(v.v, 0.0);
  EXPECT_EQ(v.a, 0.0);
}

// The spaghetti's retrieval: a triangle in acceleration integrates exactly.
TEST(TimeFunction, IntegratedAccelerationIsExactForPiecewiseLinearAcceleration) {
  ParameterSet p;
  p.set("a0", 1.0);
  p.set("T", 2.0);
  IntegratedAcceleration f("t < T/2 ? -2*a0*t/T : (t < T ? -2*a0*(1 - t/T) : 0)", p, 0, 0, 0);
  double t = 0;
  for (int k = 1; k <= 8000; ++k) {
    t = k * 5e-4;
    const TimeValue v = f.eval(t);
    if (k == 2000) {  // t = T/2: ṡ = −a0 T/4, s = −a0 T²/24
      EXPECT_NEAR(v.v, -0.5, 1e-12);
      EXPECT_NEAR(v.p, -1.0 / 6.0, 1e-12);
    }
    if (k == 4000) {  // t = T: ṡ = −a0 T/2, s = −a0 T²/4
      EXPECT_NEAR(v.v, -1.0, 1e-12);
      EXPECT_NEAR(v.p, -1.0, 1e-12);
    }
  }
  EXPECT_NEAR(f.eval(4.0).p, -3.0, 1e-11);
  // Going back in time restarts the integration from t0.
  EXPECT_NEAR(f.eval(1.0).p, -1.0 / 6.0, 1e-12);
}

TEST(Expression, ConveniencesAndParameters) {
  ParameterSet p;
  p.set("T", 2.0);
  Expression e("step(t, 1) + ramp(t, 0, T) + cosramp(t, 0, T) + piecewise(t, 0, 0, 1, 10, 3, 30)", p, {"t"});
  EXPECT_NEAR(e.at(0.5), 0 + 0.25 + 0.5 * (1 - std::cos(M_PI / 4)) + 5, 1e-14);
  EXPECT_NEAR(e.at(2.0), 1 + 1 + 1 + 20, 1e-14);
  EXPECT_NEAR(e.at(5.0), 1 + 1 + 1 + 30, 1e-14);
  EXPECT_NEAR(Expression("ceil(2.1) + floor(2.9) + round(2.5)", p).at(0), 3 + 2 + 3, 0);
}

TEST(Expression, ErrorsNameTheProblem) {
  ParameterSet p;
  p.set("alpha", 1.0);
  try {
    Expression e("alpa*2", p);
    FAIL();
  } catch (const InputError& x) {
    EXPECT_NE(std::string(x.what()).find("unknown name 'alpa' (did you mean 'alpha'?)"), std::string::npos) << x.what();
  }
  EXPECT_THROW(Expression("(1", p), InputError);
  EXPECT_THROW(evaluate("1/0", p), InputError);
  EXPECT_THROW(evaluate("sqrt(-1)", p), InputError);
  EXPECT_THROW(p.set("t", 1.0), InputError);
  EXPECT_THROW(p.set("2x", 1.0), InputError);
}

}  // namespace
}  // namespace slidebeam
