// RigidBody2D: a planar rigid body with absolute coordinates (x, y) of its centre of mass
// [m] and orientation φ [rad]; mass m [kg] and inertia J [kg m²] about the centre of mass.
// Its shape (box, circle or polygon in the body frame) is for drawing only.
#pragma once
#include <array>
#include <vector>

#include "core/component.h"
#include "core/marker.h"

namespace slidebeam {

class RigidBody2D final : public Component, public Attachable {
 public:
  struct Shape {
    enum class Kind { Box, Circle, Polygon } kind = Kind::Box;
    double w = 0.2, h = 0.2, r = 0.1;           ///< box width/height, circle radius [m]
    std::vector<std::array<double, 2>> points;  ///< polygon vertices in the body frame [m]
  };
  /// Throws InputError unless m > 0 and J > 0.
  RigidBody2D(std::string name, double mass, double inertia, std::array<double, 3> q0, Shape shape, DofMap& dofs);
  std::string typeName() const override { return "rigidBody"; }
  CoordId coord(int c) const { return c0_ + c; }  ///< 0 x, 1 y, 2 φ
  int index(int c) const { return idx_[c]; }
  double mass() const { return m_; }
  double inertia() const { return J_; }
  const std::array<double, 3>& initialPose() const { return q0_; }
  /// Initial rates (vx, vy, ω).
  void setInitialRates(std::array<double, 3> v) { v0_ = v; }

  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void initialize(State& s) const override;
  void addResidual(const Eval& e, double* r) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;
  ElementEnergy energy(const Eval& e) const override;
  Momentum momentum(const Eval& e) const override;
  /// The centre of mass: p = (x, y), α = φ (xi is ignored).
  Attachment attachmentAt(double xi) const override;
  /// Gravity m g at the centre of mass.
  std::unique_ptr<Component> weight(const std::string& name, std::array<double, 2> g,
                                    std::shared_ptr<const TimeFunction> scale) const override;
  void draw(const Eval& e, Drawing& d) const override;
  std::string coordinateLabel(int i) const override;

 private:
  double m_, J_;
  std::array<double, 3> q0_, v0_{0, 0, 0};
  Shape shape_;
  CoordId c0_;
  int idx_[3] = {-1, -1, -1};
  BlockId block_;
};

}  // namespace slidebeam
