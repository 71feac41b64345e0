#include "elements/forces/spring_damper.h"

#include <cmath>

#include "core/autodiff.h"
#include "core/errors.h"
#include "core/state.h"
#include "output/drawing.h"

namespace slidebeam {

SpringDamper::SpringDamper(std::string name, MarkerSpec m1, MarkerSpec m2, double k, double c,
                           std::optional<double> length0)
    : Component(std::move(name)), m1_(std::move(m1)), m2_(std::move(m2)), k_(k), c_(c), l0_(length0) {
  const std::string who = "springDamper '" + this->name() + "'";
  if (!(k >= 0) || !std::isfinite(k)) throw InputError(who + ": stiffness k must be non-negative");
  if (!(c >= 0) || !std::isfinite(c)) throw InputError(who + ": damping c must be non-negative");
  if (length0 && !(*length0 >= 0)) throw InputError(who + ": length0 must be non-negative");
}

void SpringDamper::bind(const DofMap& dofs, SparseAssembler& pattern) {
  m1_.resolve(dofs);
  m2_.resolve(dofs);
  for (int i = 0; i < 5; ++i) {
    idx_[i] = m1_.idx[i];
    idx_[5 + i] = m2_.idx[i];
  }
  block_ = pattern.addBlock(idx_);
}

void SpringDamper::initialize(State& s) const {
  if (l0_) return;
  const auto lf = lengthAndForce(s.eval());  // with k only: the initial length
  l0_ = lf[0];
}

template <class S>
void SpringDamper::kernel(const S* q, const S* qd, double t, S* r) const {
  using std::sqrt;
  S p1x, p1y, a1, p2x, p2y, a2, d1[10], d2[10], da1[5], da2[5];
  kernels::markerPose(m1_, q, t, p1x, p1y, a1, d1, da1);
  kernels::markerPose(m2_, q + 5, t, p2x, p2y, a2, d2, da2);
  const S dx = p2x - p1x, dy = p2y - p1y;
  S vx = 0.0 * q[0], vy = vx;  // ḋ = dp2 q̇2 − dp1 q̇1 (+ motion of ground markers)
  for (int i = 0; i < 5; ++i) {
    vx += d2[i] * qd[5 + i] - d1[i] * qd[i];
    vy += d2[5 + i] * qd[5 + i] - d1[5 + i] * qd[i];
  }
  if (m2_.gx) vx += m2_.gx->eval(t).v;
  if (m2_.gy) vy += m2_.gy->eval(t).v;
  if (m1_.gx) vx -= m1_.gx->eval(t).v;
  if (m1_.gy) vy -= m1_.gy->eval(t).v;
  const S l = sqrt(dx * dx + dy * dy + 1e-300);
  const S ex = dx / l, ey = dy / l;
  const S f = k_ * (l - *l0_) + c_ * (ex * vx + ey * vy);
  for (int i = 0; i < 5; ++i) {
    r[i] += -f * (ex * d1[i] + ey * d1[5 + i]);
    r[5 + i] += f * (ex * d2[i] + ey * d2[5 + i]);
  }
}

void SpringDamper::addResidual(const Eval& e, double* r) const {
  double q[N], qd[N], re[N] = {0};
  for (int i = 0; i < N; ++i) {
    q[i] = idx_[i] >= 0 ? e.z[idx_[i]] : 0.0;
    qd[i] = idx_[i] >= 0 ? e.zd[idx_[i]] : 0.0;
  }
  kernel(q, qd, e.t, re);
  for (int i = 0; i < N; ++i)
    if (idx_[i] >= 0) r[idx_[i]] += re[i];
}

void SpringDamper::addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const {
  double q[N], qd[N], zero[N] = {0}, Je[N * N];
  for (int i = 0; i < N; ++i) {
    q[i] = idx_[i] >= 0 ? e.z[idx_[i]] : 0.0;
    qd[i] = idx_[i] >= 0 ? e.zd[idx_[i]] : 0.0;
  }
  localJacobian<N>(
      q, qd, zero, c, [&](const auto* x, const auto* xd, const auto*, auto* r) { kernel(x, xd, e.t, r); }, Je);
  J.add(block_, Je);
}

std::array<double, 2> SpringDamper::lengthAndForce(const Eval& e) const {
  double q[N];
  for (int i = 0; i < N; ++i) q[i] = idx_[i] >= 0 ? e.z[idx_[i]] : 0.0;
  double p1x, p1y, a1, p2x, p2y, a2, d1[10], d2[10], da1[5], da2[5];
  kernels::markerPose(m1_, q, e.t, p1x, p1y, a1, d1, da1);
  kernels::markerPose(m2_, q + 5, e.t, p2x, p2y, a2, d2, da2);
  const double l = std::hypot(p2x - p1x, p2y - p1y);
  return {l, l0_ ? k_ * (l - *l0_) : 0.0};
}

ElementEnergy SpringDamper::energy(const Eval&) const { return {}; }  // its work is in the Load channel

void SpringDamper::draw(const Eval& e, Drawing& d) const {
  double q[N];
  for (int i = 0; i < N; ++i) q[i] = idx_[i] >= 0 ? e.z[idx_[i]] : 0.0;
  double p1x, p1y, a1, p2x, p2y, a2, d1[10], d2[10], da1[5], da2[5];
  kernels::markerPose(m1_, q, e.t, p1x, p1y, a1, d1, da1);
  kernels::markerPose(m2_, q + 5, e.t, p2x, p2y, a2, d2, da2);
  const int a = d.addPoint(p1x, p1y), b = d.addPoint(p2x, p2y);
  d.addCell(Drawing::CellType::Line, {a, b});
}

std::vector<std::string> SpringDamper::reactionFields() const { return {"length", "force"}; }

double SpringDamper::reaction(int id, const Eval& e, const double*) const { return lengthAndForce(e)[id]; }

}  // namespace slidebeam
