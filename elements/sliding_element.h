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
  // The ablation switches as factors, so that the loop below has no branch.
  const double stretchRate = (omit & kOmitStretchRate) ? 0.0 : 1.0, coriolis = (omit & kOmitCoriolis) ? 0.0 : 1.0;
  // Coefficient of n' g in r_q: −(ȧ² c_r − 2ȧḃ c_s + ḃ² c_t)/(l0 l).
  const S kR = -(ad * ad * E.cr - 2.0 * ad * bd * E.cs + bd * bd * E.ct) * inv_l0l;
  // The factors of r_q that all three components share, per node k (T-17):
  //   r_q,k = (h/6)[(l/l0)(M̂q̈)_k + (l̇/l0)(M̂q̇)_k] + G_k g + C_k ġ ± n_b D,
  // with M̂ = [[2,1],[1,2]], G_k = (ä p_v,k − b̈ p_w,k)/l0 ∓ kR n_b, C_k = (ȧ p_v,k − ḃ p_w,k)/l0
  // and D = (ȧ P_v(q̇) − ḃ P_w(q̇))/l0: the Coriolis term (V − Vᵀ)q̇ = p_v ġ − n'(p_v·q̇).
  const S sl = l * inv_l0, sld = stretchRate * ld * inv_l0, kRnb = kR * nb, h6 = h * (1.0 / 6.0);
  const S G0 = (add * E.pv[0] - bdd * E.pw[0]) * inv_l0 - kRnb, G1 = (add * E.pv[1] - bdd * E.pw[1]) * inv_l0 + kRnb;
  const S adc = coriolis * ad * inv_l0, bdc = coriolis * bd * inv_l0;
  const S C0 = adc * E.pv[0] - bdc * E.pw[0], C1 = adc * E.pv[1] - bdc * E.pw[1];
  S K = 0.0 * a, Kd = K, qddV = K, qddW = K, qdVqd = K, qdWqd = K, qdMqd3 = K;
  for (int c = 0; c < 3; ++c) {
    const double I = irho[c];
    const S g = (q[3 + c] - q[c]) * nb, gd = (qd[3 + c] - qd[c]) * nb;
    const S Pvd = E.pv[0] * qd[c] + E.pv[1] * qd[3 + c], Pwd = E.pw[0] * qd[c] + E.pw[1] * qd[3 + c];
    const S D = (adc * Pvd - bdc * Pwd) * nb;
    const S u0 = sl * qdd[c] + sld * qd[c], u1 = sl * qdd[3 + c] + sld * qd[3 + c];
    r[c] += I * (h6 * (2.0 * u0 + u1) + G0 * g + C0 * gd + D);
    r[3 + c] += I * (h6 * (u0 + 2.0 * u1) + G1 * g + C1 * gd - D);
    // Scalars of r_a, r_b.
    const S Ig = I * g, Igd = I * gd;
    K += Ig * g;                                                          // ρR = c_r K, ρS = c_s K, ρT = c_t K
    Kd += Ig * gd;                                                        // q̇ᵀRq = c_r Kd, ...
    qddV += Ig * (E.pv[0] * qdd[c] + E.pv[1] * qdd[3 + c]);               // q̈ᵀ V q
    qddW += Ig * (E.pw[0] * qdd[c] + E.pw[1] * qdd[3 + c]);               // q̈ᵀ W q
    qdVqd += Igd * Pvd;                                                   // q̇ᵀ V q̇
    qdWqd += Igd * Pwd;                                                   // q̇ᵀ W q̇
    qdMqd3 += I * (qd[c] * (qd[c] + qd[3 + c]) + qd[3 + c] * qd[3 + c]);  // q̇ᵀ M q̇ = (h/3) this
  }
  // Internal forces, J = l0/l, current element length h l/l0.
  S f[6], W, lW;
  internalForcesScaled(p, nb, 0.0, 1.0, 0.0, q, S(l0 * inv_l), S(h * sl), f, W, lW);
  for (int i = 0; i < 6; ++i) r[i] += f[i];
  // (T-18), (T-19) with ρR, ρS, ρT = (c_r, c_s, c_t) K factored out.
  const S hqdMqd = h6 * qdMqd3;  // ½ q̇ᵀ M q̇
  const S lWl = lW * inv_l;
  r[6] += (qddV + qdVqd - hqdMqd) * inv_l0 +
          (K * (E.cr * add - E.cs * bdd) + 2.0 * (ad * E.cr - bd * E.cs) * Kd +
           K * ((ad * bd - 0.5 * ad * ad) * E.cr - bd * bd * E.cs + 0.5 * bd * bd * E.ct) * inv_l) *
              inv_l0l +
          lWl;
  r[7] += (hqdMqd - qddW - qdWqd) * inv_l0 +
          (K * (E.ct * bdd - E.cs * add) + 2.0 * (bd * E.ct - ad * E.cs) * Kd +
           K * (-0.5 * ad * ad * E.cr + ad * ad * E.cs + (0.5 * bd * bd - ad * bd) * E.ct) * inv_l) *
              inv_l0l -
          lWl;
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
