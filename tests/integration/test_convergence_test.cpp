// Newton's convergence test means the same on every model (docs/theory.md (T-57)): every
// accepted iterate lies within one tolerance of its step's solution, in the increment norm
// (T-35). The audit (NewtonOptions::auditAcceptance, switched on here through
// SLIDEBEAM_AUDIT_NEWTON) continues each accepted iterate with four full Newton iterations
// to the solution and records the distance. Before session 14's test (samples of γ only,
// and the increment test alone after a solve) the same audit found iterates 16 to 270
// tolerances away on the axially moving beam and 36 on the cantilever
// (docs/performance.md, "Found: how far an accepted iterate is from the solution").
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

class AcceptedIterates : public ::testing::Test {
 protected:
  void SetUp() override { setenv("SLIDEBEAM_AUDIT_NEWTON", "1", 1); }
  void TearDown() override { unsetenv("SLIDEBEAM_AUDIT_NEWTON"); }
  // Runs the model with the audit and expects every accepted iterate within one tolerance.
  void expectWithinOneTolerance(const std::string& model, const Overrides& o) {
    Scene sc = test::loadModel(model, o);
    const RunResult r = sc.model.run();
    ASSERT_TRUE(r.ok()) << r.reason;
    const RunCounters& c = r.counters;
    std::printf("[table] %s: %ld accepted iterates audited, %ld beyond one tolerance, largest distance %.3g\n",
                model.c_str(), c.auditedAccepts, c.auditBeyondTolerance, c.auditMaxDistance);
    ASSERT_GE(c.auditedAccepts, c.steps) << "every step's accepted iterate must be audited";
    EXPECT_EQ(c.auditBeyondTolerance, 0);
    // Measured at the shipped residualSafety = 0.3: at most 0.66 tolerances in session 14
    // (the moving beam to 2 s), 0.249 in session 20 (its whole run); at residualSafety = 1
    // session 14's runs reached 2.8.
    EXPECT_LE(c.auditMaxDistance, 1.0);
  }
};

TEST_F(AcceptedIterates, DynamicSpaghetti) {
  expectWithinOneTolerance("models/paper/sliding_spaghetti.xml", {{"tEnd", "1"}});
}

// The whole runs: the iterates that the residual test accepted too early, before (T-57a)
// weighed the free boundary's row with its own gain g_i (session 20: up to 1.5
// tolerances, 14 of them), came after 2 s, once the predictor of (T-56) missed by little
// enough for one solve after a renewed border to pass.
TEST_F(AcceptedIterates, AxiallyMovingBeamAtRest) {
  expectWithinOneTolerance("models/paper/axially_moving_beam.xml", {{"v0", "0"}});
}

TEST_F(AcceptedIterates, AxiallyMovingBeamTravelling) {
  expectWithinOneTolerance("models/paper/axially_moving_beam.xml", {});
}

TEST_F(AcceptedIterates, AxiallyMovingBeamAsConventionalBeam) {
  expectWithinOneTolerance("models/benchmarks/axially_moving_beam_gebt.xml", {{"tEnd", "2"}});
}

TEST_F(AcceptedIterates, CantileverUnderSuddenGravity) {
  expectWithinOneTolerance("models/benchmarks/cantilever_sudden_gravity.xml", {{"n", "120"}, {"tEnd", "1"}});
}

TEST_F(AcceptedIterates, RigidPendulum) { expectWithinOneTolerance("models/benchmarks/pendulum.xml", {}); }

TEST_F(AcceptedIterates, SpinUp) { expectWithinOneTolerance("models/benchmarks/spin_up.xml", {}); }

TEST_F(AcceptedIterates, ShockedSlidingRod) {
  expectWithinOneTolerance("models/paper/axial_rod_sbf.xml", {{"n", "256"}});
}

TEST_F(AcceptedIterates, MovingLoadBridge) { expectWithinOneTolerance("models/benchmarks/moving_load_bridge.xml", {}); }

TEST_F(AcceptedIterates, TravellingString) { expectWithinOneTolerance("models/benchmarks/travelling_string.xml", {}); }

}  // namespace
}  // namespace slidebeam
