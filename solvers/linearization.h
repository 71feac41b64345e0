// The linearized equations of motion about a state (docs/theory.md §T-12.1):
//   M δq̈ + D δq̇ + K δq = 0 over the Newton unknowns (free coordinates and multipliers),
// with M = ∂r/∂z̈, D = ∂r/∂ż and K = ∂r/∂z of the same residual the time integrator
// solves. The constraint rows stay constraint rows (K holds C_Q and C_Qᵀ), driven
// coordinates stay on their functions (their perturbation is zero). About a steady
// travelling state of a sliding beam (boundaries at constant rates) the three matrices
// are constant: D then holds the gyroscopic and convective damping parts, K the
// convective stiffness (§T-12.2).
#pragma once
#include "core/sparse_assembler.h"
#include "core/system.h"

namespace slidebeam {

struct Linearization {
  int nFree = 0;  ///< free coordinates: the leading rows and columns
  int nMult = 0;  ///< multipliers: the trailing rows and columns
  /// Same compressed-column pattern (the iteration matrix's); multiplier columns of D
  /// and M are exactly zero.
  CscMatrix K, D, M;
  /// max |r| over the unknowns' rows at the state [N, N m, constraint units]: zero at an
  /// equilibrium or a steady travelling state; the linearization is about the state as
  /// given either way.
  double residual = 0;
  int size() const { return nFree + nMult; }
  /// True when D has no entry larger than `tol` times the largest entry of K and M (no
  /// damping, no gyroscopic coupling).
  bool undamped(double tol = 1e-13) const;
  /// True when K and M are symmetric to `tol` relative to their largest entries.
  bool symmetric(double tol = 1e-10) const;
};

/// Assembles K, D and M at the state s (rates and accelerations as given). The system
/// must be finalized; its iteration matrix is overwritten.
Linearization linearize(System& sys, const State& s);

/// values(P) = K + a D + b M (same pattern), the matrix of a shifted quadratic pencil.
void combine(const Linearization& lin, double a, double b, CscMatrix& P);

}  // namespace slidebeam
