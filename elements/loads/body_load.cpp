#include "elements/loads/body_load.h"

#include <cmath>

namespace slidebeam {

BodyLoad::BodyLoad(std::string name, const RigidBody2D& body, std::array<double, 3> value, std::array<double, 2> point,
                   TimeFunctionPtr scale)
    : Load(std::move(name), std::move(scale)), body_(body), F_(value), p_(point) {}

void BodyLoad::bind(const DofMap&, SparseAssembler& pattern) {
  for (int c = 0; c < 3; ++c) idx_[c] = body_.index(c);
  block_ = pattern.addBlock(idx_);
}

void BodyLoad::addResidual(const Eval& e, double* r) const {
  const double s = factor(e), phi = e.z[idx_[2]], c = std::cos(phi), sn = std::sin(phi);
  const double ax = c * p_[0] - sn * p_[1], ay = sn * p_[0] + c * p_[1];  // lever arm R(φ) l
  r[idx_[0]] -= s * F_[0];
  r[idx_[1]] -= s * F_[1];
  r[idx_[2]] -= s * (F_[2] + ax * F_[1] - ay * F_[0]);
}

void BodyLoad::addJacobian(const Eval& e, const JacobianCoefficients& jc, SparseAssembler& J) const {
  const double s = factor(e), phi = e.z[idx_[2]], c = std::cos(phi), sn = std::sin(phi);
  // ∂/∂φ of −(ax F2 − ay F1): ∂ax/∂φ = −ay, ∂ay/∂φ = ax.
  const double ax = c * p_[0] - sn * p_[1], ay = sn * p_[0] + c * p_[1];
  double Je[9] = {0};
  Je[2 + 3 * 2] = -jc.k * s * (-ay * F_[1] - ax * F_[0]);
  J.add(block_, Je);
}

}  // namespace slidebeam
