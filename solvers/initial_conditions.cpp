// Consistent initial positions, rates and accelerations (docs/theory.md §T-8.3). Constraint time
// derivatives are taken along the trajectory z(τ) = z + τ ż (+ driven coordinates on
// their functions) by central differences of the constraint rows C(z(τ), t + τ).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "core/errors.h"
#include "solvers/linear_solver.h"
#include "solvers/time_integrator.h"

namespace slidebeam {
namespace {

// C along the trajectory at t + tau; `withAcc` adds ½τ² z̈ for free coordinates.
Eigen::VectorXd constraintsAlong(System& sys, const State& s, double tau, bool withAcc) {
  const DofMap& d = sys.dofs();
  State x = s;
  x.t = s.t + tau;
  for (int i = 0; i < d.nFree(); ++i) x.z[i] = s.z[i] + tau * s.zd[i] + (withAcc ? 0.5 * tau * tau * s.zdd[i] : 0.0);
  sys.applyDriven(x);
  Eigen::VectorXd r;
  sys.residual(x.eval(), r);
  return r.segment(d.nFree(), d.nMult());
}

// The step of the central differences of Ċ [s].
double rateStep(const State& s) { return 1e-6 * std::max(1.0, std::abs(s.t)); }

// Ċ = C_Q Q̇ + C_t at s, by a central difference of the constraint rows along the rates.
Eigen::VectorXd constraintRates(System& sys, const State& s) {
  const double tau = rateStep(s);
  return (constraintsAlong(sys, s, tau, false) - constraintsAlong(sys, s, -tau, false)) / (2 * tau);
}

// The round-off of constraint rows at s, 64ε max(1, ‖Q‖∞) over the free coordinates: a
// violation below it is left alone (and not reported).
double roundOffOfConstraints(const State& s, int nFree) {
  return 64 * std::numeric_limits<double>::epsilon() * std::max(1.0, s.z.head(nFree).lpNorm<Eigen::Infinity>());
}

// [A C_Qᵀ; C_Q 0] at s, factored, with A = stiffness ∂r/∂q + mass ∂r/∂q̈ in the
// coordinate block (the mass matrix of (T-34) for 0 and 1, the metric of (T-34a) for 1
// and 1/(βh²)) and C_Q and the λ columns from ∂r/∂z.
// `what` names the use in the error of a singular one.
std::unique_ptr<LinearSolver> factorSaddlePointMatrix(System& sys, const State& s, LinearSolverKind kind,
                                                      const char* what, double stiffness = 0.0, double mass = 1.0) {
  const DofMap& d = sys.dofs();
  const int nf = d.nFree(), nu = d.nUnknowns();
  sys.jacobian(s.eval(), {stiffness, 0.0, mass});
  const std::vector<double> Jm = sys.matrix().values;
  sys.jacobian(s.eval(), {1.0, 0.0, 0.0});
  CscMatrix A = sys.matrix();
  for (int j = 0; j < nu; ++j)
    for (int k = A.colPtr[j]; k < A.colPtr[j + 1]; ++k) {
      const int i = A.rowIdx[k];
      if (i < nf && j < nf) A.values[k] = Jm[k];
    }
  auto lin = makeLinearSolver(kind);
  try {
    lin->analyze(A);
    lin->factorize(A);
  } catch (const SingularMatrixError& e) {
    std::ostringstream os;
    os << what << ": the mass/constraint matrix is singular";
    if (e.column() >= 0) os << " at " << d.label(e.column());
    os << " (a coordinate without mass or constraint?)";
    throw NumericalError(os.str(), s.t);
  }
  return lin;
}

}  // namespace

void makeVelocitiesConsistent(System& sys, State& s) {
  const DofMap& d = sys.dofs();
  const std::vector<int> P = d.rateFromConstraints();
  if (P.empty() || d.nMult() == 0) return;
  // C_Q restricted to the multiplier rows and the P columns.
  sys.jacobian(s.eval(), {1.0, 0.0, 0.0});
  const CscMatrix& J = sys.matrix();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(d.nMult(), static_cast<int>(P.size()));
  for (std::size_t c = 0; c < P.size(); ++c)
    for (int k = J.colPtr[P[c]]; k < J.colPtr[P[c] + 1]; ++k) {
      const int i = J.rowIdx[k];
      if (d.isMultiplierIndex(i)) A(i - d.nFree(), static_cast<int>(c)) = J.values[k];
    }
  const Eigen::VectorXd b = constraintRates(sys, s);
  const Eigen::VectorXd delta = A.colPivHouseholderQr().solve(-b);
  for (std::size_t c = 0; c < P.size(); ++c) s.zd[P[c]] += delta[static_cast<int>(c)];
}

ConstraintProjection projectPositionsOntoConstraints(System& sys, State& s, LinearSolverKind kind,
                                                     double massCoefficient) {
  const DofMap& d = sys.dofs();
  const int nf = d.nFree(), nm = d.nMult();
  ConstraintProjection p;
  if (nm == 0) return p;
  auto violation = [&](Eigen::VectorXd& c) {
    sys.applyDriven(s);
    Eigen::VectorXd r;
    sys.residual(s.eval(), r);
    c = r.segment(nf, nm);
    int i = 0;
    const double m = c.cwiseAbs().maxCoeff(&i);
    return std::make_pair(m, i);
  };
  Eigen::VectorXd c;
  const auto [c0, i0] = violation(c);
  if (c0 <= roundOffOfConstraints(s, nf)) return p;
  p.violation = c0;
  p.where = d.label(nf + i0);
  // (T-34a): a simplified Newton iteration on C(Q) = 0 with the metric K + c M, at most
  // four corrections, until C no longer halves (its round-off floor) or vanishes. A
  // correction that leaves C larger than it found it (a constraint too nonlinear over the
  // violation) is taken back; the first step then pulls the rest back as before.
  auto lin = factorSaddlePointMatrix(sys, s, kind, "projection onto the constraints", 1.0, massCoefficient);
  Eigen::VectorXd x(d.nUnknowns());
  const Eigen::VectorXd start = s.z.head(nf);
  double prev = c0;
  for (int pass = 0; pass < 4; ++pass) {
    x.head(nf).setZero();
    x.tail(nm) = -c;
    lin->solve(x.data());
    if (!x.allFinite()) throw NumericalError("projection onto the constraints: the correction is not finite", s.t);
    const Eigen::VectorXd before = s.z.head(nf);
    s.z.head(nf) += x.head(nf);
    const double now = violation(c).first;
    if (now > prev) {
      s.z.head(nf) = before;
      sys.applyDriven(s);
      break;
    }
    if (now == 0.0 || now > 0.5 * prev) break;
    prev = now;
  }
  p.correction = (s.z.head(nf) - start).lpNorm<Eigen::Infinity>();
  return p;
}

ConstraintProjection projectVelocitiesOntoConstraints(System& sys, State& s, LinearSolverKind kind) {
  const DofMap& d = sys.dofs();
  const int nf = d.nFree(), nm = d.nMult();
  ConstraintProjection p;
  if (nm == 0) return p;
  const Eigen::VectorXd c = constraintRates(sys, s);
  int i0 = 0;
  const double c0 = c.cwiseAbs().maxCoeff(&i0);
  // Below the central difference's round-off, that of C over its step, Ċ is not resolved.
  if (c0 <= roundOffOfConstraints(s, nf) / rateStep(s)) return p;
  p.violation = c0;
  p.where = d.label(nf + i0);
  // (T-34b): Ċ is linear in Q̇, so one correction with the matrix of (T-34) suffices.
  auto lin = factorSaddlePointMatrix(sys, s, kind, "projection of the velocities onto the constraints");
  Eigen::VectorXd x = Eigen::VectorXd::Zero(d.nUnknowns());
  x.tail(nm) = -c;
  lin->solve(x.data());
  if (!x.allFinite())
    throw NumericalError("projection of the velocities onto the constraints: the correction is not finite", s.t);
  const Eigen::VectorXd before = s.zd.head(nf);
  s.zd.head(nf) += x.head(nf);
  if (constraintRates(sys, s).cwiseAbs().maxCoeff() > c0)
    s.zd.head(nf) = before;  // not linear after all: left to the first step
  p.correction = (s.zd.head(nf) - before).lpNorm<Eigen::Infinity>();
  return p;
}

void solveInitialAccelerations(System& sys, State& s, LinearSolverKind kind) {
  const DofMap& d = sys.dofs();
  const int nf = d.nFree(), nu = d.nUnknowns();
  if (nu == 0) return;
  // Force rows: r0 with zero free accelerations and zero multipliers.
  for (int i = 0; i < nf; ++i) s.zdd[i] = 0.0;
  for (int i = nf; i < nu; ++i) s.z[i] = 0.0;
  Eigen::VectorXd r0;
  sys.residual(s.eval(), r0);
  // Constraint rows: C̈ at zero free accelerations, by a second central difference.
  if (d.nMult() > 0) {
    const double tau = 1e-4 * std::max(1.0, std::abs(s.t));
    const Eigen::VectorXd cp = constraintsAlong(sys, s, tau, false), cm = constraintsAlong(sys, s, -tau, false);
    const Eigen::VectorXd c0 = r0.segment(nf, d.nMult());
    r0.segment(nf, d.nMult()) = (cp - 2.0 * c0 + cm) / (tau * tau);
  }
  auto lin = factorSaddlePointMatrix(sys, s, kind, "consistent initial accelerations");
  Eigen::VectorXd x = -r0.head(nu);
  lin->solve(x.data());
  if (!x.allFinite()) throw NumericalError("consistent initial accelerations are not finite", s.t);
  for (int i = 0; i < nf; ++i) s.zdd[i] = x[i];
  for (int i = nf; i < nu; ++i) s.z[i] = x[i];
}

}  // namespace slidebeam
