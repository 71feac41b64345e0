#include "solvers/time_integrator.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace slidebeam {

// The algebraic system of one step: unknowns x = (q_{n+1}, λ̂), λ = s λ̂ with s = 1/(βh²).
class TimeIntegrator::StepProblem final : public NonlinearProblem {
 public:
  StepProblem(System& sys, const State& s0, const Eigen::VectorXd& a0, double h, double am, double af, double beta,
              double gamma)
      : sys_(sys), s0_(s0), a0_(a0), h_(h), am_(am), af_(af), beta_(beta), gamma_(gamma), x_(s0) {
    x_.t = s0.t + h;
    sys_.applyDriven(x_);
    scale_ = 1.0 / (beta * h * h);
  }
  int size() const override { return sys_.nUnknowns(); }
  int numCoordinates() const override { return sys_.dofs().nFree(); }

  /// Newmark / generalized-α update of rates and accelerations from q_{n+1}.
  void setState(const Eigen::VectorXd& x) {
    const int nf = sys_.dofs().nFree(), nu = sys_.nUnknowns();
    const double h = h_;
    for (int i = 0; i < nf; ++i) {
      const double q0 = s0_.z[i], v0 = s0_.zd[i], qdd0 = s0_.zdd[i], a0 = a0_[i];
      const double q = x[i];
      const double a = (q - q0 - h * v0 - h * h * (0.5 - beta_) * a0) / (beta_ * h * h);
      x_.z[i] = q;
      x_.zd[i] = v0 + h * ((1.0 - gamma_) * a0 + gamma_ * a);
      x_.zdd[i] = ((1.0 - am_) * a + am_ * a0 - af_ * qdd0) / (1.0 - af_);
    }
    for (int i = nf; i < nu; ++i) x_.z[i] = scale_ * x[i];
  }
  Eigen::VectorXd pseudoAcceleration() const {
    const int nf = sys_.dofs().nFree();
    const double h = h_;
    Eigen::VectorXd a(nf);
    for (int i = 0; i < nf; ++i)
      a[i] = (x_.z[i] - s0_.z[i] - h * s0_.zd[i] - h * h * (0.5 - beta_) * a0_[i]) / (beta_ * h * h);
    return a;
  }
  Eigen::VectorXd initialGuess() const {
    const int nf = sys_.dofs().nFree(), nu = sys_.nUnknowns();
    Eigen::VectorXd x(nu);
    for (int i = 0; i < nf; ++i) x[i] = s0_.z[i] + h_ * s0_.zd[i] + 0.5 * h_ * h_ * a0_[i];  // a_{n+1} = a_n
    for (int i = nf; i < nu; ++i) x[i] = s0_.z[i] / scale_;
    return x;
  }
  void residual(const Eigen::VectorXd& x, Eigen::VectorXd& r) override {
    setState(x);
    sys_.residual(x_.eval(), full_);
    const int nf = sys_.dofs().nFree(), nu = sys_.nUnknowns();
    r = full_.head(nu);
    for (int i = nf; i < nu; ++i) r[i] *= scale_;
  }
  const CscMatrix& jacobian(const Eigen::VectorXd& x) override {
    setState(x);
    const double h = h_;
    sys_.jacobian(x_.eval(), {1.0, gamma_ / (beta_ * h), (1.0 - am_) / ((1.0 - af_) * beta_ * h * h)});
    J_ = sys_.matrix();
    const int nf = sys_.dofs().nFree();
    for (int j = 0; j < J_.n; ++j)
      for (int k = J_.colPtr[j]; k < J_.colPtr[j + 1]; ++k) {
        if (j >= nf) J_.values[k] *= scale_;
        if (J_.rowIdx[k] >= nf) J_.values[k] *= scale_;
      }
    return J_;
  }
  const State& state() const { return x_; }
  State& state() { return x_; }

 private:
  System& sys_;
  const State& s0_;
  const Eigen::VectorXd& a0_;
  double h_, am_, af_, beta_, gamma_, scale_;
  State x_;
  Eigen::VectorXd full_;
  CscMatrix J_;
};

TimeIntegrator::TimeIntegrator(System& sys, IntegratorOptions opt)
    : sys_(sys), opt_(opt), newton_(opt.newton, opt.linear) {
  require(opt.dt > 0 && std::isfinite(opt.dt), "TimeIntegrator: dt must be positive");
  require(opt.maxHalvings >= 0, "TimeIntegrator: maxHalvings must be >= 0");
  if (opt.scheme == IntegratorOptions::Scheme::GeneralizedAlpha) {
    require(opt.rhoInf >= 0 && opt.rhoInf <= 1, "TimeIntegrator: rhoInf must be in [0, 1]");
    const double r = opt.rhoInf;
    am_ = (2 * r - 1) / (r + 1);
    af_ = r / (r + 1);
    gamma_ = 0.5 + af_ - am_;
    beta_ = 0.25 * (gamma_ + 0.5) * (gamma_ + 0.5);
  }
}

const IntegratorStats& TimeIntegrator::stats() const {
  stats_.newton = newton_.stats();
  return stats_;
}

void TimeIntegrator::initialize(State& s) {
  sys_.applyDriven(s);
  makeVelocitiesConsistent(sys_, s);
  solveInitialAccelerations(sys_, s, opt_.linear);
  acc_ = s.zdd.head(sys_.dofs().nFree());
  sys_.checkState(s.eval());
}

bool TimeIntegrator::tryStep(State& s, double h, std::string& why) {
  if (h != hCurrent_) {
    newton_.invalidate();  // the iteration matrix depends on h
    hCurrent_ = h;
  }
  StepProblem p(sys_, s, acc_, h, am_, af_, beta_, gamma_);
  Eigen::VectorXd x = p.initialGuess();
  NewtonFailure fail;
  bool ok;
  try {
    ok = newton_.solve(p, x, fail);
  } catch (const SingularMatrix& e) {
    std::ostringstream os;
    os << "singular iteration matrix at t = " << s.t + h;
    if (e.column() >= 0) os << "; unconstrained or massless: " << sys_.dofs().label(e.column());
    throw NumericalError(os.str(), s.t + h);
  }
  if (!ok) {
    std::ostringstream os;
    os << fail.reason << " at t = " << s.t + h << " (h = " << h << "); max |residual| = " << fail.residual;
    if (fail.worstIndex >= 0) os << " at " << sys_.dofs().label(fail.worstIndex);
    why = os.str();
    return false;
  }
  p.setState(x);
  State& n = p.state();
  if (!n.z.allFinite() || !n.zd.allFinite() || !n.zdd.allFinite()) {
    why = "the state is not finite (NaN or Inf) at t = " + std::to_string(s.t + h);
    return false;
  }
  acc_ = p.pseudoAcceleration();
  std::swap(s, n);
  return true;
}

void TimeIntegrator::advance(State& s, double h, int depth) {
  std::string why;
  if (opt_.maxHalvings == 0) {  // no retry: no copy of the state needed
    if (!tryStep(s, h, why)) throw NumericalError(why, s.t + h);
    return;
  }
  const State saved = s;
  const Eigen::VectorXd savedAcc = acc_;
  if (tryStep(s, h, why)) return;
  if (depth >= opt_.maxHalvings) {
    if (opt_.maxHalvings > 0) why += " (after " + std::to_string(depth) + " step halvings)";
    throw NumericalError(why, s.t + h);
  }
  s = saved;
  acc_ = savedAcc;
  ++stats_.halvings;
  advance(s, h / 2, depth + 1);
  advance(s, h / 2, depth + 1);
}

void TimeIntegrator::step(State& s) {
  const double t1 = s.t + opt_.dt;
  advance(s, opt_.dt, 0);
  s.t = t1;  // keep the nominal time grid exact after halvings
  sys_.checkState(s.eval());
  ++stats_.steps;
}

bool TimeIntegrator::run(State& s, double tEnd, const std::function<void(const State&)>& accepted,
                         const std::atomic<bool>* stop) {
  const double t0 = s.t;
  const long n = std::lround(std::floor((tEnd - t0) / opt_.dt + 1e-9));
  for (long k = 1; k <= n; ++k) {
    step(s);
    s.t = t0 + k * opt_.dt;
    if (accepted) accepted(s);
    if (stop && stop->load()) return false;
  }
  return true;
}

}  // namespace slidebeam
