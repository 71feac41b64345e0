// Adding an element without touching slidebeam: GroundSpring (tests/extension/) is a
// component in its own files; one line registers its tag. It then runs from XML and
// from C++, its reactions appear through the generic reaction sensor, and its tangent
// passes the same finite-difference check as every shipped element.
#include <gtest/gtest.h>

#include <cmath>

#include "constraints/prescribed_coordinates.h"
#include "elements/loads/point_load.h"
#include "elements/point_mass2d.h"
#include "output/reaction_sensor.h"
#include "scene/standard_tags.h"
#include "tests/extension/ground_spring.h"
#include "tests/support/random_state.h"

namespace slidebeam {
namespace {

using extension::GroundSpring;

TagRegistry tagsWithGroundSpring() {
  TagRegistry r = standardTags();
  r.add("groundSpring", extension::groundSpringTag);  // the one registration line
  return r;
}

// m = 2 kg on k = 800 N/m: ω = 20 rad/s; a static force F = 40 N stretches it by 0.05 m.
const char* kOscillator = R"(<scene>
  <pointMass name="m" m="2" position="1 0"/>
  <groundSpring name="s" mass="m" coordinate="x" k="800"/>
  <fix mass="m" coordinates="y"/>
  <pointLoad name="F" mass="m" F1="40"/>
  <sensor name="m" constraint="s"/>
  <static/>
</scene>)";

TEST(Extension, GroundSpringRunsFromXml) {
  Scene sc = loadSceneText(kOscillator, "ext.xml", {}, tagsWithGroundSpring());
  const RunResult r = sc.model.run();
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_NEAR(r.sensors.last("m.force"), -40.0, 1e-9);  // the spring holds the load
}

TEST(Extension, UnknownWithoutRegistration) {
  EXPECT_THROW(loadSceneText(kOscillator, "ext.xml", {}, standardTags()), InputError);
}

// The same model from C++.
TEST(Extension, GroundSpringRunsFromCpp) {
  Model m;
  auto& mass = m.add<PointMass2D>("m", 2.0, 1.0, 0.0);
  auto& spring = m.add<GroundSpring>("s", mass.coord(0), 800.0, 1.0);
  m.add<PrescribedCoordinates>(
      "fix_y", std::vector<PrescribedCoordinates::Item>{{mass.coord(1), std::make_shared<ConstantFunction>(0.0), "y"}});
  m.add<NodalLoad>("F", std::vector<CoordId>{mass.coord(0)}, std::vector<double>{40.0}, nullptr);
  m.addSensor<ReactionSensor>("m", spring, spring.defaultReactionFields());
  m.addStatic();
  const RunResult r = m.run();
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_NEAR(r.sensors.last("m.force"), -40.0, 1e-9);
}

// Released from x = 1.05 m it oscillates as x(t) = 1 + 0.05 cos(ωt), ω = 20 rad/s.
TEST(Extension, GroundSpringOscillatesAtItsFrequency) {
  Model m;
  auto& mass = m.add<PointMass2D>("m", 2.0, 1.05, 0.0);
  auto& spring = m.add<GroundSpring>("s", mass.coord(0), 800.0, 1.0);
  m.add<GroundSpring>("sy", mass.coord(1), 800.0, 0.0);
  m.addSensor<ReactionSensor>("s", spring, spring.defaultReactionFields());
  IntegratorOptions dyn;
  dyn.dt = 1e-4;
  const double tEnd = 0.2, w = 20, h = dyn.dt;
  m.addDynamic(dyn, tEnd);
  const RunResult r = m.run();
  ASSERT_TRUE(r.ok()) << r.reason;
  const auto t = r.sensors.t(), f = r.sensors.column("s.force");
  double worst = 0;
  for (std::size_t i = 0; i < t.size(); ++i) worst = std::max(worst, std::abs(f[i] + 40.0 * std::cos(w * t[i])));
  // The trapezoidal rule keeps the amplitude and lags in phase by ωt (ωh)²/12 (Hughes,
  // The Finite Element Method, §9.3); plus Newton's tolerance (1e-10 m × k).
  EXPECT_LT(worst, 1.1 * 40.0 * w * tEnd * (w * h) * (w * h) / 12 + 1e-6);
  EXPECT_GT(worst, 0.5 * 40.0 * w * tEnd * (w * h) * (w * h) / 12);  // the lag is there: the test can fail
}

TEST(Extension, GroundSpringTangentIsExact) {
  Model m;
  auto& mass = m.add<PointMass2D>("m", 2.0, 1.0, 0.5);
  m.add<GroundSpring>("s", mass.coord(0), 800.0, 1.0);
  m.add<GroundSpring>("t", mass.coord(1), 300.0, 0.0);
  m.finalize();
  State s = m.system().makeState();
  test::perturb(m.system(), s, 0.1, 3);
  const auto c = test::checkTangents(m.system(), s);
  EXPECT_LT(c.k, 1e-8);
  EXPECT_LT(c.m, 1e-8);
}

}  // namespace
}  // namespace slidebeam
