// The sliding-beam element of formulation.md §3–4: a two-node element of domain i in
// the stretched coordinate ξ, with augmented coordinates Q_e = (q, a = X_{i+1}, b = X_i).
#pragma once
#include "elements/beam_kernels.h"

namespace slidebeam {

/// Constant element matrices (P-127..132). Each is (A ⊗ Iρ) with a 2×2 nodal matrix A,
/// stored row-major; integrated exactly by 2-point Gauss once at set-up.
struct SlidingElementConstants {
  double h = 0;   ///< element ξ-length [m]
  double l0 = 0;  ///< domain reference length ξ_{i+1} − ξ_i [m]
  double m[4], v[4], w[4], r[4], s[4], t[4];

  /// Element [xa, xb] inside domain [xi_i, xi_i1].
  static SlidingElementConstants make(double xa, double xb, double xi_i, double xi_i1);
};

/// Transport terms that tests may switch off, to show that the tests would catch
/// their loss (ablation only; never set in production models).
enum SlidingTerms : unsigned {
  kOmitStretchRate = 1u,  ///< the symmetric convection (l̇/l0) M q̇
  kOmitCoriolis = 2u,     ///< the gyroscopic terms ȧ(V − Vᵀ)q̇ − ḃ(W − Wᵀ)q̇
};

namespace kernels {

/// Exact Euler–Lagrange residual of one sliding element (formulation.md §4, r_q, r_a,
/// r_b), including internal forces. Q = (q(6), a, b) with rates and accelerations.
template <class S>
void slidingResidual(const SlidingElementConstants& E, const BeamSection& p, const double* irho,
                     const S* Q, const S* Qd, const S* Qdd, S* r, unsigned omit = 0) {
  const S* q = Q;
  const S* qd = Qd;
  const S* qdd = Qdd;
  const S &a = Q[6], &b = Q[7], &ad = Qd[6], &bd = Qd[7], &add = Qdd[6], &bdd = Qdd[7];
  const double l0 = E.l0;
  const S l = a - b, ld = ad - bd;
  S Mqd[6], Vq[6], Wq[6], Rq[6], Sq[6], Tq[6];
  for (int i = 0; i < 6; ++i) Mqd[i] = Vq[i] = Wq[i] = Rq[i] = Sq[i] = Tq[i] = 0.0 * q[0];
  const double one = 1.0;
  kronAdd(E.m, irho, one, qd, Mqd);
  kronAdd(E.v, irho, one, q, Vq);
  kronAdd(E.w, irho, one, q, Wq);
  kronAdd(E.r, irho, one, q, Rq);
  kronAdd(E.s, irho, one, q, Sq);
  kronAdd(E.t, irho, one, q, Tq);
  S rhoR = 0.0 * q[0], rhoS = rhoR, rhoT = rhoR;
  for (int i = 0; i < 6; ++i) {
    rhoR += q[i] * Rq[i];
    rhoS += q[i] * Sq[i];
    rhoT += q[i] * Tq[i];
  }
  // r_q
  S rq[6];
  for (int i = 0; i < 6; ++i) rq[i] = (add * Vq[i] - bdd * Wq[i]) / l0 - (ad * ad * Rq[i] - 2.0 * ad * bd * Sq[i] + bd * bd * Tq[i]) / (l0 * l);
  kronAdd(E.m, irho, S(l / l0), qdd, rq);
  if (!(omit & kOmitStretchRate))
    for (int i = 0; i < 6; ++i) rq[i] += ld / l0 * Mqd[i];
  if (!(omit & kOmitCoriolis)) {
    // (V − Vᵀ) and (W − Wᵀ) are antisymmetric: only the off-diagonal nodal entries remain.
    const double dv[4] = {0, E.v[1] - E.v[2], E.v[2] - E.v[1], 0};
    const double dw[4] = {0, E.w[1] - E.w[2], E.w[2] - E.w[1], 0};
    kronAdd(dv, irho, S(ad / l0), qd, rq);
    kronAdd(dw, irho, S(-bd / l0), qd, rq);
  }
  // Internal forces, J = l0/l.
  S f[6], W, lW;
  const S J = l0 / l;
  internalForces(p, E.h, 0.0, 1.0, 0.0, q, J, f, W, lW);
  for (int i = 0; i < 6; ++i) r[i] += rq[i] + f[i];
  // r_a, r_b
  S qddVq = 0.0 * q[0], qddWq = qddVq;
  for (int i = 0; i < 6; ++i) {
    qddVq += qdd[i] * Vq[i];
    qddWq += qdd[i] * Wq[i];
  }
  const S qdVqd = kronForm(qd, E.v, irho, qd), qdWqd = kronForm(qd, E.w, irho, qd);
  S qdMqd = 0.0 * q[0], qdRq = qdMqd, qdSq = qdMqd, qdTq = qdMqd;
  for (int i = 0; i < 6; ++i) {
    qdMqd += qd[i] * Mqd[i];
    qdRq += qd[i] * Rq[i];
    qdSq += qd[i] * Sq[i];
    qdTq += qd[i] * Tq[i];
  }
  const S ll = l0 * l, lll = l0 * l * l;
  r[6] += qddVq / l0 + (rhoR * add - rhoS * bdd) / ll + (qdVqd - 0.5 * qdMqd) / l0 +
          2.0 * (ad * qdRq - bd * qdSq) / ll +
          ((ad * bd - 0.5 * ad * ad) * rhoR - bd * bd * rhoS + 0.5 * bd * bd * rhoT) / lll + lW / l;
  r[7] += -qddWq / l0 + (rhoT * bdd - rhoS * add) / ll - (qdWqd - 0.5 * qdMqd) / l0 +
          2.0 * (bd * qdTq - ad * qdSq) / ll +
          (-0.5 * ad * ad * rhoR + ad * ad * rhoS + (0.5 * bd * bd - ad * bd) * rhoT) / lll - lW / l;
}

/// Kinetic energy T_e = ½ Q̇ᵀ M_aug Q̇ (P-141) [J].
inline double slidingKinetic(const SlidingElementConstants& E, const double* irho, const double* Q,
                             const double* Qd) {
  const double *q = Q, *qd = Qd;
  const double l = Q[6] - Q[7], ad = Qd[6], bd = Qd[7];
  const double qdMqd = kronForm(qd, E.m, irho, qd), qdVq = kronForm(qd, E.v, irho, q),
               qdWq = kronForm(qd, E.w, irho, q), rR = kronForm(q, E.r, irho, q),
               rS = kronForm(q, E.s, irho, q), rT = kronForm(q, E.t, irho, q);
  return (l * qdMqd + 2.0 * (ad * qdVq - bd * qdWq) + (ad * ad * rR - 2.0 * ad * bd * rS + bd * bd * rT) / l) /
         (2.0 * E.l0);
}

}  // namespace kernels
}  // namespace slidebeam
