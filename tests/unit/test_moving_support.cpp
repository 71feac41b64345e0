// MovingSupport rows that fix one beam coordinate against a ground frame are eliminated
// (docs/theory.md (T-24a)). Each case holds a loaded sliding cantilever by the same
// support twice: against ground (eliminated rows) and on a rigid body clamped in place
// (every row a multiplier), and compares the reactions. Models are built through the
// C++ API.
#include <gtest/gtest.h>

#include <cmath>

#include "constraints/moving_support.h"
#include "constraints/prescribed_coordinates.h"
#include "elements/loads/point_load.h"
#include "elements/rigid_body2d.h"
#include "elements/sliding_beam2d.h"
#include "model/model.h"
#include "output/reaction_sensor.h"
#include "tests/support/random_state.h"

namespace slidebeam {
namespace {

const BeamSection kSection{2e3, 8e2, 7, 2, 0.01};
constexpr double kLength = 2.0;
const std::array<double, 3> kTipLoad{3, -7, 1};  // F1, F2 [N], M [N m]

class SupportedCantilever : public ::testing::Test {
 protected:
  // A sliding beam on [0, L] at angle `beamAngle`, held at its start by a support whose
  // frame is turned by `frameAngle` from the beam (axial and transverse rows, and the
  // rotation row θ = frameAngle when `rotation`, else θ = 0 prescribed), loaded at its
  // tip. onBody: the frame sits on a rigid body clamped at the beam's start.
  SlidingBeam2D& build(Model& m, bool onBody, double beamAngle, double frameAngle, bool rotation = true) {
    auto& b = m.add<SlidingBeam2D>("b", kSection, std::vector<SlidingBeam2D::DomainSpec>{{"span", kLength, 8, {}}},
                                   std::nullopt, 0.0, 0.0, beamAngle);
    const double a = beamAngle + frameAngle;
    FrameSpec frame = FrameSpec::ground(0, 0, a);
    if (onBody) {
      auto& base = m.add<RigidBody2D>("base", 1.0, 1.0, std::array<double, 3>{0, 0, 0}, RigidBody2D::Shape{});
      std::vector<PrescribedCoordinates::Item> clamp;
      for (int c = 0; c < 3; ++c) clamp.push_back({base.coord(c), std::make_shared<ConstantFunction>(0.0), "q"});
      m.add<PrescribedCoordinates>("clamp_base", clamp);
      frame = FrameSpec::onBodyAt({base.coord(0), base.coord(1), base.coord(2)}, 0, 0, a);
    }
    MovingSupport::Options o;
    o.transverse = true;
    o.rotation = rotation;
    auto& s = m.add<MovingSupport>("support", b, 0.0, frame, o);
    if (!rotation)
      m.add<PrescribedCoordinates>("theta0", std::vector<PrescribedCoordinates::Item>{
                                                 {b.coord(0, 2), std::make_shared<ConstantFunction>(0.0), "theta"}});
    m.addSensor<ReactionSensor>("support", s, s.reactionFields());
    m.add<PointLoad>("P", b, kLength, kTipLoad, nullptr);
    return b;
  }
  struct Reactions {
    std::array<double, 3> lambda;  // axial, transverse, rotation
    int multipliers;
  };
  Reactions solve(bool onBody, double beamAngle, double frameAngle, bool rotation) {
    Model m;
    build(m, onBody, beamAngle, frameAngle, rotation);
    m.addStatic();
    const RunResult r = m.run();
    EXPECT_EQ(r.status, RunStatus::Completed) << r.reason;
    Reactions x{};
    const char* f[3] = {"support.lambda_axial", "support.lambda_transverse", "support.lambda_rotation"};
    for (int i = 0; i < (rotation ? 3 : 2); ++i) x.lambda[i] = r.sensors.last(f[i]);
    x.multipliers = m.system().dofs().nMult();
    return x;
  }
  // Ground and body-mounted supports give the same reactions; `expected` multipliers remain
  // against ground (the body-mounted one keeps all of its rows).
  void expectSameReactions(double beamAngle, double frameAngle, bool rotation, int expected) {
    const Reactions g = solve(false, beamAngle, frameAngle, rotation), b = solve(true, beamAngle, frameAngle, rotation);
    EXPECT_EQ(g.multipliers, expected);
    EXPECT_EQ(b.multipliers, rotation ? 3 : 2);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(g.lambda[i], b.lambda[i], 1e-9 * (1 + std::abs(b.lambda[i]))) << i;
  }
};

TEST_F(SupportedCantilever, AlignedFrameEliminatesTransverseAndRotation) {
  // Only the axial row, which also holds X at the fixed end, keeps its multiplier.
  expectSameReactions(0.0, 0.0, true, 1);
  // Force balance of the whole beam: the reaction along the frame's axes balances the load.
  const Reactions g = solve(false, 0.0, 0.0, true);
  EXPECT_NEAR(g.lambda[0], kTipLoad[0], 1e-9);
  EXPECT_NEAR(g.lambda[1], kTipLoad[1], 1e-9);
}

TEST_F(SupportedCantilever, InclinedBeamWithItsOwnFrame) { expectSameReactions(0.6, 0.0, true, 1); }

TEST_F(SupportedCantilever, FrameAgainstTheBeamFlipsTheTransverseSign) {
  // Pinned (a clamp at θ = π would fold the beam).
  expectSameReactions(0.3, M_PI, false, 1);
}

TEST_F(SupportedCantilever, QuarterTurnedFrameEliminatesItsAxialRow) {
  // The frame's axis is the beam's e2: its axial row fixes ũ2, its transverse row u1 + X.
  expectSameReactions(0.0, 0.5 * M_PI, false, 1);
}

TEST_F(SupportedCantilever, ObliqueFrameKeepsItsTranslationRows) { expectSameReactions(0.0, 0.4, true, 2); }

TEST_F(SupportedCantilever, EliminatedRowsKeepTheTangentsExact) {
  Model m;
  build(m, false, 0.6, 0.0);
  m.finalize();
  test::expectExactTangents(m.system(), m.system().makeState(0.2, false), 0.05, 11);
}

TEST_F(SupportedCantilever, SupportMovingWithTimeDrivesTheCoordinate) {
  // A frame whose origin moves by (gx, gy) in ground: the eliminated ũ2 is the motion's
  // component along the beam's e2, with its rate and acceleration.
  Model m;
  auto& b = m.add<SlidingBeam2D>("b", kSection, std::vector<SlidingBeam2D::DomainSpec>{{"span", kLength, 8, {}}},
                                 std::nullopt, 0.0, 0.0, 0.5);
  FrameSpec frame = FrameSpec::ground(0, 0, 0.5);
  frame.gx = timeFunction([](double t) { return TimeValue{0.1 * t * t, 0.2 * t, 0.2}; });
  frame.gy = timeFunction([](double t) { return TimeValue{std::sin(t), std::cos(t), -std::sin(t)}; });
  MovingSupport::Options o;
  o.axial = false;
  o.transverse = true;
  m.add<MovingSupport>("support", b, 0.0, frame, o);
  m.finalize();
  const double t = 0.7;
  const State s = m.system().makeState(t, false);
  const int i = b.index(0, 1);
  ASSERT_GE(i, m.system().dofs().nUnknowns());  // driven, not an unknown
  const double c = std::cos(0.5), sn = std::sin(0.5);
  EXPECT_NEAR(s.z[i], -sn * 0.1 * t * t + c * std::sin(t), 1e-15);
  EXPECT_NEAR(s.zd[i], -sn * 0.2 * t + c * std::cos(t), 1e-15);
  EXPECT_NEAR(s.zdd[i], -sn * 0.2 - c * std::sin(t), 1e-15);
}

}  // namespace
}  // namespace slidebeam
