// RigidBody2D, joints, spring-dampers, body loads and body-mounted guides/supports:
// exact tangents against finite differences on random states. Models are built through
// the C++ API.
#include <gtest/gtest.h>

#include <cmath>

#include "constraints/joint.h"
#include "constraints/moving_support.h"
#include "constraints/prismatic_guide.h"
#include "elements/beam_ge2d.h"
#include "elements/forces/spring_damper.h"
#include "elements/loads/body_load.h"
#include "elements/loads/distributed_load.h"
#include "elements/loads/point_load.h"
#include "elements/point_mass2d.h"
#include "elements/rigid_body2d.h"
#include "elements/sliding_beam2d.h"
#include "model/model.h"
#include "tests/support/random_state.h"

namespace slidebeam {
namespace {

void expectExactTangents(Model& m, unsigned seed, double amp = 0.1) {
  m.finalize();
  // Arbitrary (inconsistent) states are fine here.
  test::expectExactTangents(m.system(), m.system().makeState(0.2, false), amp, seed);
}

// Two bodies and a short conventional beam.
struct Bodies {
  RigidBody2D *a, *b;
  BeamGE2D* g;
};
Bodies addBodies(Model& m) {
  return {&m.add<RigidBody2D>("a", 2.0, 0.3, std::array<double, 3>{0.5, -0.2, 0.3}, RigidBody2D::Shape{}),
          &m.add<RigidBody2D>("b", 1.0, 0.1, std::array<double, 3>{1.5, -0.4, -0.2}, RigidBody2D::Shape{}),
          &m.add<BeamGE2D>("g", BeamSection{1e3, 1e3, 5, 1, 1e-2}, BeamGE2D::mesh({2, 0}, {3, 0}, 3, 0.0))};
}
MarkerSpec on(const Attachable& host, double xi, double lx, double ly, double la = 0) {
  return MarkerSpec::on(host.attachmentAt(xi), lx, ly, la);
}

TEST(RigidBodiesAndJoints, RevoluteRigidPrismaticTangents) {
  for (Joint::Type type : {Joint::Type::Revolute, Joint::Type::Rigid, Joint::Type::Prismatic}) {
    Model m;
    const Bodies x = addBodies(m);
    m.add<Joint>("ab", type, on(*x.a, 0, 0.3, 0.1, 0.2), on(*x.b, 0, -0.2, 0.4), 0.0);
    m.add<Joint>("bg", type, on(*x.b, 0, 0.1, 0), on(*x.g, 0.0, 0.1, 0.05), 0.0);
    m.add<Joint>("ga", type, MarkerSpec::ground(0.2, 0.3, 0.5), on(*x.a, 0, 0, 0), 0.0);
    SCOPED_TRACE(static_cast<int>(type));
    expectExactTangents(m, 3);
  }
}

TEST(RigidBodiesAndJoints, SpringDamperAndBodyLoadTangents) {
  Model m;
  const Bodies x = addBodies(m);
  m.add<SpringDamper>("ab", on(*x.a, 0, 0.1, 0.2), on(*x.b, 0, 0, -0.1), 300.0, 7.0, 0.8);
  m.add<SpringDamper>("ground_g", MarkerSpec::ground(0, 1, 0), on(*x.g, 1.0, 0, 0), 50.0, 2.0, std::nullopt);
  m.add<BodyLoad>("F", *x.a, std::array<double, 3>{3, -4, 1}, std::array<double, 2>{0.2, 0.5},
                  timeFunction([](double t) {
                    return TimeValue{1 + t, 1, 0};
                  }));
  auto& pm = m.add<PointMass2D>("pm", 0.7, 0.3, 0.9);
  m.add<NodalLoad>("P", std::vector<CoordId>{pm.coord(0), pm.coord(1)}, std::vector<double>{1, 2}, nullptr);
  EXPECT_EQ(m.addGravity({0, -9.81}), 4);  // a, b, g, pm: each answers for its own mass
  expectExactTangents(m, 5);
}

TEST(RigidBodiesAndJoints, GuideAndSupportOnABodyTangents) {
  Model m;
  auto& hub = m.add<RigidBody2D>("hub", 5.0, 2.0, std::array<double, 3>{0.1, 0.2, 0.1}, RigidBody2D::Shape{});
  auto& s = m.add<SlidingBeam2D>(
      "s", BeamSection{2e3, 8e2, 7, 2, 0.01},
      std::vector<SlidingBeam2D::DomainSpec>{{"in", 1, 3, {}}, {"mid", 2, 4, {}}, {"out", 1, 2, {}}}, std::nullopt, 0.0,
      0.0, 0.0);
  const std::array<CoordId, 3> body{hub.coord(0), hub.coord(1), hub.coord(2)};
  PrismaticGuide::Options guide;
  guide.fixRotation = true;
  m.add<PrismaticGuide>("g", s, 0, FrameSpec::onBodyAt(body, 0.9, -0.1, std::atan2(0.05, 1.0)), guide);
  FrameSpec slider = FrameSpec::onBodyAt(body, 2.8, 0.1, 0.05);
  slider.gx = timeFunction([](double t) { return TimeValue{0.1 * t, 0.1, 0}; });  // moving along the body
  MovingSupport::Options rows;
  rows.transverse = true;
  m.add<MovingSupport>("m", s, s.boundaryXi(2), slider, rows);
  m.add<DistributedLoad>("q", s, 0, s.numElements() - 1, std::array<double, 3>{0, -3, 0}, nullptr);
  expectExactTangents(m, 9, 0.05);
}

}  // namespace
}  // namespace slidebeam
