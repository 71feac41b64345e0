#include "core/time_function.h"

#include <array>
#include <cmath>
#include <functional>

#include "core/errors.h"

namespace slidebeam {

ExpressionFunction::ExpressionFunction(const std::string& position, const ParameterSet& params,
                                       const std::string& velocity, const std::string& acceleration)
    : p_(position, params, {"t"}) {
  if (!velocity.empty()) v_ = std::make_unique<Expression>(velocity, params, std::vector<std::string>{"t"});
  if (!acceleration.empty()) a_ = std::make_unique<Expression>(acceleration, params, std::vector<std::string>{"t"});
  // Derivatives of a value that does not change would be ignored (the rates of a
  // constant are zero): a contradiction the user must resolve.
  if ((v_ || a_) && !p_.uses(0))
    throw InputError("'" + shortText(position) + "' does not depend on t, so its " +
                     (v_ ? "velocity" : "acceleration") + " cannot be given (it is zero)");
}

namespace {

// First and second derivative at s0 from f(s0 + k·d), k = 0..4 (one-sided 5-point
// stencils; orders h⁴ and h³).
std::array<double, 2> oneSided(const double* f, double d) {
  return {(-25 * f[0] + 48 * f[1] - 36 * f[2] + 16 * f[3] - 3 * f[4]) / (12 * d),
          (35 * f[0] - 104 * f[1] + 114 * f[2] - 56 * f[3] + 11 * f[4]) / (12 * d * d)};
}

}  // namespace

TimeValue ExpressionFunction::eval(double t) const {
  TimeValue r;
  r.p = p_.at(t);
  if (!p_.uses(0)) return r;  // constant in time
  if (v_ && a_) {
    r.v = v_->at(t);
    r.a = a_->at(t);
    return r;
  }
  const double h = 1e-3 * std::max(1.0, std::abs(t));
  double fm2, fm1, fp1, fp2;
  if (p_.finiteAt(t - 2 * h, fm2) && p_.finiteAt(t - h, fm1) && p_.finiteAt(t + h, fp1) &&
      p_.finiteAt(t + 2 * h, fp2)) {
    r.v = v_ ? v_->at(t) : (fm2 - 8 * fm1 + 8 * fp1 - fp2) / (12 * h);
    r.a = a_ ? a_->at(t) : (-fm2 + 16 * fm1 - 30 * r.p + 16 * fp1 - fp2) / (12 * h * h);
    return r;
  }
  // t lies within 2h of the end of the function's domain (sqrt(t) at t = 0): differences
  // on the side where it is defined, trusted only when halving the step confirms them
  // (they do not settle where a derivative is unbounded, as sqrt's rate at 0).
  for (const double side : {1.0, -1.0}) {
    double f[9];
    f[0] = r.p;
    bool defined = true;
    for (int k = 1; k < 9 && defined; ++k) defined = p_.finiteAt(t + side * k * h / 2, f[k]);
    if (!defined) continue;
    const double coarse[5] = {f[0], f[2], f[4], f[6], f[8]};
    const auto dh = oneSided(coarse, side * h), dh2 = oneSided(f, side * h / 2);
    // An unbounded derivative grows as the step shrinks (sqrt(t): h^-1/2); a bounded one
    // settles, if slowly where a higher derivative is unbounded (t^2.5: its acceleration).
    auto grows = [](double coarse, double fine) { return std::abs(fine) > 1.2 * std::abs(coarse) + 1e-9; };
    if (grows(dh[0], dh2[0]) || grows(dh[1], dh2[1]))
      throw NumericalError("'" + shortText(p_.text()) + "' is not defined " + (side > 0 ? "before" : "after") +
                           " t = " + exactNumber(t) + " and its rate or acceleration there is not bounded (one-sided " +
                           "differences grow as the step shrinks); give velocity and acceleration explicitly, or a " +
                           "motion with bounded derivatives");
    r.v = v_ ? v_->at(t) : dh2[0];
    r.a = a_ ? a_->at(t) : dh2[1];
    return r;
  }
  throw NumericalError("'" + shortText(p_.text()) + "' is defined at t = " + exactNumber(t) +
                       " but not on either side of it: no rate can be computed");
}

namespace {

// Adaptive Simpson on [a,b] for a smooth-by-pieces integrand; tolerance absolute. The
// evaluation budget guards against integrands that oscillate faster than any step.
double simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm, double fb,
               double whole, double tol, int depth, long& budget) {
  if ((budget -= 2) < 0)
    throw NumericalError(
        "the acceleration varies too fast to be integrated (more than 200000 evaluations in one step)");
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
  const double diff = left + right - whole;
  if (depth <= 0 || std::abs(diff) <= 15 * tol) return left + right + diff / 15;
  return simpson(f, a, m, fa, flm, fm, left, tol / 2, depth - 1, budget) +
         simpson(f, m, b, fm, frm, fb, right, tol / 2, depth - 1, budget);
}

double integrate(const std::function<double(double)>& f, double a, double b) {
  if (a == b) return 0.0;
  const double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
  const double whole = (b - a) / 6 * (fa + 4 * fm + fb);
  long budget = 200000;
  return simpson(f, a, b, fa, fm, fb, whole, 1e-13, 40, budget);
}

}  // namespace

IntegratedAcceleration::IntegratedAcceleration(const std::string& acceleration, const ParameterSet& params, double t0,
                                               double p0, double v0)
    : IntegratedAcceleration([e = std::make_shared<Expression>(acceleration, params, std::vector<std::string>{"t"})](
                                 double s) { return e->at(s); },
                             t0, p0, v0) {}

IntegratedAcceleration::IntegratedAcceleration(std::function<double(double)> acceleration, double t0, double p0,
                                               double v0)
    : a_(std::move(acceleration)), t0_(t0), p0_(p0), v0_(v0), tc_(t0), pc_(p0), vc_(v0) {}

TimeValue IntegratedAcceleration::eval(double t) const {
  if (t < tc_) {
    tc_ = t0_;
    pc_ = p0_;
    vc_ = v0_;
  }  // restart from the initial state
  const double a0 = tc_;
  const double dv = integrate(a_, a0, t);
  const double dp = integrate([&](double s) { return (t - s) * a_(s); }, a0, t);
  pc_ = pc_ + vc_ * (t - a0) + dp;
  vc_ = vc_ + dv;
  tc_ = t;
  return {pc_, vc_, a_(t)};
}

}  // namespace slidebeam
