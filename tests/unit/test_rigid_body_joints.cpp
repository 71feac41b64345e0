// RigidBody2D, joints, spring-dampers, body loads and body-mounted guides/supports:
// exact tangents against finite differences on random states.
#include <gtest/gtest.h>

#include "tests/support/random_state.h"
#include "tests/support/scene_fixture.h"

namespace slidebeam {
namespace {

void expectExactTangents(const std::string& xml, unsigned seed, double amp = 0.1) {
  Scene sc = test::sceneFromText(xml);
  State s = sc.model.system().makeState(0.2, false);  // arbitrary (inconsistent) states are fine here
  test::perturb(sc.model.system(), s, amp, seed);
  const auto c = test::checkTangents(sc.model.system(), s);
  EXPECT_LT(c.k, 1e-6) << xml;
  EXPECT_LT(c.d, 1e-7) << xml;
  EXPECT_LT(c.m, 1e-7) << xml;
}

const char* kBodies = R"(
  <rigidBody name="a" m="2" J="0.3" position="0.5 -0.2" angle="0.3"/>
  <rigidBody name="b" m="1" J="0.1" position="1.5 -0.4" angle="-0.2"/>
  <beam name="g" start="2 0" end="3 0" elements="3" EA="1e3" GA="1e3" EI="5" rhoA="1" rhoI="1e-2"/>)";

TEST(RigidBodiesAndJoints, RevoluteRigidPrismaticTangents) {
  for (const char* type : {"revolute", "rigid", "prismatic"}) {
    const std::string xml =
        std::string("<scene>") + kBodies + "<joint type=\"" + type +
        "\" body1=\"a\" point1=\"0.3 0.1\" angle1=\"0.2\" body2=\"b\" point2=\"-0.2 0.4\"/>" + "<joint type=\"" + type +
        "\" body1=\"b\" point1=\"0.1 0\" beam2=\"g\" xi2=\"0\" point2=\"0.1 0.05\"/>" + "<joint type=\"" + type +
        "\" point1=\"0.2 0.3\" angle1=\"0.5\" body2=\"a\"/><static/></scene>";
    expectExactTangents(xml, 3);
  }
}

TEST(RigidBodiesAndJoints, SpringDamperAndBodyLoadTangents) {
  const std::string xml = std::string("<scene>") + kBodies + R"(
    <springDamper k="300" c="7" length0="0.8" body1="a" point1="0.1 0.2" body2="b" point2="0 -0.1"/>
    <springDamper k="50" c="2" point1="0 1" beam2="g" xi2="1"/>
    <bodyLoad body="a" F1="3" F2="-4" M="1" point="0.2 0.5" scale="1 + t"/>
    <pointMass name="pm" m="0.7" position="0.3 0.9"/>
    <pointLoad mass="pm" F1="1" F2="2"/>
    <gravity g="0 -9.81"/><static/></scene>)";
  expectExactTangents(xml, 5);
}

TEST(RigidBodiesAndJoints, GuideAndSupportOnABodyTangents) {
  const std::string xml = R"(<scene>
    <rigidBody name="hub" m="5" J="2" position="0.1 0.2" angle="0.1"/>
    <slidingBeam name="s" EA="2e3" GA="8e2" EI="7" rhoA="2" rhoI="0.01">
      <domain name="in" length="1" elements="3"/><domain name="mid" length="2" elements="4"/>
      <domain name="out" length="1" elements="2"/>
    </slidingBeam>
    <prismaticGuide name="g" beam="s" domain="in" body="hub" opening="0.9 -0.1" direction="1 0.05" fixRotation="1"/>
    <movingSupport name="m" beam="s" at="mid.end" body="hub" point="2.8 0.1" x="0.1*t" angle="0.05"/>
    <distributedLoad beam="s" f2="-3"/><static/></scene>)";
  expectExactTangents(xml, 9, 0.05);
}

}  // namespace
}  // namespace slidebeam
