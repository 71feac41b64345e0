// Constraint forces free of the time scheme's parasitic modes (docs/theory.md (T-33a)).
//
// Under the trapezoidal rule, and generalized-α with ρ∞ = 1, the accelerations and
// multipliers of constrained directions carry two modes that never decay: (−1)^n, started
// by a jump in a prescribed acceleration, and n(−1)^n, started by a jump in its rate, which
// grows linearly in time. Positions and velocities do not carry them. The reported
// reaction at t_n combines the raw values at the last five states,
//   R̂_n = Σ_k w_k R_{n−k},  k = 0..4,
// with weights that remove both modes and reproduce a quadratic in time exactly (for
// equal steps w = (11, 12, −6, −4, 3)/16).
#pragma once
#include <vector>

namespace slidebeam {

class ReactionFilter {
 public:
  static constexpr int kPoints = 5;
  /// Forgets the history: at a consistent state (the start of a run, the restart after a
  /// topology event), or when a state's values were not recorded.
  void clear() { n_ = 0; }
  /// Records the raw values at the next state, at time t [s]. A state at the time of the
  /// last one replaces it.
  void record(double t, const std::vector<double>& raw);
  /// Whether the last kPoints recorded states are consecutive, so that filtered() applies.
  bool ready() const { return n_ >= kPoints; }
  /// The weights w_k of the newest state (k = 0) and the four before it, for their times
  /// t[0] > t[1] > … > t[4] [s]: Σ w_k = 1, Σ w_k (t_k − t_0)^p = 0 for p = 1, 2, and
  /// Σ w_k (−1)^k = Σ w_k k (−1)^k = 0.
  static std::vector<double> weights(const double* t);
  /// Writes the filtered values of the last recorded state into `out` (the columns that
  /// were recorded, in order). Returns false, leaving `out` alone, until ready(); a
  /// column with a value that is not finite among the five keeps its raw value.
  bool filtered(std::vector<double>& out) const;

 private:
  /// (t_k − t_0)/(t_0 − t_4) of the five times, newest first.
  static void relativeTimes(const double* t, double* tau);
  /// The weights of weights() for relative times tau.
  static std::vector<double> weightsAt(const double* tau);
  // Ring of the last kPoints states: times and values, the newest at head_.
  double t_[kPoints] = {};
  std::vector<double> v_[kPoints];
  int head_ = -1, n_ = 0;
  // The weights of the last filtered() with the relative times they were formed for
  // (equal steps reuse them).
  mutable double tau_[kPoints] = {};
  mutable std::vector<double> w_;
};

}  // namespace slidebeam
