#include "constraints/boundary_reaction_term.h"

#include <cmath>

#include "core/autodiff.h"

namespace slidebeam {

void BoundaryReactionTerm::bind(const SlidingBeam2D& beam, double xi, int multIndex, const FrameSpec& frame,
                                SparseAssembler& pattern) {
  P_ = BeamPoint::at(beam, xi);
  for (int i = 0; i < BeamPoint::N; ++i) idx_[i] = P_.idx[i];
  idx_[BeamPoint::N] = multIndex;
  idx_[BeamPoint::N + 1] = frame.body[2];
  const auto e1 = beam.toGlobal(1.0, 0.0);
  beta_ = std::atan2(e1[1], e1[0]);
  frame_ = &frame;
  block_ = pattern.addBlock(idx_);
}

template <class S>
void BoundaryReactionTerm::kernel(const S* loc, double t, S* r) const {
  using std::cos;
  using std::sin;
  S U[3], dU[3], dX[2];
  kernels::beamPointKinematics(P_, loc, U, dU, dX);
  const S& lam = loc[BeamPoint::N];
  const S qb[3] = {0.0 * lam, 0.0 * lam, loc[BeamPoint::N + 1]};
  S ox, oy, ang;
  kernels::framePose(*frame_, qb, frame_->offsetAt(t), ox, oy, ang);
  const S ab = ang - beta_;  // frame angle in the beam frame; normal n = (−sin, cos)
  const S g = -lam * (-sin(ab) * dU[0] + cos(ab) * dU[1]);
  r[12] += g * dX[0];
  r[13] += g * dX[1];
}

void BoundaryReactionTerm::gather(const Eval& e, double* loc) const {
  for (int i = 0; i < N; ++i) loc[i] = idx_[i] >= 0 ? e.z[idx_[i]] : 0.0;
}

void BoundaryReactionTerm::addResidual(const Eval& e, double* r) const {
  double loc[N], re[N] = {0};
  gather(e, loc);
  kernel(loc, e.t, re);
  for (int i = 0; i < N; ++i)
    if (idx_[i] >= 0) r[idx_[i]] += re[i];
}

void BoundaryReactionTerm::addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const {
  if (c.k == 0.0) return;
  double loc[N], zero[N] = {0}, Je[N * N];
  gather(e, loc);
  localJacobian<N>(
      loc, zero, zero, c, [&](const auto* q, const auto*, const auto*, auto* r) { kernel(q, e.t, r); }, Je);
  J.add(block_, Je);
}

double BoundaryReactionTerm::force(const Eval& e) const {
  double loc[N], re[N] = {0};
  gather(e, loc);
  kernel(loc, e.t, re);
  return re[12] + re[13];
}

}  // namespace slidebeam
