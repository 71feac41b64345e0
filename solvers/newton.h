// Newton's method for the algebraic systems of statics and of each time step, full or
// modified (the iteration matrix is reused, across steps too, until convergence slows;
// where the linear solver has a border, the free boundaries' rows and columns are renewed
// first and alone, docs/theory.md (T-65)).
//
// Errors are measured in the weighted max-norm
//   ‖Δ‖ = max_i |Δ_i| / (atol + rtol |x_i|)   over the coordinate unknowns
// (multipliers follow the coordinates and are not weighted). With a reused matrix the
// iteration contracts linearly with rate θ_k = ‖Δ_k‖/‖Δ_{k-1}‖, and the increment test
// estimates the remaining error as θ/(1−θ)‖Δ_k‖ (Hairer & Wanner, Solving ODEs II,
// §IV.8). The residual is also required to be finite.
//
// Residual and increment together (docs/theory.md (T-57), (T-57a)): each equation i is
// scaled by R_i = Σ_j |J_ij| w_j, the residual that coordinate errors of the tolerated size
// w_j = atol + rtol|x_j| cause in it (a force [N], moment [N m] or constraint row [m], the
// same rule for every component), and ρ = max_i |r_i|/R_i. The error left in an iterate is
// estimated as γρ(1 + η), γ the larger of the samples ‖Δ‖/ρ of the solves made and of γ_J,
// power iteration on W⁻¹J⁻¹diag(R) with each new matrix (the directions the rows hardly
// resist, which the samples miss). An iterate is accepted when that is ≤ residualSafety
// tolerances. The increment test alone accepts only where the residual cannot judge (no
// scale, a residual at its round-off floor) or the increment is below 10⁻³ of a
// tolerance. On a linear problem with a current matrix that is one solve and two residuals
// per step. NewtonStats::iterations counts solves (corrections), residuals evaluations.
//
// An accepted correction that the coordinates cannot represent (x + Δ rounds back to
// x) leaves the residual J·(the lost part) unbalanced: with a stiffness so large that its
// deflection is below the precision of the coordinates (a spring of k = 1e18 under a
// weight) the increment test passes while the force is wrong. Such an iterate is
// rejected when the lost residual exceeds 1e-6 of the force the equation balances
// (theory §T-8.5).
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/sparse_assembler.h"
#include "solvers/linear_solver.h"

namespace slidebeam {

/// What Newton iterates on: x are the nUnknowns Newton unknowns (free Q, then λ).
class NonlinearProblem {
 public:
  virtual ~NonlinearProblem() = default;
  virtual int size() const = 0;
  /// Number of leading coordinate unknowns (the rest are multipliers).
  virtual int numCoordinates() const = 0;
  /// r(x), size() entries.
  virtual void residual(const Eigen::VectorXd& x, Eigen::VectorXd& r) = 0;
  /// Iteration matrix at x (pattern fixed).
  virtual const CscMatrix& jacobian(const Eigen::VectorXd& x) = 0;
  /// Per equation, the sum of the magnitudes of the terms whose sum is r(x) (the force
  /// that the equation balances; System::channelResiduals). Returns false when the
  /// problem cannot tell; Newton then skips its resolution check.
  virtual bool residualScale(const Eigen::VectorXd& x, Eigen::VectorXd& scale) { return false; }
  /// The iteration matrix last assembled, if it is still held (its coordinate block is
  /// what the resolution check multiplies); nullptr skips that check.
  virtual const CscMatrix* lastJacobian() const { return nullptr; }
};

struct NewtonOptions {
  double rtol = 1e-10, atol = 1e-10;  ///< weights of the increment norm [m, rad]
  int maxIterations = 25;
  bool modified = true;  ///< reuse the iteration matrix while it contracts well
  /// Refactor for the next solve once θ exceeds this. Fresh matrices also leave less
  /// iteration error in the accepted state, which improves the next predictor; 0.02 is
  /// the measured optimum of the dynamic spaghetti (docs/performance.md).
  double refreshRate = 0.02;
  /// Accept after the first iteration when (previous θ)·‖Δ₁‖ ≤ 1, as in RADAU5; apt for
  /// time steps, not for load steps (whose first increments vary a lot).
  bool trustPreviousRate = true;
  /// Accept on the residual (T-57a): an iterate whose estimated error is within
  /// residualSafety tolerances, without solving for its increment; the increment test then
  /// accepts alone only where the residual cannot judge. false: the increment test alone.
  bool residualTest = true;
  /// The residual test accepts when its estimate of the error left, γρ(1 + η), is at most
  /// this many tolerances. The estimate is not a strict bound (the kept matrix's J_k⁻¹
  /// stands in for J⁻¹): audited on the shipped models (docs/performance.md, session 14)
  /// the true distance reached 0.66 tolerances at 0.3 and 2.8 at 1.
  double residualSafety = 0.3;
  /// What a new iteration matrix costs, in residual evaluations and back substitutions
  /// (each counted as one): a kept matrix is replaced for the next solve once the steps
  /// it served have spent this much beyond one of each per step (T-67, rent or buy).
  /// 0, the default, turns the rule off (only the rates of (T-66) decide): the ratio
  /// depends on the model, and where the kept matrix is exact the rule buys matrices for
  /// nothing. The dynamic spaghetti sets 12, its matrix (0.3 ms) against its residual
  /// (19.5 µs; set again for the test of (T-57a), docs/performance.md, sessions 12 and 14).
  double matrixCost = 0.0;
  /// Diagnostic (tests, and studies of the convergence test itself): after every accepted
  /// iterate, iterate on to the step's solution with four full Newton iterations on a
  /// separate KLU factorization, and record the distance in tolerances (NewtonStats). It
  /// does not change the iteration; it costs four matrices per step. Also switched on by
  /// the environment variable SLIDEBEAM_AUDIT_NEWTON=1.
  bool auditAcceptance = false;
};

/// The tolerated error of an unknown of value x, w = atol + rtol |x| [m, rad]: the weight of
/// the increment norm (T-35) and of the equation scales (T-57).
inline double toleratedError(const NewtonOptions& o, double x) { return o.atol + o.rtol * std::abs(x); }
/// The same for every entry of an array expression (vectorized).
template <class Derived>
auto toleratedError(const NewtonOptions& o, const Eigen::ArrayBase<Derived>& x) {
  return o.atol + o.rtol * x.abs();
}
/// Whether every entry is finite, as one vectorized sum (0·x is NaN for NaN and ±∞;
/// Eigen's allFinite branches per entry).
inline bool allFinite(const Eigen::VectorXd& v) { return (0.0 * v.array()).sum() == 0.0; }

/// The weighted increment norm (T-35) over the first nq (coordinate) entries; NaN when
/// any entry of dx is not finite.
double incrementNorm(const NewtonOptions& o, const Eigen::VectorXd& dx, const Eigen::VectorXd& x, int nq);

struct NewtonStats {
  long iterations = 0, jacobians = 0, residuals = 0;
  long borderUpdates = 0;  ///< renewals of a kept matrix's border alone (T-65)
  /// With NewtonOptions::auditAcceptance: accepted iterates audited, how many of them were
  /// more than one tolerance from the step's solution, and the largest distance, in the
  /// increment norm (T-35).
  long audited = 0, auditBeyond = 0;
  double auditMax = 0;
};

class NewtonSolver {
 public:
  NewtonSolver(NewtonOptions opt, LinearSolverKind kind);
  /// Solves r(x) = 0 from the initial guess x. Throws ConvergenceError when it does not
  /// converge (x then holds the last iterate; the error's record() says how far it got)
  /// and SingularMatrixError from the factorization. The caller adds the time and the
  /// name of the worst unknown (it knows the model).
  void solve(NonlinearProblem& p, Eigen::VectorXd& x);
  /// Forces a new iteration matrix at the next solve (after a step-size change).
  void invalidate() {
    fresh_ = false;
    haveMatrix_ = false;
  }
  const NewtonStats& stats() const { return stats_; }
  const NewtonOptions& options() const { return opt_; }
  LinearSolver& linear() { return *linear_; }

 private:
  void checkScale(const Eigen::VectorXd& x, const Eigen::VectorXd& x0, int nq, NewtonRecord& fail) const;
  double norm(const Eigen::VectorXd& dx, const Eigen::VectorXd& x, int nq) const;
  void refresh(NonlinearProblem& p, const Eigen::VectorXd& x);
  /// Keeps |J| over the coordinate columns of the iteration matrix for (T-57).
  void equationScales(const CscMatrix& J, int nq);
  /// The dense coordinate rows of J's pattern (free boundaries), for (T-57a); once, with
  /// the symbolic analysis.
  void findDenseRows(const CscMatrix& J, int nq);
  /// ρ = max_i |r_i| / R_i (T-57), with R formed at x after a new matrix or when the
  /// weights w at x differ by more than 10 % from those R was formed with; +∞ before any
  /// matrix or for a residual in a row of zero scale.
  double scaledResidual(const Eigen::VectorXd& r, const Eigen::VectorXd& x);
  /// Forms R of (T-57) at x when it is missing or the weights have moved.
  void formScales(const Eigen::VectorXd& x);
  bool weightsMoved(const Eigen::VectorXd& x) const;
  /// γ_J of (T-57): the largest increment per unit scaled residual that the factorized
  /// matrix gives, estimated at x by power iteration; and g_i, the increment of a unit
  /// scaled residual in each dense row alone (the free boundaries).
  void estimateAmplification(const Eigen::VectorXd& x, int nq);
  /// Σ g_i |r_i|/R_i over the dense rows, for the residual r_ (T-57a).
  double denseResidualError() const;
  /// 8ε max_i terms_i/R_i: the scaled residual that rounding leaves in rows whose terms
  /// have the magnitudes `terms`.
  double floorOf(const Eigen::VectorXd& terms) const;
  /// ρ below which the residual at x is round-off (T-57a), from |J||x| (formed once per scale).
  double roundoffFloor(const Eigen::VectorXd& x);
  /// The same with the residual's own term magnitudes, for a residual that stalled above it.
  double stalledFloor(NonlinearProblem& p, const Eigen::VectorXd& x);
  /// The audit of NewtonOptions::auditAcceptance at the accepted x.
  void auditAccepted(NonlinearProblem& p, const Eigen::VectorXd& x);
  /// Renews the border rows and columns of the kept factorization at x (r_ = r(x)), one
  /// difference quotient of the residual per border unknown (T-65); false when the
  /// solver has no border or the renewed matrix is singular (then it needs a refresh).
  bool renewBorder(NonlinearProblem& p, const Eigen::VectorXd& x);
  /// Applies the accepted increment and throws ConvergenceError when what rounding lost
  /// of it leaves an equation out of balance (see the header comment).
  void applyResolved(NonlinearProblem& p, Eigen::VectorXd& x, NewtonRecord& fail);
  /// Books an accepted solve of a kept matrix: its residual evaluations and back
  /// substitutions since stats_ counted `workBefore` of them, its first increment `first`
  /// and the one after it `following` (measured, or the residual test's estimate); replaces
  /// the matrix for the next solve once the rent paid reaches its cost (T-67).
  void chargeKeptMatrix(long workBefore, double first, double following);
  NewtonOptions opt_;
  std::unique_ptr<LinearSolver> linear_;
  bool analyzed_ = false, haveMatrix_ = false, fresh_ = false, refreshNext_ = false;
  bool borderNext_ = false;        // renew the border at the next solve (it converged too slowly, T-66)
  double eta_ = 1.0;               // contraction estimate carried between solves
  double freshRate_ = 0.0;         // slowest rate of the last fresh matrix that measured one, in its first solve (T-66)
  double gamma_ = 0.0;             // largest ‖Δ‖/ρ seen (T-57), carried between solves
  std::vector<int> denseRows_;     // the dense coordinate rows (T-57a)
  Eigen::VectorXd probe_;          // a dense row's unit residual, then its increment
  std::vector<double> denseGain_;  // g_i of each dense row (T-57a)
  double gammaMatrix_ = 0.0;       // γ_J of the current factorization (T-57)
  double rentPaid_ = 0.0;          // work the kept matrix cost beyond one residual and one solve per step (T-67)
  CscMatrix absJ_;                 // |J| of the current factorization, coordinate columns
  int rows_ = -1;                  // rows of that matrix
  Eigen::VectorXd eqScale_;        // R of (T-57)
  Eigen::VectorXd inverseScale_;   // 1/R (R floored at the smallest normal double)
  Eigen::VectorXd termScale_;      // Σ_j |J_ij||x_j| over the coordinate columns
  double residualFloor_ = -1.0;    // roundoffFloor of the current scale (< 0: not formed yet)
  bool zeroScale_ = false;         // some R_i = 0
  Eigen::VectorXd scaleAt_;        // the coordinates R was formed at
  Eigen::VectorXd scaleMove_;      // 0.1 w/rtol with the weights w it was formed with: the moves that renew it
  NewtonStats stats_;
  Eigen::VectorXd r_, dx_, x0_, lost_, lostResidual_, scale_, rowSums_;
  Eigen::VectorXd xp_, rp_;             // a perturbed iterate and its residual (T-65)
  Eigen::VectorXd powerIn_, powerOut_;  // the power iteration of γ_J, its vector kept between matrices
  bool audit_ = false;
  std::unique_ptr<LinearSolver> auditSolver_;
  Eigen::VectorXd auditX_, auditR_, auditD_;
  std::vector<double> borderCols_;  // the renewed border columns, column-major
  double normJ_ = 0;                // max sampled ‖J‖∞ over the coordinate block
  double forceScale_ = 0;           // the largest term of the last residual scale evaluated
  long normSampled_ = -1;           // stats_.jacobians when it was last sampled
};

}  // namespace slidebeam
