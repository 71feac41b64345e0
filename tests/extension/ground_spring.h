// A new element written the way a newcomer would: a linear spring from one coordinate to
// ground, r_i += k (q_i − q0), with its own scene tag. Nothing in slidebeam's own code
// knows of it; tests/unit/test_extension.cpp registers the tag with one line and runs it
// from XML and from C++.
#pragma once
#include "core/component.h"
#include "scene/loader.h"

namespace slidebeam::extension {

class GroundSpring final : public Component {
 public:
  /// Spring of stiffness k [N/m] on coordinate `coord`, unstretched at q = q0.
  GroundSpring(std::string name, CoordId coord, double k, double q0);
  std::string typeName() const override { return "groundSpring"; }
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;
  ElementEnergy energy(const Eval& e) const override;
  WorkChannel workChannel() const override { return WorkChannel::Internal; }
  /// Reaction column "force" [N], the force on the coordinate.
  std::vector<std::string> reactionFields() const override { return {"force"}; }
  double reaction(int id, const Eval& e, const double* residual) const override;

 private:
  CoordId coord_;
  double k_, q0_;
  int idx_ = -1;
  BlockId block_;
};

/// <groundSpring name="..." mass="m" coordinate="x|y" k="..."/>: on a pointMass.
void groundSpringTag(const Tag& t, SceneBuilder& b);

}  // namespace slidebeam::extension
