// Eigenvalues and mode shapes of the linearized equations M q̈ + D q̇ + K q = 0 with
// their constraints (docs/theory.md §T-12.3): shift-invert Krylov iteration (Spectra's
// implicitly restarted Arnoldi) on the project's sparse factorization, or a dense path
// for checking that eliminates the constraints instead (a second formulation).
#pragma once
#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "solvers/linear_solver.h"
#include "solvers/linearization.h"

namespace slidebeam {

struct EigenOptions {
  int modes = 10;  ///< modes wanted (rows of modes.csv)
  /// σ [1/s], real: the modes whose eigenvalues λ lie nearest σ. 0 gives the lowest
  /// modes; a small negative value keeps rigid-body modes (λ = 0) off the singular shift.
  double shift = 0;
  /// [Hz] ≥ 0, undamped problems only: the modes whose ω lie nearest 2π·frequency (the
  /// shift ν = ω² of the real problem K x = ω² M x). < 0: not used.
  double frequency = -1;
  /// auto: the real problem in ν = −λ² when D = 0 (half the size), the first-order form
  /// otherwise; quadratic: always the first-order form; dense: constraints eliminated by
  /// a null-space basis, dense QR of the reduced first-order form (small models, checks).
  enum class Method { Auto, Quadratic, Dense } method = Method::Auto;
  double tol = 1e-10;      ///< Ritz value tolerance (Spectra's relative criterion)
  int maxRestarts = 1000;  ///< Arnoldi restarts before giving up
  LinearSolverKind linear = LinearSolverKind::Klu;
};

struct EigenMode {
  std::complex<double> lambda;  ///< eigenvalue [1/s]: λ = −ζω ± iω_d
  /// Free coordinates of the eigenvector, scaled so that its largest entry is 1.
  Eigen::VectorXcd shape;
  /// Backward error ‖(λ²M + λD + K) x‖ / ((|λ|²‖M‖ + |λ|‖D‖ + ‖K‖) ‖x‖) over the
  /// unknowns (Frobenius norms, x with its multipliers): how well the pair solves the
  /// linearized equations.
  double residual = 0;
};

struct EigenResult {
  std::vector<EigenMode> modes;      ///< increasing |λ|; of a complex pair the one with Im λ > 0
  std::string method;                ///< "undamped", "quadratic" or "dense"
  bool symmetric = false;            ///< K and M symmetric at the state
  int restarts = 0, operations = 0;  ///< Arnoldi restarts, operator applications
  double seconds = 0;                ///< wall time of factorization and iteration [s]
  double factorSeconds = 0;          ///< of which the shifted matrix' factorization [s]
  double vectorSeconds = 0;          ///< of which the Ritz vectors [s]
};

/// Solves for the modes of `lin`. Throws InputError for an option the problem does not
/// admit (a frequency target with damping), NumericalError when the shifted matrix is
/// singular (a rigid-body mode at the shift: move the shift) or the iteration does not
/// converge.
EigenResult solveModes(const Linearization& lin, const EigenOptions& o);

/// The eigenvalue's damping ratio ζ = −Re λ / |λ| (0 for λ = 0).
double dampingRatio(std::complex<double> lambda);
/// True when the eigenvalue does not grow: Re λ ≤ tol·scale, scale the largest |λ| of the set.
bool isStable(std::complex<double> lambda, double scale, double tol = 1e-7);

}  // namespace slidebeam
