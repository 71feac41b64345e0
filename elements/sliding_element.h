// The sliding-beam element of docs/theory.md §T-3–T-4: a two-node element of domain i in
// the stretched coordinate ξ, with augmented coordinates Q_e = (q, a = X_{i+1}, b = X_i).
#pragma once
#include "core/simd_pack.h"
#include "elements/beam_kernels.h"

namespace slidebeam {

/// Constant element matrices (T-11) in factored form. With linear shape functions
/// N' = n'ᵀ ⊗ I, n' = (−1, 1)/h, is constant, so every matrix is a Kronecker product with
/// Iρ = diag(ρA, ρA, ρI) of a 2×2 nodal matrix of rank ≤ 2:
///   M = m ⊗ Iρ,  m = (h/6)[[2,1],[1,2]]
///   V = (p_v n'ᵀ) ⊗ Iρ,  p_v = ∫ n (ξ_i − ξ) dξ;   W = (p_w n'ᵀ) ⊗ Iρ,  p_w = ∫ n (ξ_{i+1} − ξ) dξ
///   R, S, T = c_{r,s,t} (n' n'ᵀ) ⊗ Iρ,  c_r = ∫ (ξ_i − ξ)², c_s = ∫ (ξ_i − ξ)(ξ_{i+1} − ξ), c_t = ∫ (ξ_{i+1} − ξ)²
/// (integrated exactly by 2-point Gauss once at set-up). So V q = p_v ⊗ Iρ g with the
/// element slope g = Δq/h, and qᵀRq = c_r gᵀ Iρ g: a residual costs O(1) per component.
/// T = double for one element, Pack4 for four (lane i = element e0 + i).
template <class T>
struct SlidingConstantsOf {
  T h = 0;   ///< element ξ-length [m]
  T l0 = 0;  ///< domain reference length ξ_{i+1} − ξ_i [m]
  T inv_h = 0, inv_l0 = 0;
  T pv[2] = {0, 0}, pw[2] = {0, 0};
  T cr = 0, cs = 0, ct = 0;
};

struct SlidingElementConstants : SlidingConstantsOf<double> {
  /// Element [xa, xb] inside domain [xi_i, xi_i1].
  static SlidingElementConstants make(double xa, double xb, double xi_i, double xi_i1);
};

/// The constants of elements first[0..3] as the lanes of one SlidingConstantsOf<Pack4>.
SlidingConstantsOf<Pack4> packConstants(const SlidingElementConstants* first);

/// Transport terms that tests may switch off, to show that the tests would catch
/// their loss (ablation only; never set in production models).
enum SlidingTerms : unsigned {
  kOmitStretchRate = 1u,  ///< the symmetric convection (l̇/l0) M q̇
  kOmitCoriolis = 2u,     ///< the gyroscopic terms ȧ(V − Vᵀ)q̇ − ḃ(W − Wᵀ)q̇
};

namespace kernels {

/// Exact Euler–Lagrange residual of one sliding element (docs/theory.md (T-17)–(T-19), r_q, r_a,
/// r_b), including internal forces. Q = (q(6), a, b) with rates and accelerations.
/// Written with the factored constants: per component c, g_c = Δq_c/h, ġ_c = Δq̇_c/h and
/// the nodal projections P_v(x) = p_v·x, P_w(x) = p_w·x.
template <class S, class C>
void slidingResidual(const C& E, const BeamSection& p, const double* irho, const S* Q, const S* Qd, const S* Qdd, S* r,
                     unsigned omit = 0) {
  const S* q = Q;
  const S* qd = Qd;
  const S* qdd = Qdd;
  const S &a = Q[6], &b = Q[7], &ad = Qd[6], &bd = Qd[7], &add = Qdd[6], &bdd = Qdd[7];
  const auto l0 = E.l0, h = E.h, nb = E.inv_h, inv_l0 = E.inv_l0;  // n' = (−nb, nb)
  const S l = a - b, ld = ad - bd;
  const S inv_l = 1.0 / l;  // the only division
  const S inv_l0l = inv_l0 * inv_l;
  const bool stretchRate = !(omit & kOmitStretchRate), coriolis = !(omit & kOmitCoriolis);
  // Coefficient of n' g in r_q: −(ȧ² c_r − 2ȧḃ c_s + ḃ² c_t)/(l0 l).
  const S kR = -(ad * ad * E.cr - 2.0 * ad * bd * E.cs + bd * bd * E.ct) * inv_l0l;
  S K = 0.0 * a, Kd = K, qddV = K, qddW = K, qdVqd = K, qdWqd = K, qdMqd = K;
  for (int c = 0; c < 3; ++c) {
    const double I = irho[c];
    const S g = (q[3 + c] - q[c]) * nb, gd = (qd[3 + c] - qd[c]) * nb;
    const S Pvd = E.pv[0] * qd[c] + E.pv[1] * qd[3 + c], Pwd = E.pw[0] * qd[c] + E.pw[1] * qd[3 + c];
    const S mqd0 = h / 6.0 * (2.0 * qd[c] + qd[3 + c]), mqd1 = h / 6.0 * (qd[c] + 2.0 * qd[3 + c]);
    const S mqdd0 = h / 6.0 * (2.0 * qdd[c] + qdd[3 + c]), mqdd1 = h / 6.0 * (qdd[c] + 2.0 * qdd[3 + c]);
    // r_q = (l/l0) M q̈ + (ä Vq − b̈ Wq)/l0 + (l̇/l0) M q̇ + [ȧ(V−Vᵀ) − ḃ(W−Wᵀ)] q̇/l0 − (ȧ²R − 2ȧḃS + ḃ²T) q/(l0 l)
    S r0 = l * inv_l0 * mqdd0 + (add * E.pv[0] - bdd * E.pw[0]) * g * inv_l0 - kR * nb * g;
    S r1 = l * inv_l0 * mqdd1 + (add * E.pv[1] - bdd * E.pw[1]) * g * inv_l0 + kR * nb * g;
    if (stretchRate) {
      r0 += ld * inv_l0 * mqd0;
      r1 += ld * inv_l0 * mqd1;
    }
    if (coriolis) {  // (V − Vᵀ) q̇ = p_v ġ − n' (p_v·q̇)
      r0 += (ad * (E.pv[0] * gd + nb * Pvd) - bd * (E.pw[0] * gd + nb * Pwd)) * inv_l0;
      r1 += (ad * (E.pv[1] * gd - nb * Pvd) - bd * (E.pw[1] * gd - nb * Pwd)) * inv_l0;
    }
    r[c] += I * r0;
    r[3 + c] += I * r1;
    // Scalars of r_a, r_b.
    K += I * g * g;                                             // ρR = c_r K, ρS = c_s K, ρT = c_t K
    Kd += I * gd * g;                                           // q̇ᵀRq = c_r Kd, ...
    qddV += I * (E.pv[0] * qdd[c] + E.pv[1] * qdd[3 + c]) * g;  // q̈ᵀ V q
    qddW += I * (E.pw[0] * qdd[c] + E.pw[1] * qdd[3 + c]) * g;  // q̈ᵀ W q
    qdVqd += I * Pvd * gd;                                      // q̇ᵀ V q̇
    qdWqd += I * Pwd * gd;                                      // q̇ᵀ W q̇
    qdMqd += I * (qd[c] * mqd0 + qd[3 + c] * mqd1);             // q̇ᵀ M q̇
  }
  // Internal forces, J = l0/l, current element length h l/l0.
  S f[6], W, lW;
  internalForcesScaled(p, nb, 0.0, 1.0, 0.0, q, S(l0 * inv_l), S(h * l * inv_l0), f, W, lW);
  for (int i = 0; i < 6; ++i) r[i] += f[i];
  const S rR = E.cr * K, rS = E.cs * K, rT = E.ct * K;
  const S inv_lll = inv_l0l * inv_l;
  r[6] += qddV * inv_l0 + (rR * add - rS * bdd) * inv_l0l + (qdVqd - 0.5 * qdMqd) * inv_l0 +
          2.0 * (ad * E.cr - bd * E.cs) * Kd * inv_l0l +
          ((ad * bd - 0.5 * ad * ad) * rR - bd * bd * rS + 0.5 * bd * bd * rT) * inv_lll + lW * inv_l;
  r[7] += -qddW * inv_l0 + (rT * bdd - rS * add) * inv_l0l - (qdWqd - 0.5 * qdMqd) * inv_l0 +
          2.0 * (bd * E.ct - ad * E.cs) * Kd * inv_l0l +
          (-0.5 * ad * ad * rR + ad * ad * rS + (0.5 * bd * bd - ad * bd) * rT) * inv_lll - lW * inv_l;
}

/// Kinetic energy T_e = ½ Q̇ᵀ M_aug Q̇ (T-12) [J].
inline double slidingKinetic(const SlidingElementConstants& E, const double* irho, const double* Q, const double* Qd) {
  const double *q = Q, *qd = Qd;
  const double l = Q[6] - Q[7], ad = Qd[6], bd = Qd[7], nb = 1.0 / E.h;
  double qdMqd = 0, qdVq = 0, qdWq = 0, K = 0;
  for (int c = 0; c < 3; ++c) {
    const double g = (q[3 + c] - q[c]) * nb;
    qdMqd += irho[c] * E.h / 6.0 * (2 * qd[c] * qd[c] + 2 * qd[c] * qd[3 + c] + 2 * qd[3 + c] * qd[3 + c]);
    qdVq += irho[c] * (E.pv[0] * qd[c] + E.pv[1] * qd[3 + c]) * g;
    qdWq += irho[c] * (E.pw[0] * qd[c] + E.pw[1] * qd[3 + c]) * g;
    K += irho[c] * g * g;
  }
  return (l * qdMqd + 2.0 * (ad * qdVq - bd * qdWq) +
          (ad * ad * E.cr - 2.0 * ad * bd * E.cs + bd * bd * E.ct) * K / l) /
         (2.0 * E.l0);
}

}  // namespace kernels
}  // namespace slidebeam
