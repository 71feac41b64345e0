// The reaction sensor: the reaction columns a component reports about itself
// (Component::reactionFields / reactionColumns / reaction). It works for every
// constraint and force element, present and future, without knowing their types.
#pragma once
#include "core/component.h"
#include "output/sensor.h"

namespace slidebeam {

class ReactionSensor final : public Sensor {
 public:
  /// Columns of `c` selected by `fields` (words of c.reactionFields()); the columns are
  /// resolved once here, so evaluation does no string work.
  ReactionSensor(std::string name, const Component& c, const std::vector<std::string>& fields);
  std::vector<std::string> components() const override;
  void evaluate(const SensorContext& c, std::vector<double>& out) const override;
  bool needsResidual() const override { return component_.reactionsNeedResidual(); }
  bool reportsConstraintForces() const override { return component_.reactionsAreConstraintForces(); }

 private:
  const Component& component_;
  std::vector<ReactionColumn> columns_;
};

}  // namespace slidebeam
