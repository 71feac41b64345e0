#include "solvers/path_following.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace slidebeam {
namespace {

using Vec = Eigen::VectorXd;

double dotq(const Vec& a, const Vec& b, int nq) { return a.head(nq).dot(b.head(nq)); }

// The vertex of the parabola through three (s, λ) points: the limit load between them.
double parabolaPeak(const double s[3], const double l[3]) {
  const double d1 = (l[1] - l[0]) / (s[1] - s[0]), d2 = (l[2] - l[1]) / (s[2] - s[1]);
  const double a = (d2 - d1) / (s[2] - s[0]);
  if (!(std::abs(a) > 0)) return std::max({l[0], l[1], l[2]});
  const double b = d1 - a * (s[0] + s[1]);
  const double sv = std::clamp(-b / (2 * a), s[0], s[2]);
  return l[0] + d1 * (sv - s[0]) + a * (sv - s[0]) * (sv - s[1]);
}

}  // namespace

// One increment: the corrector iterations on (x, λ) with one extra equation, which the
// rule turns into δλ from the two solves δr = −K⁻¹r and δf = −K⁻¹ ∂r/∂λ (theory (T-50)–(T-52)).
class PathFollower::Increment {
 public:
  using Rule = std::function<bool(const Vec& dr, const Vec& df, double& dl)>;
  Increment(PathFollower& pf, State& s) : pf_(pf), s_(s), nu_(pf.sys_.nUnknowns()), nq_(pf.sys_.dofs().nFree()) {}

  void setLambda(double l) {
    s_.loadFactor = l;
    pf_.sys_.applyDriven(s_);
    s_.zd.setZero();
    s_.zdd.setZero();
  }
  Vec residual() {
    pf_.sys_.residual(s_.eval(), full_);
    return full_.head(nu_);
  }
  // Factorizes K at s; returns false when it is singular.
  bool factorize() {
    pf_.sys_.jacobian(s_.eval(), {1.0, 0.0, 0.0});
    try {
      if (!pf_.analyzed_) {
        pf_.lin_->analyze(pf_.sys_.matrix());
        pf_.analyzed_ = true;
      }
      pf_.lin_->factorize(pf_.sys_.matrix());
    } catch (const SingularMatrixError&) {
      return false;
    }
    ++pf_.stats_.jacobians;
    return true;
  }
  Vec solve(Vec b) {
    pf_.lin_->solve(b.data());
    return b;
  }
  // ∂r/∂λ by a central difference (exact for loads linear in λ; controlled
  // prescriptions enter the residual through the driven coordinates).
  Vec dResidualdLambda() {
    const double l = s_.loadFactor, h = 1e-6 * std::max(1.0, std::abs(l));
    setLambda(l + h);
    const Vec rp = residual();
    setLambda(l - h);
    const Vec rm = residual();
    setLambda(l);
    return (rp - rm) / (2 * h);
  }
  // The probe's derivative along v (central difference, a step of 1e-7 of the state).
  double probeDerivative(const PathProbe& p, const Vec& v) {
    const double vmax = v.head(nq_).cwiseAbs().maxCoeff();
    if (!(vmax > 0)) return 0.0;
    const double eps = 1e-7 * (1.0 + s_.z.head(nq_).cwiseAbs().maxCoeff()) / vmax;
    const Vec z0 = s_.z;
    s_.z.head(nu_) += eps * v;
    pf_.sys_.applyDriven(s_);
    const double a = p.value(s_);
    s_.z = z0;
    s_.z.head(nu_) -= eps * v;
    pf_.sys_.applyDriven(s_);
    const double b = p.value(s_);
    s_.z = z0;
    pf_.sys_.applyDriven(s_);
    return (a - b) / (2 * eps);
  }
  // The tangent δf = −K⁻¹ ∂r/∂λ at s (a converged state).
  bool tangent(Vec& t) {
    if (!factorize()) return false;
    t = solve(-dResidualdLambda());
    return t.allFinite();
  }
  // Newton on (x, λ) from x = x_n + Δx, λ = λ_n + Δλ; on success s holds the new state.
  bool correct(Vec& dx, double& dl, const Rule& rule, int& iterations) {
    const Vec xn = s_.z.head(nu_);
    const double ln = s_.loadFactor;
    const NewtonOptions& o = pf_.opt_.newton;
    for (int k = 1; k <= o.maxIterations; ++k) {
      s_.z.head(nu_) = xn + dx;
      setLambda(ln + dl);
      const Vec r = residual();
      if (!r.allFinite() || !factorize()) break;
      const Vec dr = solve(-r), df = solve(-dResidualdLambda());
      double ddl = 0;
      if (!dr.allFinite() || !df.allFinite() || !rule(dr, df, ddl) || !std::isfinite(ddl)) break;
      const Vec d = dr + ddl * df;
      dx += d;
      dl += ddl;
      ++pf_.stats_.iterations;
      // (T-35) on the coordinates, and λ.
      const double norm = std::max(incrementNorm(o, d, xn + dx, nq_), std::abs(ddl) / toleratedError(o, ln + dl));
      if (norm <= 1.0) {
        s_.z.head(nu_) = xn + dx;
        setLambda(ln + dl);
        if (residual().allFinite() && s_.z.allFinite()) {
          iterations = k;
          return true;
        }
        break;
      }
    }
    s_.z.head(nu_) = xn;  // back to the converged state
    setLambda(ln);
    return false;
  }
  int nq() const { return nq_; }

 private:
  PathFollower& pf_;
  State& s_;
  int nu_, nq_;
  Vec full_;
};

PathFollower::PathFollower(System& sys, PathOptions opt)
    : sys_(sys), opt_(std::move(opt)), lin_(makeLinearSolver(opt_.linear)) {
  require(opt_.firstStep != 0 && std::isfinite(opt_.firstStep), "PathFollower: firstStep must be finite and non-zero");
  require(opt_.method != PathOptions::Method::Displacement || opt_.control,
          "PathFollower: displacement control needs a probe");
}

bool PathFollower::run(State& s, const std::function<void(const State&)>& accepted, const std::atomic<bool>* stop) {
  const bool arc = opt_.method == PathOptions::Method::ArcLength;
  const double psi2 = arc && opt_.spherical ? opt_.psi * opt_.psi : 0.0;
  Increment inc(*this, s);
  const int nq = inc.nq();
  inc.setLambda(s.loadFactor);
  stats_.lambda = s.loadFactor;
  Vec prevDx = Vec::Zero(sys_.nUnknowns());
  double prevDl = 0;
  double step = std::abs(opt_.firstStep);  // Δs (arc length) or |Δp| (displacement control)
  double minStep = 0, maxStep = 0;
  const double dir0 = opt_.firstStep > 0 ? 1.0 : -1.0;
  double probeDir = dir0;  // displacement control: the direction the probe moves in
  bool first = true;
  double pathS[3] = {0, 0, 0}, pathL[3] = {s.loadFactor, s.loadFactor, s.loadFactor};
  int detSign = 0;
  bool pendingSignChange = false;
  PathEvent pendingEvent;
  auto fail = [&](const std::string& why) {
    std::ostringstream os;
    os.precision(10);
    os << "path following: " << why << " after " << stats_.increments << " increments at load factor " << s.loadFactor
       << ", path length " << stats_.pathLength;
    throw NumericalError(os.str(), s.t);
  };
  while (true) {
    if (stats_.increments >= opt_.maxIncrements) {
      if (pendingSignChange) stats_.events.push_back(pendingEvent);
      stats_.stopReason = "maxIncrements reached";
      return true;
    }
    Vec t;
    if (!inc.tangent(t))
      fail("the stiffness matrix is singular at a converged state (a bifurcation point hit exactly?)");
    if (first) {
      if (arc) step = std::abs(opt_.firstStep) * std::sqrt(dotq(t, t, nq) + psi2);
      minStep = step * opt_.minStepRatio;
      maxStep = step * opt_.maxStepRatio;
    }
    // Direction along the path: the first follows the sign of firstStep; then the angle
    // with the previous increment (theory (T-53)).
    Vec dx;
    double dl = 0;
    int iterations = 0;
    bool ok = false;
    // The increment's start, for the controlled value and the stop probe.
    const double p0 = opt_.control ? opt_.control.value(s) : 0.0;
    const double stop0 = opt_.stopProbe ? opt_.stopProbe.value(s) : 0.0;
    const double l0 = s.loadFactor;
    const double sign = first ? dir0 : (dotq(t, prevDx, nq) + psi2 * prevDl >= 0 ? 1.0 : -1.0);
    const double dp = arc ? 0.0 : inc.probeDerivative(opt_.control, t);
    if (!arc && !(std::abs(dp) > 0))
      fail("the controlled value " + opt_.control.name + " does not respond to the load");
    while (!ok) {
      if (arc) {
        const double dl0 = sign * step / std::sqrt(dotq(t, t, nq) + psi2);
        dx = dl0 * t;
        dl = dl0;
        const double ds = step;
        ok = inc.correct(
            dx, dl,
            [&](const Vec& dr, const Vec& df, double& ddl) {
              const Vec u = dx + dr;
              const double a = dotq(df, df, nq) + psi2, b = 2 * (dotq(df, u, nq) + psi2 * dl),
                           c = dotq(u, u, nq) + psi2 * dl * dl - ds * ds;
              const double disc = b * b - 4 * a * c;
              if (disc < 0 || !(a > 0)) return false;
              const double r1 = (-b + std::sqrt(disc)) / (2 * a), r2 = (-b - std::sqrt(disc)) / (2 * a);
              // The root whose new increment is closest in angle to the current one.
              auto cosine = [&](double x) { return dotq(u + x * df, dx, nq) + psi2 * (dl + x) * dl; };
              ddl = cosine(r1) >= cosine(r2) ? r1 : r2;
              return true;
            },
            iterations);
      } else {
        // Displacement control: the probe advances by ±step (the direction in which it
        // moved before, or the sign of firstStep).
        const double target = p0 + probeDir * step;
        dl = (target - p0) / dp;
        dx = dl * t;
        ok = inc.correct(
            dx, dl,
            [&](const Vec& dr, const Vec& df, double& ddl) {
              const double g = opt_.control.value(s) - target;
              const double a = inc.probeDerivative(opt_.control, df);
              if (!(std::abs(a) > 0)) return false;
              ddl = -(g + inc.probeDerivative(opt_.control, dr)) / a;
              return true;
            },
            iterations);
      }
      if (!ok) {
        step *= 0.5;
        ++stats_.bisections;
        if (step < minStep) fail("an increment did not converge down to the smallest step");
      }
    }
    ++stats_.increments;
    if (!arc) probeDir = opt_.control.value(s) >= p0 ? 1.0 : -1.0;
    const double length = std::sqrt(dotq(dx, dx, nq) + psi2 * dl * dl);
    stats_.pathLength += length;
    stats_.lambda = s.loadFactor;
    pathS[0] = pathS[1], pathS[1] = pathS[2], pathS[2] = stats_.pathLength;
    pathL[0] = pathL[1], pathL[1] = pathL[2], pathL[2] = s.loadFactor;
    // Critical points (theory §T-13.3): λ turning back is a limit point; det K changing
    // sign without λ turning in the same or the next increment is a bifurcation (the
    // determinant may flip one increment before the turn of λ is seen).
    const bool turned = !first && prevDl * dl < 0;
    if (turned) stats_.events.push_back({"limit", stats_.increments, parabolaPeak(pathS, pathL), pathS[1]});
    if (pendingSignChange && !turned) stats_.events.push_back(pendingEvent);
    pendingSignChange = false;
    if (opt_.detectCritical) {
      inc.factorize();
      const int sgn = lin_->determinantSign();
      if (detSign != 0 && sgn != detSign && !turned) {
        pendingSignChange = true;
        pendingEvent = {"bifurcation", stats_.increments, s.loadFactor, stats_.pathLength};
      }
      detSign = sgn;
    }
    // Stop criteria met during this increment: land on them exactly.
    // g0 and g1: the stop quantity at the increment's start and end.
    auto landOn = [&](double g0, double g1, const char* reason, bool loadTarget, double target) {
      // Back along this increment by the secant, then a corrector at the target.
      const Vec x1 = s.z.head(sys_.nUnknowns());
      const double l1 = s.loadFactor;
      const double frac = (target - g0) / (g1 - g0);
      s.z.head(sys_.nUnknowns()) = x1 - dx;
      inc.setLambda(l1 - dl);
      Vec dx2 = frac * dx;
      double dl2 = frac * dl;
      int it = 0;
      const bool landed = inc.correct(
          dx2, dl2,
          [&](const Vec& dr, const Vec& df, double& ddl) {
            if (loadTarget) {
              ddl = target - s.loadFactor;
              return true;
            }
            const double a = inc.probeDerivative(opt_.stopProbe, df);
            if (!(std::abs(a) > 0)) return false;
            ddl = -(opt_.stopProbe.value(s) - target + inc.probeDerivative(opt_.stopProbe, dr)) / a;
            return true;
          },
          it);
      if (!landed) {  // keep the increment as it converged
        s.z.head(sys_.nUnknowns()) = x1;
        inc.setLambda(l1);
      }
      stats_.lambda = s.loadFactor;
      stats_.stopReason = reason;
    };
    bool done = false;
    if (s.loadFactor >= opt_.lambdaMax && l0 < opt_.lambdaMax) {
      landOn(l0, s.loadFactor, "lambdaMax reached", true, opt_.lambdaMax);
      done = true;
    } else if (s.loadFactor <= opt_.lambdaMin && l0 > opt_.lambdaMin) {
      landOn(l0, s.loadFactor, "lambdaMin reached", true, opt_.lambdaMin);
      done = true;
    } else if (opt_.stopProbe) {
      const double v = opt_.stopProbe.value(s);
      if ((stop0 - opt_.stopValue) * (v - opt_.stopValue) <= 0 && v != stop0) {
        landOn(stop0, v, "stop value reached", false, opt_.stopValue);
        done = true;
      }
    }
    if (!done && stats_.pathLength >= opt_.maxPathLength) {
      stats_.stopReason = "maxPathLength reached";
      done = true;
    }
    accepted(s);
    if (done) {
      if (pendingSignChange) stats_.events.push_back(pendingEvent);
      return true;
    }
    if (stop && stop->load()) return false;
    prevDx = dx;
    prevDl = dl;
    first = false;
    step = std::clamp(step * std::clamp(std::sqrt(double(opt_.desiredIterations) / std::max(1, iterations)), 0.5, 2.0),
                      minStep, maxStep);
  }
}

}  // namespace slidebeam
