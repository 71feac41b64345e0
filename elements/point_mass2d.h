// PointMass2D: a particle with mass m [kg] and absolute position coordinates (x, y) [m].
#pragma once
#include <array>

#include "core/component.h"

namespace slidebeam {

class PointMass2D final : public Component {
 public:
  /// Throws InputError unless m > 0.
  PointMass2D(std::string name, double mass, double x0, double y0, DofMap& dofs);
  std::string typeName() const override { return "pointMass"; }
  CoordId coord(int c) const { return c0_ + c; }
  double mass() const { return m_; }
  std::array<double, 2> initialPosition() const { return {x0_, y0_}; }
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void initialize(State& s) const override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;
  ElementEnergy energy(const Eval& e) const override;
  Momentum momentum(const Eval& e) const override;
  /// Gravity m g on the particle.
  std::unique_ptr<Component> weight(const std::string& name, std::array<double, 2> g,
                                    std::shared_ptr<const TimeFunction> scale) const override;
  void draw(const Eval& e, Drawing& d) const override;
  std::string coordinateLabel(int i) const override;

 private:
  double m_, x0_, y0_;
  CoordId c0_;
  int idx_[2] = {-1, -1};
  BlockId block_;
};

}  // namespace slidebeam
