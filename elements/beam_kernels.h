// Scalar-templated kernels of the two-node planar Reissner / Simo–Vu-Quoc beam element
// (docs/theory.md §T-1, §T-3). Templated so that the same code yields residuals (double)
// and exact tangents (AutoDiff).
#pragma once
#include <cmath>

#include "core/sin_cos.h"
#include "elements/beam_section.h"

namespace slidebeam::kernels {

/// Internal forces of one element with one Gauss point at the midpoint (reduced
/// integration, no shear locking).
///
/// Inputs: `q` = (u1, u2, θ) at nodes a and b (global frame for BeamGE2D, beam frame for
/// SlidingBeam2D); `h` = element length in the parameter coordinate [m]; (cb, sb) =
/// cos/sin of the element's reference angle; `J` = ∂ξ/∂X = l0/l (1 for BeamGE2D).
/// Strains (T-2): r0' = e_β + J Δu/h, ε = t1·r0' − 1, γ = t2·r0', κ = J Δθ/h with
/// t1 = (cos φ, sin φ), φ = β + θ_mid. Energy W = ½ (h/J) (EA ε² + GA γ² + EI κ²).
/// Outputs: f = ∂W/∂q (6), W, and lW = l·∂W/∂l (T-14), so that ∂W/∂X_{i+1} = lW/l.
/// S is the scalar of the unknowns (double, an AD type, or Pack4 for four elements at
/// once); H and B those of the element's data (double, or Pack4 with a lane per element).
template <class S, class H, class B>
inline void internalForcesScaled(const BeamSection& p, H inv_h, B beta, B cb, B sb, const S* q, const S& J, const S& hl,
                                 S* f, S& W, S& lW);

template <class S, class H, class B>
void internalForces(const BeamSection& p, H h, B beta, B cb, B sb, const S* q, const S& J, S* f, S& W, S& lW) {
  internalForcesScaled(p, H(1.0 / h), beta, cb, sb, q, J, S(h / J), f, W, lW);
}

/// The same with 1/h and the current element length hl = h/J precomputed (the hot path
/// avoids divisions).
template <class S, class H, class B>
inline void internalForcesScaled(const BeamSection& p, H inv_h, B beta, B cb, B sb, const S* q, const S& J, const S& hl,
                                 S* f, S& W, S& lW) {
  const S Jh = J * inv_h;
  const S g0 = Jh * (q[3] - q[0]), g1 = Jh * (q[4] - q[1]);  // ∂u/∂X
  const S kap = Jh * (q[5] - q[2]);
  const S phi = beta + 0.5 * (q[2] + q[5]);
  S c, s;
  sinCos(phi, s, c);  // (T-64)
  const S r0 = cb + g0, r1 = sb + g1;
  const S eps = c * r0 + s * r1 - 1.0;
  const S gam = -s * r0 + c * r1;
  const S N = p.EA * eps, Q = p.GA * gam, M = p.EI * kap;
  const S F0 = N * c - Q * s, F1 = N * s + Q * c;  // section force N t1 + Q t2
  const S mth = 0.5 * hl * (N * gam - Q * (1.0 + eps));
  f[0] = -F0;
  f[1] = -F1;
  f[2] = mth - M;
  f[3] = F0;
  f[4] = F1;
  f[5] = mth + M;
  W = 0.5 * hl * (N * eps + Q * gam + M * kap);
  lW = W - hl * (N * (c * g0 + s * g1) + Q * (-s * g0 + c * g1) + M * kap);
}

/// Section forces (N, Q, M) at the element midpoint, for output.
template <class S>
void sectionForces(const BeamSection& p, double h, double beta, double cb, double sb, const S* q, const S& J,
                   S out[3]) {
  using std::cos;
  using std::sin;
  const S g0 = J * (q[3] - q[0]) / h, g1 = J * (q[4] - q[1]) / h;
  const S phi = beta + 0.5 * (q[2] + q[5]);
  const S c = cos(phi), s = sin(phi);
  out[0] = p.EA * (c * (cb + g0) + s * (sb + g1) - 1.0);
  out[1] = p.GA * (-s * (cb + g0) + c * (sb + g1));
  out[2] = p.EI * J * (q[5] - q[2]) / h;
}

/// y += α (A ⊗ Iρ) x for a 2×2 nodal matrix A (row-major) and Iρ = diag(ρA, ρA, ρI):
/// every constant element matrix of a linear element has this Kronecker form.
template <class S, class T, class M>
inline void kronAdd(const M* A, const double* irho, const T& alpha, const S* x, S* y) {
  for (int c = 0; c < 3; ++c) {
    y[c] += alpha * irho[c] * (A[0] * x[c] + A[1] * x[3 + c]);
    y[3 + c] += alpha * irho[c] * (A[2] * x[c] + A[3] * x[3 + c]);
  }
}

/// pᵀ (A ⊗ Iρ) x.
template <class S>
inline S kronForm(const S* p, const double* A, const double* irho, const S* x) {
  S s = 0.0 * p[0];
  for (int c = 0; c < 3; ++c)
    s += irho[c] * (p[c] * (A[0] * x[c] + A[1] * x[3 + c]) + p[3 + c] * (A[2] * x[c] + A[3] * x[3 + c]));
  return s;
}

}  // namespace slidebeam::kernels
