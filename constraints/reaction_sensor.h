// Reaction sensors of constraints: multipliers of support and guide rows, and the
// generalized reactions of eliminated (prescribed) coordinates.
#pragma once
#include "core/sensor.h"

namespace slidebeam {

class PrescribedCoordinates;
class MovingSupport;
class PrismaticGuide;
class Joint;
class SpringDamper;

class ReactionSensor final : public Sensor {
 public:
  /// For fix/prescribe: one component per coordinate, the reaction R_j [N or N m] (the
  /// force the support exerts on the model). Optional `lambda` components give λ = −R.
  ReactionSensor(std::string name, const PrescribedCoordinates& c, bool lambdaToo);
  /// For a MovingSupport: lambda_axial, lambda_transverse, lambda_rotation (active rows).
  ReactionSensor(std::string name, const MovingSupport& s, std::vector<std::string> fields);
  /// For a PrismaticGuide: lambda_axial, lambda_opening, normal_force, opening_term.
  ReactionSensor(std::string name, const PrismaticGuide& g, std::vector<std::string> fields);
  /// For a Joint: one multiplier per row (lambda_x, lambda_y, lambda_rotation, or
  /// lambda_normal, lambda_rotation for a prismatic joint).
  explicit ReactionSensor(std::string name, const Joint& j);
  /// For a SpringDamper: length [m] and force [N] (spring part).
  ReactionSensor(std::string name, const SpringDamper& s);
  std::vector<std::string> components() const override { return fields_; }
  void evaluate(const SensorContext& c, std::vector<double>& out) const override;
  bool needsResidual() const override { return prescribed_ != nullptr; }
  static std::vector<std::string> supportFields() { return {"lambda_axial", "lambda_transverse", "lambda_rotation"}; }
  static std::vector<std::string> guideFields() { return {"lambda_axial", "lambda_opening", "normal_force", "opening_term"}; }

 private:
  const PrescribedCoordinates* prescribed_ = nullptr;
  const MovingSupport* support_ = nullptr;
  const PrismaticGuide* guide_ = nullptr;
  const Joint* joint_ = nullptr;
  const SpringDamper* spring_ = nullptr;
  std::vector<std::string> fields_;
};

}  // namespace slidebeam
