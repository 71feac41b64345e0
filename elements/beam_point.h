// A point of a beam at fixed ξ, with what concentrated loads and guide reactions need
// there: the interpolated displacement Ũ(ξ), the average of the one-sided material
// gradients ½(J₋ ∂Ũ/∂ξ|₋ + J₊ ∂Ũ/∂ξ|₊), and the sensitivity of the material coordinate
// X(ξ) to the domain boundaries (docs/theory.md §T-5.2, (T-21)).
//
// Local layout (16 entries): nodes a, b of the left element eL, nodes a, b of the right
// element eR (3 coordinates each), then (X_{i+1}, X_i) of eL's domain and of eR's.
// Inside an element eL = eR; at the ends of the beam the one existing side is used twice.
#pragma once
#include <array>

#include "elements/beam2d.h"

namespace slidebeam {

struct BeamPoint {
  static constexpr int N = 16;
  double xi = 0;
  int eL = 0, eR = 0;
  double s = 0;  ///< position of ξ in eL, 0..1
  double hL = 1, hR = 1;
  Beam2D::Stretch stL, stR;
  std::array<int, N> idx{};  ///< unified indices (stretch slots -1 for material elements)

  /// Builds the stencil at ξ; call after the beam is bound. PreconditionError if ξ is
  /// outside the beam.
  static BeamPoint at(const Beam2D& beam, double xi);
  /// Gathers the local values of v (0 in unused slots).
  void gather(const double* v, double* out) const {
    for (int i = 0; i < N; ++i) out[i] = idx[i] >= 0 ? v[idx[i]] : 0.0;
  }
  bool stretched() const { return stL.ia >= 0; }
};

namespace kernels {

/// Ũ(ξ) (3), the averaged material gradient dU (3), and ∂X(ξ)/∂(X_{i+1}, X_i) of eL.
template <class S>
void beamPointKinematics(const BeamPoint& P, const S* loc, S* U, S* dU, S* dXd) {
  for (int c = 0; c < 3; ++c) U[c] = (1.0 - P.s) * loc[c] + P.s * loc[3 + c];
  S JL = 1.0 + 0.0 * loc[0], JR = JL;
  if (P.stretched()) {
    JL = P.stL.l0 / (loc[12] - loc[13]);
    JR = P.stR.l0 / (loc[14] - loc[15]);
  }
  for (int c = 0; c < 3; ++c) dU[c] = 0.5 * (JL * (loc[3 + c] - loc[c]) / P.hL + JR * (loc[9 + c] - loc[6 + c]) / P.hR);
  const double wa = (P.xi - P.stL.xiStart) / P.stL.l0;  // X(ξ) = X_i + wa (X_{i+1} − X_i)
  dXd[0] = 0.0 * loc[0] + wa;
  dXd[1] = 0.0 * loc[0] + (1.0 - wa);
}

}  // namespace kernels
}  // namespace slidebeam
