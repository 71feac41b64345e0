// Evaluation types shared by components, solvers and output: where and when to
// evaluate, the coefficients of the iteration matrix, energy and momentum.
#pragma once

namespace slidebeam {

/// Where and when to evaluate. The three vectors use the unified layout of DofMap
/// (free Q, λ, driven Q); velocities and accelerations are meaningless for λ entries.
struct Eval {
  double t = 0;                 ///< time [s]
  const double* z = nullptr;    ///< coordinates and multipliers
  const double* zd = nullptr;   ///< coordinate rates
  const double* zdd = nullptr;  ///< coordinate accelerations
  double loadFactor = 1.0;      ///< scale on applied loads (static load stepping)
};

/// Coefficients of the iteration matrix J = k ∂r/∂z + d ∂r/∂ż + m ∂r/∂z̈ that a time
/// integrator builds from the residual's three tangents (statics: k = 1, d = m = 0).
struct JacobianCoefficients {
  double k = 1, d = 0, m = 0;
};

/// Which account the work of a component goes to in the energy balance.
/// Internal components (inertia and internal forces) do no external work.
enum class WorkChannel { Internal, Load, Support, Guide };

/// Kinetic energy [J] and strain energy [J] of an element.
struct ElementEnergy {
  double kinetic = 0, strain = 0;
};

/// Linear momentum (px, py) [kg m/s] and angular momentum about the origin L [kg m²/s].
struct Momentum {
  double px = 0, py = 0, L = 0;
};

}  // namespace slidebeam
