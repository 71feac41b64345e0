#include "solvers/time_integrator.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace slidebeam {

void scaleMultiplierBlock(const CscMatrix& J, int nFree, double s, CscMatrix& out) {
  // Assignments into `out`'s storage: no allocation once it has held a matrix this size.
  out.n = J.n;
  out.colPtr = J.colPtr;
  out.rowIdx = J.rowIdx;
  out.values.resize(J.values.size());
  for (int j = 0; j < J.n; ++j) {
    const double cs = j >= nFree ? s : 1.0;
    for (int k = J.colPtr[j]; k < J.colPtr[j + 1]; ++k)
      out.values[k] = J.values[k] * (J.rowIdx[k] >= nFree ? cs * s : cs);
  }
}

// The algebraic system of one step: unknowns x = (q_{n+1}, λ̂), λ = s λ̂ with s = 1/(βh²).
// With the step's known parts p = q_n + h v_n + h²(½−β) a_n, b_v = v_n + h(1−γ) a_n and
// b_q = (α_m a_n − α_f q̈_n)/(1−α_f), an iterate q gives a = (q − p)/(βh²),
// v = b_v + hγ a, q̈ = (1−α_m)/(1−α_f) a + b_q: three fused updates per coordinate.
class TimeIntegrator::StepProblem final : public NonlinearProblem {
 public:
  StepProblem(System& sys, const State& s0, const Eigen::VectorXd& a0, double h, double am, double af, double beta,
              double gamma, State& work, StepBuffers& buffers)
      : sys_(sys),
        nf_(sys.dofs().nFree()),
        nu_(sys.nUnknowns()),
        x_(work),
        p_(buffers.p),
        bv_(buffers.bv),
        bq_(buffers.bq),
        full_(buffers.full),
        J_(buffers.J) {
    x_ = s0;  // same sizes every step: no allocation after the first
    x_.t = s0.t + h;
    sys_.applyDriven(x_);
    scale_ = 1.0 / (beta * h * h);
    ca_ = scale_;
    cv_ = h * gamma;
    cq_ = (1.0 - am) / (1.0 - af);
    kd_ = gamma / (beta * h);
    km_ = (1.0 - am) / ((1.0 - af) * beta * h * h);
    // Array expressions (vectorized; as loops over Eigen vectors, which may alias for all
    // the compiler knows, they ran one entry at a time with a division each).
    const auto z = s0.z.head(nf_).array(), zd = s0.zd.head(nf_).array(), zdd = s0.zdd.head(nf_).array();
    const auto a = a0.head(nf_).array();
    p_ = z + h * zd + (h * h * (0.5 - beta)) * a;
    bv_ = zd + (h * (1.0 - gamma)) * a;
    bq_ = (am * a - af * zdd) * (1.0 / (1.0 - af));
  }
  int size() const override { return nu_; }
  int numCoordinates() const override { return nf_; }

  void setState(const Eigen::VectorXd& x) {
    const auto a = (x.head(nf_).array() - p_) * ca_;  // an expression, evaluated per entry
    x_.z.head(nf_) = x.head(nf_);
    x_.zd.head(nf_).array() = bv_ + cv_ * a;
    x_.zdd.head(nf_).array() = cq_ * a + bq_;
    x_.z.segment(nf_, nu_ - nf_) = scale_ * x.segment(nf_, nu_ - nf_);
  }
  /// Pseudo-accelerations a_{n+1} of the current iterate.
  void pseudoAcceleration(Eigen::VectorXd& a) const {
    a.resize(nf_);
    a = ((x_.z.head(nf_).array() - p_) * ca_).matrix();
  }
  /// The multipliers of the current iterate, unscaled.
  void multipliers(Eigen::VectorXd& lambda) const { lambda = x_.z.segment(nf_, nu_ - nf_); }
  /// Newton's first iterate from the predictor's guess a^(0), λ^(0) (T-56):
  /// q = p + h²β a^(0), the multipliers scaled as unknowns.
  void initialGuess(const Eigen::VectorXd& a, const Eigen::VectorXd& lambda, Eigen::VectorXd& x) const {
    x.resize(nu_);
    x.head(nf_) = (p_ + a.array() / ca_).matrix();
    x.tail(nu_ - nf_) = lambda / scale_;
  }
  void residual(const Eigen::VectorXd& x, Eigen::VectorXd& r) override {
    setState(x);
    sys_.residual(x_.eval(), full_);
    r = full_.head(nu_);
    for (int i = nf_; i < nu_; ++i) r[i] *= scale_;
  }
  bool residualScale(const Eigen::VectorXd& x, Eigen::VectorXd& scale) override {
    setState(x);
    sys_.residualScale(x_.eval(), full_);
    scale = full_.head(nu_);
    scale.tail(nu_ - nf_) *= scale_;
    return true;
  }
  // The system's matrix: its coordinate block is the iteration matrix's (the multiplier
  // rows and columns differ only by scaling), and it outlives this problem.
  const CscMatrix* lastJacobian() const override { return &sys_.matrix(); }
  const CscMatrix& jacobian(const Eigen::VectorXd& x) override {
    setState(x);
    sys_.jacobian(x_.eval(), {1.0, kd_, km_});
    scaleMultiplierBlock(sys_.matrix(), nf_, scale_, J_);
    return J_;
  }
  State& state() { return x_; }

 private:
  System& sys_;
  int nf_, nu_;
  State& x_;
  double scale_, ca_, cv_, cq_, kd_, km_;
  Eigen::ArrayXd &p_, &bv_, &bq_;
  Eigen::VectorXd& full_;
  CscMatrix& J_;  // the scaled iteration matrix, in the integrator's buffers (no allocation per step)
};

TimeIntegrator::TimeIntegrator(System& sys, IntegratorOptions opt)
    : sys_(sys), opt_(opt), predictor_(opt.predictorExtrapolations), newton_(opt.newton, opt.linear) {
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
  projection_ = velocityProjection_ = ConstraintProjection{};
  if (opt_.projectOntoConstraints)
    projection_ = projectPositionsOntoConstraints(sys_, s, opt_.linear, 1.0 / (beta_ * opt_.dt * opt_.dt));
  makeVelocitiesConsistent(sys_, s);
  if (opt_.projectOntoConstraints) velocityProjection_ = projectVelocitiesOntoConstraints(sys_, s, opt_.linear);
  solveInitialAccelerations(sys_, s, opt_.linear);
  const int nf = sys_.dofs().nFree();
  predictor_.start(s.zdd.head(nf), s.z.segment(nf, sys_.nUnknowns() - nf));  // (T-56)
  sys_.checkState(s.eval());
}

void TimeIntegrator::tryStep(State& s, double h) {
  if (h != hCurrent_) {
    newton_.invalidate();  // the iteration matrix depends on h
    hCurrent_ = h;
    predictor_.forget();  // the past steps were of another size
  }
  StepProblem p(sys_, s, predictor_.acceleration(), h, am_, af_, beta_, gamma_, work_, buffers_);
  Eigen::VectorXd& x = guess_;
  predictor_.guess(buffers_.a, buffers_.lambda);
  p.initialGuess(buffers_.a, buffers_.lambda, x);
  try {
    newton_.solve(p, x);
  } catch (const SingularMatrixError& e) {
    // Singular at an iterate of a diverging step, or at every iterate of a model without
    // mass or constraint somewhere: a smaller step tells them apart (when halvings are
    // allowed; the message names the column either way).
    std::ostringstream os;
    os << "singular iteration matrix at t = " << s.t + h;
    if (e.column() >= 0) os << "; unconstrained or massless: " << sys_.dofs().label(e.column());
    NewtonRecord rec;
    rec.worstIndex = e.column();
    throw ConvergenceError(os.str(), rec, s.t + h);
  } catch (const ConvergenceError& e) {
    std::ostringstream os;
    os << e.why() << " at t = " << s.t + h << " (h = " << h << "); max |residual| = " << e.record().residual;
    if (e.record().worstIndex >= 0) os << " at " << sys_.dofs().label(e.record().worstIndex);
    throw ConvergenceError(os.str(), e.record(), s.t + h);
  }
  p.setState(x);
  State& n = p.state();
  if (!allFinite(n.z) || !allFinite(n.zd) || !allFinite(n.zdd)) {
    throw ConvergenceError("the state is not finite (NaN or Inf) at t = " + std::to_string(s.t + h), {}, s.t + h);
  }
  p.pseudoAcceleration(buffers_.a);
  p.multipliers(buffers_.lambda);
  predictor_.accept(buffers_.a, buffers_.lambda, x, opt_.newton);
  std::swap(s, n);
}

void TimeIntegrator::advance(State& s, double h, int depth) {
  // tryStep leaves s and a_n as they were when it throws: the retry starts from them,
  // with no copy of the state per step.
  try {
    tryStep(s, h);
    return;
  } catch (const ConvergenceError& e) {
    if (depth >= opt_.maxHalvings) {
      if (opt_.maxHalvings == 0) throw;
      throw ConvergenceError(std::string(e.what()) + " (after " + std::to_string(depth) + " step halvings)", e.record(),
                             e.time());
    }
  }
  predictor_.forget();  // retry from the predictor that does not extrapolate a_n
  ++stats_.halvings;
  advance(s, h / 2, depth + 1);
  // The first half's end is inside the nominal step: each such point is reported once
  // (the second half ends where its parent's first half or the nominal step ends).
  if (substep_) substep_(s);
  advance(s, h / 2, depth + 1);
}

void TimeIntegrator::step(State& s) { step(s, opt_.dt); }

void TimeIntegrator::step(State& s, double h) {
  const double t1 = s.t + h;
  try {
    advance(s, h, 0);
  } catch (const NumericalError& e) {  // e.g. a time function that is not finite at t1
    if (std::isnan(e.time())) throw NumericalError(e.what(), t1);
    throw;
  }
  s.t = t1;  // keep the nominal time grid exact after halvings
  sys_.checkState(s.eval());
  ++stats_.steps;
}

bool TimeIntegrator::run(State& s, double tEnd, const std::function<void(const State&)>& accepted,
                         const std::atomic<bool>* stop, const std::function<bool(const State&)>& pause) {
  const double t0 = s.t;
  const long n = std::lround(std::floor((tEnd - t0) / opt_.dt + 1e-9));
  for (long k = 1; k <= n; ++k) {
    step(s);
    s.t = t0 + k * opt_.dt;
    if (accepted) accepted(s);
    if (stop && stop->load()) return false;
    if (pause && tEnd - s.t > 1e-9 * opt_.dt && pause(s)) return true;
  }
  // When tEnd is not reached in whole steps, a last, shorter step lands on it.
  const double rest = tEnd - s.t;
  if (rest > 1e-9 * opt_.dt) {
    step(s, rest);
    s.t = tEnd;
    if (accepted) accepted(s);
  }
  return true;
}

}  // namespace slidebeam
