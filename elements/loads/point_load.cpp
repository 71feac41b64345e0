#include "elements/loads/point_load.h"

#include "core/autodiff.h"
#include "core/errors.h"

namespace slidebeam {
namespace {

template <class S>
void pointLoadResidual(const BeamPoint& P, const double* F, double factor, const S* loc, S* r) {
  for (int c = 0; c < 3; ++c) {
    r[c] -= factor * (1.0 - P.s) * F[c];
    r[3 + c] -= factor * P.s * F[c];
  }
  if (!P.stretched()) return;
  S U[3], dU[3], dX[2];
  kernels::beamPointKinematics(P, loc, U, dU, dX);
  const S g = factor * (F[0] * dU[0] + F[1] * dU[1] + F[2] * dU[2]);
  r[12] += g * dX[0];
  r[13] += g * dX[1];
}

}  // namespace

PointLoad::PointLoad(std::string name, const Beam2D& beam, double xi, std::array<double, 3> value,
                     TimeFunctionPtr scale)
    : Load(std::move(name), std::move(scale)), beam_(beam), xi_(xi) {
  const auto fb = beam.toBeamFrame(value[0], value[1]);
  F_[0] = fb[0];
  F_[1] = fb[1];
  F_[2] = value[2];
}

void PointLoad::bind(const DofMap&, SparseAssembler& pattern) {
  P_ = BeamPoint::at(beam_, xi_);
  block_ = pattern.addBlock(P_.idx);
}

void PointLoad::addResidual(const Eval& ev, double* r) const {
  const double s = factor(ev);
  if (s == 0.0) return;
  double loc[BeamPoint::N], re[BeamPoint::N] = {0};
  P_.gather(ev.z, loc);
  pointLoadResidual(P_, F_, s, loc, re);
  for (int i = 0; i < BeamPoint::N; ++i)
    if (P_.idx[i] >= 0) r[P_.idx[i]] += re[i];
}

void PointLoad::addJacobian(const Eval& ev, const JacobianCoefficients& c, SparseAssembler& J) const {
  const double s = factor(ev);
  if (s == 0.0 || !P_.stretched() || c.k == 0.0) return;
  double loc[BeamPoint::N], zero[BeamPoint::N] = {0}, Je[BeamPoint::N * BeamPoint::N];
  P_.gather(ev.z, loc);
  localJacobian<BeamPoint::N>(
      loc, zero, zero, c, [&](const auto* q, const auto*, const auto*, auto* r) { pointLoadResidual(P_, F_, s, q, r); },
      Je);
  J.add(block_, Je);
}

NodalLoad::NodalLoad(std::string name, std::vector<CoordId> coords, std::vector<double> values, TimeFunctionPtr scale)
    : Load(std::move(name), std::move(scale)), coords_(std::move(coords)), values_(std::move(values)) {
  require(coords_.size() == values_.size(), "NodalLoad: coordinate and value counts differ");
}

void NodalLoad::bind(const DofMap& dofs, SparseAssembler&) {
  idx_.clear();
  for (CoordId c : coords_) idx_.push_back(dofs.index(c));
}

void NodalLoad::addResidual(const Eval& ev, double* r) const {
  const double s = factor(ev);
  for (std::size_t i = 0; i < idx_.size(); ++i) r[idx_[i]] -= s * values_[i];
}

}  // namespace slidebeam
