// Joints between two markers (ground, rigid body, beam node), enforced with multipliers:
//   revolute:  p1 − p2 = 0                       (2 rows)
//   rigid:     p1 − p2 = 0,  α1 − α2 − α0 = 0     (3 rows; a clamp)
//   prismatic: n1·(p2 − p1) = 0,  α1 − α2 − α0 = 0 (2 rows; slides along marker 1's axis)
// with p, α the markers' global positions and angles, n1 = (−sin α1, cos α1), and α0 the
// angle offset (default 0). The markers must satisfy the joint at the start (checked).
#pragma once
#include "core/component.h"
#include "core/marker.h"

namespace slidebeam {

class Joint final : public Component {
 public:
  enum class Type { Revolute, Rigid, Prismatic };
  static constexpr int N = 11;  ///< local layout: marker 1 (5), marker 2 (5), λ

  Joint(std::string name, Type type, MarkerSpec m1, MarkerSpec m2, double angleOffset, DofMap& dofs);
  std::string typeName() const override { return "joint"; }
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;
  void checkInitial(const Eval& e) const override;
  WorkChannel workChannel() const override { return WorkChannel::Support; }
  std::string multiplierLabel(int i) const override;
  bool reactionsAreConstraintForces() const override { return true; }
  /// Reactions lambda_<row> for every row (the multipliers; rows as rowName()).
  std::vector<std::string> reactionFields() const override;
  double reaction(int id, const Eval& e, const double* residual) const override;
  /// Name of row i: "x", "y", "rotation" or "normal".
  std::string rowName(int i) const;
  int rows() const { return type_ == Type::Revolute ? 2 : type_ == Type::Rigid ? 3 : 2; }
  /// Multiplier of row i (the joint's reaction in the row's direction, with the sign
  /// convention r += C_Qᵀ λ).
  double lambda(int i, const Eval& e) const { return e.z[idx_[i][N - 1]]; }
  /// Constraint value of row i (for checks).
  double violation(int i, const Eval& e) const;

 private:
  struct Row;
  Type type_;
  MarkerSpec m1_, m2_;
  double a0_;
  MultId mult0_;
  std::vector<std::array<int, N>> idx_;
  std::vector<BlockId> blocks_;
};

}  // namespace slidebeam
