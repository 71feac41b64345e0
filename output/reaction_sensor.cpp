#include "output/reaction_sensor.h"

namespace slidebeam {

ReactionSensor::ReactionSensor(std::string name, const Component& c, const std::vector<std::string>& fields)
    : Sensor(std::move(name)), component_(c), columns_(c.reactionColumns(fields)) {}

std::vector<std::string> ReactionSensor::components() const {
  std::vector<std::string> n;
  for (const auto& col : columns_) n.push_back(col.name);
  return n;
}

void ReactionSensor::evaluate(const SensorContext& c, std::vector<double>& out) const {
  const Eval e = c.state.eval();
  const double* r = c.residual ? c.residual->data() : nullptr;
  for (const auto& col : columns_) out.push_back(component_.reaction(col.id, e, r));
}

}  // namespace slidebeam
