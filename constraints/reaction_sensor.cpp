#include "constraints/reaction_sensor.h"

#include <limits>

#include "constraints/joint.h"
#include "constraints/moving_support.h"
#include "constraints/spring_damper.h"
#include "constraints/prescribed_coordinates.h"
#include "constraints/prismatic_guide.h"

namespace slidebeam {

ReactionSensor::ReactionSensor(std::string name, const PrescribedCoordinates& c, bool lambdaToo)
    : Sensor(std::move(name)), prescribed_(&c) {
  for (const auto& it : c.items()) fields_.push_back(it.component);
  if (lambdaToo)
    for (const auto& it : c.items()) fields_.push_back("lambda_" + it.component);
}

ReactionSensor::ReactionSensor(std::string name, const MovingSupport& s, std::vector<std::string> fields)
    : Sensor(std::move(name)), support_(&s), fields_(std::move(fields)) {}

ReactionSensor::ReactionSensor(std::string name, const PrismaticGuide& g, std::vector<std::string> fields)
    : Sensor(std::move(name)), guide_(&g), fields_(std::move(fields)) {}

ReactionSensor::ReactionSensor(std::string name, const Joint& j) : Sensor(std::move(name)), joint_(&j) {
  for (int i = 0; i < j.rows(); ++i) fields_.push_back("lambda_" + j.rowName(i));
}

ReactionSensor::ReactionSensor(std::string name, const SpringDamper& s)
    : Sensor(std::move(name)), spring_(&s), fields_{"length", "force"} {}

void ReactionSensor::evaluate(const SensorContext& c, std::vector<double>& out) const {
  const Eval e = c.state.eval();
  if (joint_) {
    for (int i = 0; i < joint_->rows(); ++i) out.push_back(joint_->lambda(i, e));
    return;
  }
  if (spring_) {
    const auto lf = spring_->lengthAndForce(e);
    out.insert(out.end(), {lf[0], lf[1]});
    return;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (prescribed_) {
    const int n = static_cast<int>(prescribed_->items().size());
    for (int i = 0; i < n; ++i) out.push_back((*c.residual)[prescribed_->index(i)]);
    if (static_cast<int>(fields_.size()) > n)
      for (int i = 0; i < n; ++i) out.push_back(-(*c.residual)[prescribed_->index(i)]);
    return;
  }
  for (const auto& f : fields_) {
    if (support_) {
      const FrameRowKind k = f == "lambda_axial" ? FrameRowKind::Axial
                             : f == "lambda_transverse" ? FrameRowKind::Transverse : FrameRowKind::Rotation;
      out.push_back(support_->lambda(k, e).value_or(nan));
    } else {
      if (f == "lambda_axial") out.push_back(guide_->lambdaAxial(e));
      else if (f == "lambda_opening") out.push_back(guide_->lambdaOpening(e));
      else if (f == "normal_force") out.push_back(guide_->normalForce(e));
      else out.push_back(guide_->openingTermForce(e));
    }
  }
}

}  // namespace slidebeam
