// The predictor of a time step (docs/theory.md (T-56)): the first Newton iterate of step
// n+1 from the pseudo-accelerations and multipliers of the steps before it.
#pragma once
#include <Eigen/Dense>

#include "solvers/newton.h"

namespace slidebeam {

/// An extrapolation of the step's pseudo-accelerations (and multipliers) from the last
/// `depth` steps: a_{n+1}^(0) = Σ_{k<depth} weights[k] a_{n−k} (T-56).
struct StepExtrapolation {
  double weights[4];
  int depth;
};

/// The extrapolations (T-56) chooses among, each using no more past steps than the next:
/// none (−a_n; for the trapezoidal rule the constant-velocity guess q_n + h v_n), a_n held,
/// and the linear and quadratic extrapolations that are blind to the alternating sequence
/// (−1)^k, the parasitic mode of the multipliers (T-33a) and of any unresolved content.
inline constexpr int kStepExtrapolations = 4;
inline constexpr StepExtrapolation kStepExtrapolation[kStepExtrapolations] = {
    {{-1, 0, 0, 0}, 1}, {{1, 0, 0, 0}, 1}, {{1.25, 0.5, -0.75, 0}, 3}, {{2.125, -0.375, -1.625, 0.875}, 4}};

/// Keeps a_n, λ_n and the past steps' a_{n−k}, λ_{n−k} of one step size, guesses the next
/// step from them, and after each step chooses the extrapolation that would have served
/// it best (T-56). Vectors are the free coordinates' pseudo-accelerations [m/s², rad/s²]
/// and the multipliers (in the state's unit).
class StepPredictor {
 public:
  /// `maxExtrapolation` ∈ [1, kStepExtrapolations]: how many of kStepExtrapolation may be
  /// chosen (2: only none or a_n, the predictor before session 20).
  explicit StepPredictor(int maxExtrapolation = kStepExtrapolations);
  /// A (re)start at consistent a_0, λ_0: the past is empty and the first guess does not
  /// extrapolate a_0 (whose start-up value may be far from the motion's).
  void start(const Eigen::VectorXd& a, const Eigen::VectorXd& lambda);
  /// Drops the past steps and extrapolates nothing next (a halving, a new step size);
  /// a_n and λ_n are kept.
  void forget();
  /// a_n.
  const Eigen::VectorXd& acceleration() const { return history_[0]; }
  /// The guess a^(0) for the next step into `a` and λ^(0) into `lambda` (resized).
  void guess(Eigen::VectorXd& a, Eigen::VectorXd& lambda) const;
  /// Step n+1 converged to `a` and `lambda` at coordinates q: chooses the extrapolation
  /// for the next step and shifts the history (a is swapped in; it returns a_{n−3}'s
  /// storage, or an empty vector).
  void accept(Eigen::VectorXd& a, const Eigen::VectorXd& lambda, const Eigen::VectorXd& q, const NewtonOptions& o);
  /// The extrapolation the next guess uses (an index into kStepExtrapolation).
  int extrapolation() const { return choice_; }

 private:
  int max_;
  int known_ = 0;                            // how many of history_ hold steps of the current step size
  int choice_ = 0;                           // index into kStepExtrapolation
  Eigen::VectorXd history_[4], lambdas_[4];  // a_{n−k}, λ_{n−k}, k = 0..3
  Eigen::VectorXd scratch_;                  // a guess being judged (kept: no allocation per step)
};

}  // namespace slidebeam
