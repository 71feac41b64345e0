// The energy account of a dynamic run (docs/theory.md §T-9) over halved steps: the states
// inside a nominal step are terms of the work sums (T-37), so a run whose steps halve
// books the same work as a run that takes the halves as its steps.
#include <gtest/gtest.h>

#include <cmath>

#include "output/energy_sensor.h"
#include "tests/support/model_run.h"
#include "tests/support/scene_fixture.h"

namespace slidebeam {
namespace {

// A body whirling on a stiff spring (the nonlinear case whose steps halve at a few Newton
// iterations, test_time_integrator.cpp) pushed by a load that changes within a step, so
// that the work over a step depends on the states inside it.
class WhirlingBodyUnderALoad : public ::testing::Test {
 protected:
  static RunResult run(double dt, int maxHalvings) {
    Scene sc = test::sceneFromText(R"xml(
<scene name="whirl">
  <parameter name="dt" value="0.05"/>
  <parameter name="halvings" value="0"/>
  <rigidBody name="b" m="1" J="1" position="1 0" velocity="0 12"/>
  <springDamper name="s" k="400" c="0" length0="0.5" point1="0 0" body2="b"/>
  <bodyLoad name="push" body="b" F1="30" F2="-20" scale="sin(40*t)"/>
  <dynamic integrator="trapezoidal" dt="dt" tEnd="0.05" maxHalvings="halvings" maxIterations="5"/>
</scene>)xml",
                                   {{"dt", test::formatNumber(dt)}, {"halvings", std::to_string(maxHalvings)}});
    sc.model.addSensor<EnergySensor>("energy");
    return sc.model.run();
  }
};

TEST_F(WhirlingBodyUnderALoad, AHalvedStepBooksTheWorkOfItsHalves) {
  const RunResult halved = run(0.05, 1), halves = run(0.025, 0);
  ASSERT_TRUE(halved.ok()) << halved.reason;
  ASSERT_TRUE(halves.ok()) << halves.reason;
  ASSERT_EQ(halved.counters.halvings, 1) << "the step must halve once to test anything";
  EXPECT_EQ(halves.counters.halvings, 0);
  // Same trajectory (the halved step is the two half steps from the same start), so the
  // same work and balance at the common end, to round-off. Without the sub-steps the
  // account would take the load's work over each 0.05 s step from its ends alone.
  const double w = halves.sensors.last("energy.work_load"), b = halves.sensors.last("energy.balance");
  ASSERT_GT(std::abs(w), 1.0) << "the load must do work to test anything";
  EXPECT_NEAR(halved.sensors.last("energy.work_load"), w, 1e-12 * std::abs(w));
  EXPECT_NEAR(halved.sensors.last("energy.balance"), b, 1e-12 * std::abs(w));
  EXPECT_NEAR(halved.sensors.last("energy.kinetic"), halves.sensors.last("energy.kinetic"), 1e-12 * std::abs(w));
}

}  // namespace
}  // namespace slidebeam
