// Beam sensors: fields (u1, u2, theta, X, x, y) of a beam at a fixed ξ, at a domain
// boundary, at the material point currently at an axial position (a spatially fixed
// section), or of a given material point; and domain lengths.
#pragma once
#include "elements/beam2d.h"
#include "output/sensor.h"

namespace slidebeam {

class BeamSensor final : public Sensor {
 public:
  enum class Where { Xi, Boundary, Axial, Material, Domain };
  /// `fields` ⊂ {u1, u2, theta, X, x, y} (Domain: {length, elements}); `where` and `value` say
  /// where: ξ [m], boundary number, axial position [m] in the beam frame, material X [m]
  /// or domain number. Unavailable values (a material point outside the modelled part)
  /// are NaN, written as empty cells.
  BeamSensor(std::string name, const Beam2D& beam, Where where, double value, std::vector<std::string> fields);
  std::vector<std::string> components() const override { return fields_; }
  void evaluate(const SensorContext& c, std::vector<double>& out) const override;
  /// Valid field names for a location kind.
  static std::vector<std::string> validFields(Where w);
  /// Report x, y in the frame of a rigid body (relative to its centre, along its axes).
  void setFrame(const class RigidBody2D* body) { frame_ = body; }

 private:
  double locate(const Eval& e) const;  // ξ of the sensed point, NaN if none
  const Beam2D& beam_;
  Where where_;
  double value_;
  std::vector<std::string> fields_;
  const class RigidBody2D* frame_ = nullptr;
};

}  // namespace slidebeam
