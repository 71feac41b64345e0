// Implicit time integration of the index-3 DAE  r(Q, Q̇, Q̈, λ, t) = 0, C(Q, t) = 0.
//
// One scheme family: generalized-α for constrained systems in the Arnold–Brüls form
// (Multibody Syst. Dyn. 18, 2007), with pseudo-accelerations a:
//   (1−α_m) a_{n+1} + α_m a_n = (1−α_f) q̈_{n+1} + α_f q̈_n
//   q_{n+1} = q_n + h v_n + h²(½−β) a_n + h²β a_{n+1},  v_{n+1} = v_n + h(1−γ) a_n + hγ a_{n+1}
// and equilibrium and constraints enforced exactly at t_{n+1}. α_m = α_f = 0, β = ¼,
// γ = ½ is the trapezoidal rule (Newmark's average acceleration) of the paper.
// Constraint rows and multipliers are scaled by 1/(βh²) for conditioning (Bottasso,
// Bauchau & Cardona 2007); results are unchanged by it.
// The predictor of each step extrapolates the pseudo-accelerations and multipliers of the
// last steps as the extrapolation that would have served the previous step best
// (docs/theory.md (T-56)): up to quadratic on smooth motion, none where a shock rings at
// the element scale.
#pragma once
#include <atomic>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/system.h"
#include "solvers/newton.h"
#include "solvers/step_predictor.h"

namespace slidebeam {

/// J with its multiplier rows and columns (index ≥ nFree) scaled by s = 1/(βh²), the
/// step's scaling of §T-8.2, written into `out` (reusing its storage).
void scaleMultiplierBlock(const CscMatrix& J, int nFree, double s, CscMatrix& out);

struct IntegratorOptions {
  enum class Scheme { Trapezoidal, GeneralizedAlpha };
  Scheme scheme = Scheme::Trapezoidal;
  double rhoInf = 0.9;  ///< spectral radius at infinity (generalized-α), 0..1
  /// Whether the spectral radius at ωh → ∞ is 1 (the trapezoidal rule, generalized-α with
  /// ρ∞ = 1): the parasitic modes of the constraint forces then never decay (T-33a).
  bool undampedAtInfinity() const { return scheme == Scheme::Trapezoidal || rhoInf >= 1.0; }
  double dt = 1e-3;     ///< constant step [s]
  int maxHalvings = 0;  ///< step halvings allowed after a Newton failure
  NewtonOptions newton;
  LinearSolverKind linear = LinearSolverKind::Auto;
  /// Whether initialize() first moves the positions and then the velocities onto the
  /// constraints (T-34a), (T-34b). Off only to show what a start that violates them does
  /// (tests).
  bool projectOntoConstraints = true;
  /// How many of the predictor's extrapolations (T-56, kStepExtrapolation) each step may
  /// choose from: 4 (default) up to the quadratic; 2 only none or a_n (the predictor before
  /// session 20, for comparisons).
  int predictorExtrapolations = kStepExtrapolations;
};

/// What a projection onto the constraints removed: the largest |C_i| (positions) or
/// |Ċ_i| (velocities) before it, in the constraint row's unit (a length, or a length per
/// second, for position rows), the row's label, and the largest change of a free
/// coordinate (or of its rate).
struct ConstraintProjection {
  double violation = 0, correction = 0;
  std::string where;
};

struct IntegratorStats {
  long steps = 0, halvings = 0;
  NewtonStats newton;
};

class TimeIntegrator {
 public:
  /// Throws PreconditionError for invalid options (dt ≤ 0, rhoInf outside [0, 1]).
  TimeIntegrator(System& sys, IntegratorOptions opt);

  /// Makes the state consistent at s.t: positions onto the constraints (T-34a), rates of coordinates flagged by the
  /// model (free domain boundaries) from the velocity constraints, then accelerations and multipliers from the
  /// saddle-point system (docs/theory.md §T-8.3). Throws NumericalError.
  void initialize(State& s);
  /// What the last initialize() removed from the positions and from the velocities.
  const ConstraintProjection& lastProjection() const { return projection_; }
  const ConstraintProjection& lastVelocityProjection() const { return velocityProjection_; }
  /// Advances s by one nominal step (with halvings if allowed). Throws NumericalError.
  void step(State& s);
  /// The same with step h (the last step of a run that is not a whole number of dt).
  void step(State& s, double h);
  /// Calls step() until tEnd, calling `accepted` after each step; when tEnd − t0 is not
  /// a whole number of steps (to 1e-9 dt), the last step is shortened to land on tEnd.
  /// Returns early, with false, when *stop becomes true; returns true early, with s.t
  /// before tEnd, after a step at which `pause` answers true (a topology event is due).
  bool run(State& s, double tEnd, const std::function<void(const State&)>& accepted,
           const std::atomic<bool>* stop = nullptr, const std::function<bool(const State&)>& pause = {});
  /// Called with the state at the end of every sub-step a halving inserts inside a
  /// nominal step (not at the nominal step's end, which `run` reports), so that work
  /// integrals (the energy account) follow the steps actually taken.
  void setSubstepObserver(std::function<void(const State&)> f) { substep_ = std::move(f); }
  const IntegratorStats& stats() const;
  const IntegratorOptions& options() const { return opt_; }

 private:
  class StepProblem;
  /// The per-step vectors of a StepProblem, kept from step to step (no allocation after
  /// the first step).
  struct StepBuffers {
    Eigen::ArrayXd p, bv, bq;
    Eigen::VectorXd full;
    Eigen::VectorXd a, lambda;  // the predictor's guess, then the step's converged a_{n+1}, λ_{n+1}
    CscMatrix J;
  };
  /// One step of size h; throws ConvergenceError when Newton fails, and then leaves s and
  /// the pseudo-accelerations a_n as they were (the halving retries from them).
  void tryStep(State& s, double h);
  void advance(State& s, double h, int depth);
  System& sys_;
  IntegratorOptions opt_;
  double am_ = 0, af_ = 0, beta_ = 0.25, gamma_ = 0.5;
  StepPredictor predictor_;  // a_n, λ_n and the past steps (T-56)
  State work_;               // the state being iterated on (kept to avoid allocations)
  StepBuffers buffers_;
  Eigen::VectorXd guess_;
  NewtonSolver newton_;
  mutable IntegratorStats stats_;
  double hCurrent_ = 0;
  std::function<void(const State&)> substep_;
  ConstraintProjection projection_, velocityProjection_;
};

/// Consistent initial conditions on their own (used by TimeIntegrator::initialize).
/// Moves the free coordinates onto C(Q, t) = 0 by the smallest change in the metric
/// K + c M (docs/theory.md (T-34a); c = 1/(βh²) [1/s²], the step's own weighting of the
/// inertia); nothing when C vanishes exactly. Throws NumericalError.
ConstraintProjection projectPositionsOntoConstraints(System& sys, State& s, LinearSolverKind kind,
                                                     double massCoefficient);
/// Moves the rates of the free coordinates onto Ċ = C_Q Q̇ + C_t = 0 by the smallest
/// change in the kinetic energy's metric M (docs/theory.md (T-34b): the impulse of the
/// constraints that an inelastic arrest of the forbidden motion would give); nothing below
/// the round-off of Ċ's central difference. Throws NumericalError.
ConstraintProjection projectVelocitiesOntoConstraints(System& sys, State& s, LinearSolverKind kind);
void makeVelocitiesConsistent(System& sys, State& s);
/// Solves for q̈ (free coordinates) and λ at s; returns the pseudo-acceleration vector.
void solveInitialAccelerations(System& sys, State& s, LinearSolverKind kind);

}  // namespace slidebeam
