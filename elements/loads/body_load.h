// A force (F1, F2) [N] in the global frame applied at a body-fixed point (lx, ly) [m] of
// a rigid body, plus a moment M [N m]: generalized forces (F, M + (R(φ) l) × F).
#pragma once
#include <array>

#include "elements/loads/load.h"
#include "elements/rigid_body2d.h"

namespace slidebeam {

class BodyLoad final : public Load {
 public:
  BodyLoad(std::string name, const RigidBody2D& body, std::array<double, 3> value, std::array<double, 2> point,
           TimeFunctionPtr scale);
  std::string typeName() const override { return "bodyLoad"; }
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;

 private:
  const RigidBody2D& body_;
  std::array<double, 3> F_;
  std::array<double, 2> p_;
  int idx_[3] = {-1, -1, -1};
  BlockId block_;
};

}  // namespace slidebeam
