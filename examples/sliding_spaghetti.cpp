// The extended sliding spaghetti (models/paper/sliding_spaghetti.xml) in C++: a beam of
// 6 m, 1 m of it inside a guide, first bent statically by its weight, then retrieved by
// a prescribed acceleration of its left end until it slides into the guide at 1 m/s.
#include "constraints/prescribed_coordinates.h"
#include "constraints/prismatic_guide.h"
#include "elements/beam_sensor.h"
#include "elements/loads/distributed_load.h"
#include "elements/sliding_beam2d.h"
#include "examples/examples.h"

namespace slidebeam::examples {

Model slidingSpaghetti(const SpaghettiParameters& p) {
  Model m;
  const BeamSection section = BeamSection::fromMaterial(1e7, 0.0, 5.0 / 6.0, 1e3, 1.0, 0.2);
  auto& beam = m.add<SlidingBeam2D>(
      "beam", section, std::vector<SlidingBeam2D::DomainSpec>{{"inside", 1.0, p.nIn, {}}, {"outside", 5.0, p.nOut, {}}},
      std::nullopt, 0.0, 0.0, 0.0);
  // The left end is pulled back: s'' = −2 a0 t/T, then −2 a0 (1 − t/T), then 0.
  const double a0 = p.a0, T = p.T;
  auto retrieval = std::make_shared<IntegratedAcceleration>(
      [a0, T](double t) { return t < T / 2 ? -2 * a0 * t / T : (t < T ? -2 * a0 * (1 - t / T) : 0.0); }, 0.0, 0.0, 0.0);
  m.add<PrescribedCoordinates>(
      "tip_motion", std::vector<PrescribedCoordinates::Item>{{beam.coord(beam.nodeAt(0.0), 0), retrieval, "u1"}});
  PrismaticGuide::Options guide;
  guide.openingTerm = p.openingTerm;
  m.add<PrismaticGuide>("guide", beam, beam.domainIndex("inside"), FrameSpec::ground(1.0, 0.0, 0.0), guide);
  m.add<DistributedLoad>("weight", beam, 0, beam.numElements() - 1, std::array<double, 3>{0.0, -200.0, 0.0}, nullptr);

  using W = BeamSensor::Where;
  m.addSensor<BeamSensor>("tip", beam, W::Xi, 6.0, std::vector<std::string>{"u1", "u2"});
  m.addSensor<BeamSensor>("opening", beam, W::Boundary, 1, std::vector<std::string>{"X"});
  m.addSensor<BeamSensor>("retrieval", beam, W::Xi, 0.0, std::vector<std::string>{"u1"});
  m.addSensor<BeamSensor>("outside", beam, W::Domain, beam.domainIndex("outside"), std::vector<std::string>{"length"});

  StaticOptions statics;
  statics.loadSteps = 10;
  m.addStatic(statics);
  IntegratorOptions dynamics;
  dynamics.scheme = IntegratorOptions::Scheme::Trapezoidal;
  dynamics.dt = p.dt;
  dynamics.newton.matrixCost = 12;  // as the shipped scene: a new matrix for 12 residuals (T-67)
  m.addDynamic(dynamics, p.tEnd);
  m.output().vtkEvery = 0.05;
  return m;
}

}  // namespace slidebeam::examples

#ifdef SLIDEBEAM_EXAMPLE_MAIN
int main() {
  slidebeam::Model m = slidebeam::examples::slidingSpaghetti();
  return slidebeam::examples::runExample(m, "sliding_spaghetti");
}
#endif
