// The demo scenes run and behave as their physics says.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

TEST(Demos, RotatingDeploymentDeploysAndLagsBehindTheRotation) {
  const auto c = test::runModel("models/demos/rotating_deployment.xml");
  const auto t = c.col("t"), out = c.col("outside.length"), y = c.col("tip.y"), X = c.col("opening.X");
  ASSERT_NEAR(t.back(), 4.5, 1e-9);
  // s(t) = vd (t − Td/2) after the ramp: 1.6 m deployed at 4.5 s (up to the axial strain).
  EXPECT_NEAR(out.back(), 1.0 + 0.4 * (4.5 - 0.5), 1e-3);
  EXPECT_NEAR(X.back(), 2.0 - 1.6, 1e-3);
  // Coriolis: deploying outward in a counter-clockwise rotating frame bends the boom
  // clockwise (negative y in the hub frame).
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > 2.5) {
      EXPECT_LT(y[i], 0.0) << t[i];
    }
}

TEST(Demos, VehicleCrossesTheBridgeOnItsSuspension) {
  const auto c = test::runModel("models/demos/vehicle_bridge.xml");
  const auto t = c.col("t"), lam = c.col("contact.lambda_transverse"), f = c.col("suspension.force"),
             x = c.col("vehicle.x");
  ASSERT_NEAR(x.back(), 9.0, 1e-9);
  // At rest the wheel carries vehicle and wheel weight, (100 + 1) · 9.81 N.
  EXPECT_NEAR(lam.front(), 101 * 9.81, 1e-6);
  EXPECT_NEAR(f.front(), -100 * 9.81, 1e-6);  // the spring is compressed by the vehicle's weight
  double mean = 0;
  for (double v : lam) mean += v / lam.size();
  EXPECT_GT(mean, 0.5 * 101 * 9.81);  // the wheel stays in compressive contact on average
}

}  // namespace
}  // namespace slidebeam
