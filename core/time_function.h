// Functions of time with their first two derivatives, used for prescribed motion,
// kinematic domain boundaries and load scaling.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "core/expression.h"

namespace slidebeam {

/// Value [unit], rate [unit/s] and acceleration [unit/s^2] of a function of time.
struct TimeValue {
  double p = 0, v = 0, a = 0;
};

class TimeFunction {
 public:
  virtual ~TimeFunction() = default;
  /// Evaluates at time `t` [s]. Throws InputError if the result is not finite.
  virtual TimeValue eval(double t) const = 0;
  /// The value alone at `t` (constraint rows evaluated every Newton iteration need no
  /// rates; an expression then skips the four evaluations of its finite differences).
  virtual double value(double t) const { return eval(t).p; }
  double operator()(double t) const { return value(t); }
};

using TimeFunctionPtr = std::shared_ptr<const TimeFunction>;

/// p(t) = c.
class ConstantFunction final : public TimeFunction {
 public:
  explicit ConstantFunction(double c) : c_(c) {}
  TimeValue eval(double) const override { return {c_, 0, 0}; }

 private:
  double c_;
};

/// p(t) = p0 + v t.
class LinearFunction final : public TimeFunction {
 public:
  LinearFunction(double p0, double v) : p0_(p0), v_(v) {}
  TimeValue eval(double t) const override { return {p0_ + v_ * t, v_, 0}; }

 private:
  double p0_, v_;
};

/// p(t) given by a C++ callable returning value, rate and acceleration (the C++ API's
/// counterpart of ExpressionFunction with explicit derivatives).
class CallableFunction final : public TimeFunction {
 public:
  explicit CallableFunction(std::function<TimeValue(double)> f) : f_(std::move(f)) {}
  TimeValue eval(double t) const override { return f_(t); }

 private:
  std::function<TimeValue(double)> f_;
};

/// A time function from a callable, for the C++ API: timeFunction([](double t) {
/// return TimeValue{p, v, a}; }).
inline TimeFunctionPtr timeFunction(std::function<TimeValue(double)> f) {
  return std::make_shared<CallableFunction>(std::move(f));
}

/// p(t) given as an expression of `t`. Derivatives come from explicit `velocity` and
/// `acceleration` expressions when given, otherwise from 5-point central differences
/// with step 1e-3·max(1,|t|) (4th order: exact to ~1e-10 for smooth motions; at a kink
/// the difference returns the mean of the one-sided values, so give derivatives
/// explicitly for non-smooth motions). Within 2h of an end of the expression's domain
/// (sqrt(t) near 0) one-sided differences are used and checked by halving the step: a
/// rate that does not settle there (unbounded) is a NumericalError, never a number.
/// Throws InputError when velocity or acceleration is given for a constant value.
class ExpressionFunction final : public TimeFunction {
 public:
  ExpressionFunction(const std::string& position, const ParameterSet& params, const std::string& velocity = "",
                     const std::string& acceleration = "");
  TimeValue eval(double t) const override;
  double value(double t) const override { return p_.at(t); }

 private:
  Expression p_;
  std::unique_ptr<Expression> v_, a_;
};

/// p(t) defined by its acceleration a(t) (an expression of `t`), with p(t0) = p0 and
/// v(t0) = v0: v(t) = v0 + ∫a, p(t) = p0 + v0 (t-t0) + ∫(t-τ) a(τ) dτ (Cauchy's formula).
/// Integrated incrementally from the last evaluation with adaptive Simpson quadrature
/// (tolerance 1e-13), so a piecewise-polynomial acceleration is integrated to round-off.
class IntegratedAcceleration final : public TimeFunction {
 public:
  IntegratedAcceleration(const std::string& acceleration, const ParameterSet& params, double t0, double p0, double v0);
  /// The same for an acceleration given as a C++ callable a(t) [unit/s²].
  IntegratedAcceleration(std::function<double(double)> acceleration, double t0, double p0, double v0);
  TimeValue eval(double t) const override;

 private:
  std::function<double(double)> a_;
  double t0_, p0_, v0_;
  mutable double tc_, pc_, vc_;  // cached state at the last evaluation time
};

}  // namespace slidebeam
