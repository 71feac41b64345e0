// Sensors of rigid bodies (pose and rates) and of the whole model's momentum.
#pragma once
#include "elements/rigid_body2d.h"
#include "output/sensor.h"

namespace slidebeam {

class BodySensor final : public Sensor {
 public:
  BodySensor(std::string name, const RigidBody2D& body, std::vector<std::string> fields)
      : Sensor(std::move(name)), body_(body), fields_(std::move(fields)) {}
  static std::vector<std::string> validFields() { return {"x", "y", "phi", "vx", "vy", "omega"}; }
  std::vector<std::string> components() const override { return fields_; }
  void evaluate(const SensorContext& c, std::vector<double>& out) const override;

 private:
  const RigidBody2D& body_;
  std::vector<std::string> fields_;
};

/// Linear momentum px, py [kg m/s] and angular momentum L about the origin [kg m²/s].
class MomentumSensor final : public Sensor {
 public:
  using Sensor::Sensor;
  std::vector<std::string> components() const override { return {"px", "py", "L"}; }
  void evaluate(const SensorContext& c, std::vector<double>& out) const override;
};

}  // namespace slidebeam
