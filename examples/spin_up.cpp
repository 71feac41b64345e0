// The spin-up manoeuvre (models/benchmarks/spin_up.xml) in C++: a beam clamped to a hub
// whose rotation is prescribed, φ(t) = (w/T)(t²/2 + (T/2π)²(cos(2πt/T) − 1)) for t < T
// and w (t − T/2) after.
#include <cmath>

#include "constraints/joint.h"
#include "constraints/prescribed_coordinates.h"
#include "elements/beam_ge2d.h"
#include "elements/beam_sensor.h"
#include "elements/body_sensor.h"
#include "elements/rigid_body2d.h"
#include "examples/examples.h"
#include "output/reaction_sensor.h"

namespace slidebeam::examples {

Model spinUp(const SpinUpParameters& p) {
  Model m;
  RigidBody2D::Shape disc;
  disc.kind = RigidBody2D::Shape::Kind::Circle;
  disc.r = 0.3;
  auto& hub = m.add<RigidBody2D>("hub", 100.0, 10.0, std::array<double, 3>{0.0, 0.0, 0.0}, disc);
  // The hub's rotation, written as in the scene (an expression of t with its rate and
  // acceleration); a C++ callable works as well (timeFunction([](double t) {...})).
  ParameterSet par;
  par.set("w", p.w);
  par.set("T", p.T);
  auto rotation = std::make_shared<ExpressionFunction>(
      "t < T ? w/T*(t^2/2 + (T/(2*pi))^2*(cos(2*pi*t/T) - 1)) : w*(t - T/2)", par,
      "t < T ? w/T*(t - T/(2*pi)*sin(2*pi*t/T)) : w", "t < T ? w/T*(1 - cos(2*pi*t/T)) : 0");
  using Item = PrescribedCoordinates::Item;
  m.add<PrescribedCoordinates>("hub_x",
                               std::vector<Item>{{hub.coord(0), std::make_shared<ConstantFunction>(0.0), "x"}});
  m.add<PrescribedCoordinates>("hub_y",
                               std::vector<Item>{{hub.coord(1), std::make_shared<ConstantFunction>(0.0), "y"}});
  m.add<PrescribedCoordinates>("hub_rotation", std::vector<Item>{{hub.coord(2), rotation, "phi"}});

  const BeamSection section{2.8e7, 1e7, 1.4e4, 1.2, 6e-4};
  auto& beam = m.add<BeamGE2D>("beam", section, BeamGE2D::mesh({0.0, 0.0}, {p.L, 0.0}, p.n, 0.0));
  auto& clamp = m.add<Joint>("clamp", Joint::Type::Rigid, MarkerSpec::on(hub.attachmentAt(0.0), 0, 0, 0),
                             MarkerSpec::on(beam.attachmentAt(0.0), 0, 0, 0), 0.0);

  auto& tip = m.addSensor<BeamSensor>("tip", beam, BeamSensor::Where::Xi, p.L, std::vector<std::string>{"x", "y"});
  tip.setFrame(&hub);
  m.addSensor<BodySensor>("hub", hub, std::vector<std::string>{"phi", "omega"});
  m.addSensor<ReactionSensor>("root", clamp, clamp.defaultReactionFields());

  // The rigid clamp to the driven hub is an index-3 constraint: generalized-α.
  IntegratorOptions dynamics;
  dynamics.scheme = IntegratorOptions::Scheme::GeneralizedAlpha;
  dynamics.rhoInf = 0.9;
  dynamics.dt = p.dt;
  m.addDynamic(dynamics, p.tEnd);
  m.output().vtkEvery = 0.25;
  return m;
}

}  // namespace slidebeam::examples

#ifdef SLIDEBEAM_EXAMPLE_MAIN
int main() {
  slidebeam::Model m = slidebeam::examples::spinUp();
  return slidebeam::examples::runExample(m, "spin_up");
}
#endif
