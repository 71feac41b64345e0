// A vehicle crossing a flexible bridge (models/demos/vehicle_bridge.xml) in C++. The
// bridge is a sliding beam whose interior boundary follows the wheel: a MovingSupport on
// the wheel holds the material point under it and carries the contact force.
#include <cmath>

#include "constraints/moving_support.h"
#include "constraints/prescribed_coordinates.h"
#include "elements/beam_sensor.h"
#include "elements/body_sensor.h"
#include "elements/forces/spring_damper.h"
#include "elements/rigid_body2d.h"
#include "elements/sliding_beam2d.h"
#include "examples/examples.h"
#include "output/reaction_sensor.h"

namespace slidebeam::examples {

Model vehicleBridge(const VehicleBridgeParameters& p) {
  Model m;
  const BeamSection section{1e10, 1e10, 1e6, 100.0, 1e-3};
  auto& bridge = m.add<SlidingBeam2D>(
      "bridge", section,
      std::vector<SlidingBeam2D::DomainSpec>{{"left", p.L / 2, p.n / 2, 0.0}, {"right", p.L / 2, p.n / 2, p.x0}},
      std::nullopt, 0.0, 0.0, 0.0);
  using Item = PrescribedCoordinates::Item;
  auto zero = std::make_shared<ConstantFunction>(0.0);
  const int left = bridge.nodeAt(0.0), right = bridge.nodeAt(p.L);
  m.add<PrescribedCoordinates>(
      "left_pin", std::vector<Item>{{bridge.coord(left, 0), zero, "u1"}, {bridge.coord(left, 1), zero, "u2"}});
  m.add<PrescribedCoordinates>("right_pin", std::vector<Item>{{bridge.coord(right, 1), zero, "u2"}});

  RigidBody2D::Shape wheelShape, box;
  wheelShape.kind = RigidBody2D::Shape::Kind::Circle;
  wheelShape.r = 0.05;
  box.w = 0.8;
  box.h = 0.3;
  auto& wheel = m.add<RigidBody2D>("wheel", 1.0, 0.01, std::array<double, 3>{p.x0, 0.0, 0.0}, wheelShape);
  auto& vehicle = m.add<RigidBody2D>("vehicle", p.M, p.M * 0.25 / 12, std::array<double, 3>{p.x0, p.h, 0.0}, box);
  // x(t): a cosine ramp of the speed to v over Tr, then uniform motion (as in the scene).
  ParameterSet par;
  par.set("x0", p.x0);
  par.set("v", p.v);
  par.set("Tr", p.Tr);
  auto travel = std::make_shared<ExpressionFunction>("t < Tr ? x0 + 0.5*v*(t - Tr/pi*sin(pi*t/Tr)) : x0 + v*(t - Tr/2)",
                                                     par, "t < Tr ? 0.5*v*(1 - cos(pi*t/Tr)) : v",
                                                     "t < Tr ? 0.5*v*pi/Tr*sin(pi*t/Tr) : 0");
  m.add<PrescribedCoordinates>("wheel_x", std::vector<Item>{{wheel.coord(0), travel, "x"}});
  m.add<PrescribedCoordinates>("wheel_rotation", std::vector<Item>{{wheel.coord(2), zero, "phi"}});
  m.add<PrescribedCoordinates>("vehicle_x", std::vector<Item>{{vehicle.coord(0), travel, "x"}});
  m.add<PrescribedCoordinates>("vehicle_rotation", std::vector<Item>{{vehicle.coord(2), zero, "phi"}});
  auto& suspension = m.add<SpringDamper>("suspension", MarkerSpec::on(wheel.attachmentAt(0.0), 0, 0, 0),
                                         MarkerSpec::on(vehicle.attachmentAt(0.0), 0, 0, 0), p.k, p.c, std::nullopt);
  MovingSupport::Options contactRows;
  contactRows.axial = contactRows.transverse = true;
  auto& contact =
      m.add<MovingSupport>("contact", bridge, bridge.boundaryXi(1),
                           FrameSpec::onBodyAt({wheel.coord(0), wheel.coord(1), wheel.coord(2)}, 0, 0, 0), contactRows);
  m.addGravity({0.0, -p.g});

  m.addSensor<BeamSensor>("mid", bridge, BeamSensor::Where::Material, p.L / 2, std::vector<std::string>{"u2"});
  m.addSensor<BodySensor>("vehicle", vehicle, std::vector<std::string>{"x", "y", "vy"});
  m.addSensor<ReactionSensor>("contact", contact, contact.defaultReactionFields());
  m.addSensor<ReactionSensor>("suspension", suspension, suspension.defaultReactionFields());

  StaticOptions statics;
  statics.loadSteps = 1;
  m.addStatic(statics);
  IntegratorOptions dynamics;
  dynamics.scheme = IntegratorOptions::Scheme::GeneralizedAlpha;
  dynamics.rhoInf = 0.9;
  dynamics.dt = p.dt;
  m.addDynamic(dynamics, p.tEnd());
  m.output().vtkEvery = 0.02;
  return m;
}

}  // namespace slidebeam::examples

#ifdef SLIDEBEAM_EXAMPLE_MAIN
int main() {
  slidebeam::Model m = slidebeam::examples::vehicleBridge();
  return slidebeam::examples::runExample(m, "vehicle_bridge");
}
#endif
