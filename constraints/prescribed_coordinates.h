// Nodal coordinate constraints: clamps, pins and prescribed displacements or rotations
// (docs/theory.md §T-7.1). The coordinates are eliminated (driven by a
// time function), not enforced by multipliers: index-3 multipliers oscillate under the
// trapezoidal rule, while the residual row of an eliminated coordinate is its exact
// generalized reaction R = r_j (the support force on the model). The equivalent
// multiplier is λ = −R.
#pragma once
#include <vector>

#include "core/component.h"

namespace slidebeam {

class PrescribedCoordinates final : public Component {
 public:
  struct Item {
    CoordId coord;
    TimeFunctionPtr f;
    std::string component;  ///< label for sensors ("u1")
    LoadControl control{};  ///< scaled by the static load factor when controlled
  };
  PrescribedCoordinates(std::string name, std::vector<Item> items);
  std::string typeName() const override { return "prescribe"; }
  void prepare(DofMap& dofs) override;
  void bind(const DofMap& dofs, SparseAssembler&) override;
  void addResidual(const Eval&, double*) const override {}
  void addJacobian(const Eval&, const JacobianCoefficients&, SparseAssembler&) const override {}
  bool reactionsAreConstraintForces() const override { return true; }
  /// Reactions: `reaction` gives one column per coordinate, R_j = r_j [N or N m] (the
  /// force the support exerts on the model, named by the coordinate); `lambda` adds
  /// λ_j = −R_j as lambda_<coordinate>. The reaction columns are always written.
  std::vector<std::string> reactionFields() const override;
  std::vector<std::string> defaultReactionFields() const override { return {"reaction"}; }
  std::vector<ReactionColumn> reactionColumns(const std::vector<std::string>& fields) const override;
  bool reactionsNeedResidual() const override { return true; }
  double reaction(int id, const Eval& e, const double* residual) const override;
  const std::vector<Item>& items() const { return items_; }
  /// Unified index of item i (valid after bind).
  int index(int i) const { return idx_.at(i); }

 private:
  std::vector<Item> items_;
  std::vector<int> idx_;
};

}  // namespace slidebeam
