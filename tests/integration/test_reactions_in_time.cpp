// Constraint forces of dynamic runs (docs/theory.md (T-33a)): after a jump in a prescribed
// acceleration the trapezoidal rule's multipliers ring without bound, and the reported
// reactions, filtered in time, follow the exact ones to second order. A start whose
// positions or rates violate a constraint would start the same modes; it is projected
// onto the constraints first ((T-34a), (T-34b)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solvers/analysis.h"
#include "tests/support/model_run.h"
#include "tests/support/scene_fixture.h"

namespace slidebeam {
namespace {

// Runs the scene `xml` with the start's projections onto the constraints (T-34a), (T-34b)
// on or off.
RunResult runProjectedOrNot(const std::string& xml, bool project) {
  Scene sc = test::sceneFromText(xml);
  dynamic_cast<DynamicAnalysis&>(*sc.model.analyses().back()).options().projectOntoConstraints = project;
  RunResult r = sc.model.run();
  EXPECT_TRUE(r.ok()) << r.reason;
  return r;
}

// A rigid crank (mass m, centre of mass at distance d from a revolute pivot at the origin)
// spun up at a constant angular acceleration α until T, then turning at αT: at T the
// prescribed acceleration jumps. The pivot's force on the crank is m times the
// acceleration of its centre of mass, and the torque that drives it is (J + m d²) φ̈.
class CrankSpunUpToAConstantRate : public ::testing::Test {
 protected:
  static constexpr double m = 2, J = 0.1, d = 0.3, alpha = 4, T = 0.5;

  /// Largest error of the pivot force and the drive torque against the exact ones, over
  /// t in (from, to).
  struct Errors {
    double force = 0, torque = 0;
  };

  static RunResult run(double dt, const std::string& integrator = "integrator=\"trapezoidal\"",
                       const std::string& reactions = "filtered") {
    const std::string xml = R"xml(
<scene name="crank">
  <rigidBody name="b" m="2" J="0.1" position="0.3 0"/>
  <joint name="pivot" type="revolute" point1="0 0" body2="b" point2="-0.3 0"/>
  <prescribe name="spin" body="b" coordinate="phi" value="t &lt; 0.5 ? 2*t^2 : 2*(t - 0.25)"
             velocity="t &lt; 0.5 ? 4*t : 2" acceleration="t &lt; 0.5 ? 4 : 0"/>
  <sensor name="pivot" constraint="pivot"/>
  <sensor name="spin" constraint="spin"/>
  <dynamic )xml" + integrator +
                            " dt=\"" + test::formatNumber(dt) +
                            R"xml(" tEnd="1.5"/>
  <output vtk="0" reactions=")xml" +
                            reactions + R"xml("/>
</scene>)xml";
    Scene sc = test::sceneFromText(xml);
    RunResult r = sc.model.run();
    EXPECT_TRUE(r.ok()) << r.reason;
    return r;
  }

  static Errors errors(const RunResult& r, double from, double to) {
    const auto t = r.sensors.column("t"), fx = r.sensors.column("pivot.lambda_x"),
               fy = r.sensors.column("pivot.lambda_y"), tq = r.sensors.column("spin.phi");
    Errors e;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (!(t[i] > from && t[i] < to)) continue;
      const bool up = t[i] < T - 1e-12;
      const double phi = up ? 0.5 * alpha * t[i] * t[i] : alpha * T * (t[i] - 0.5 * T);
      const double w = up ? alpha * t[i] : alpha * T, a = up ? alpha : 0.0;
      const double ex = m * d * (-a * std::sin(phi) - w * w * std::cos(phi));
      const double ey = m * d * (a * std::cos(phi) - w * w * std::sin(phi));
      e.force = std::max({e.force, std::abs(fx[i] - ex), std::abs(fy[i] - ey)});
      e.torque = std::max(e.torque, std::abs(tq[i] - (J + m * d * d) * a));
    }
    return e;
  }
};

// The defect the filter removes: raw multipliers after the jump are off by several
// newtons at every step size, and the error grows with time (the mode n(−1)^n).
TEST_F(CrankSpunUpToAConstantRate, RawReactionsRingWithoutBoundAfterTheJump) {
  for (double dt : {1e-2, 5e-3}) {
    const RunResult r = run(dt, "integrator=\"trapezoidal\"", "raw");
    const Errors early = errors(r, T + 5 * dt, T + 0.1), late = errors(r, 1.4, 1.5);
    std::printf("[table] crank, raw, dt = %g: pivot force error %.3g N after the jump, %.3g N at 1.4 s\n", dt,
                early.force, late.force);
    EXPECT_GT(early.force, 1.0);
    EXPECT_GT(late.force, early.force);
  }
}

// Filtered: second order before and after the jump. Measured (docs/validation.md): after
// the jump 1.6e-4, 4.0e-5, 1.0e-5 N at dt = 1e-2, 5e-3, 2.5e-3, before it 1.05e-3,
// 2.6e-4, 6.3e-5 N (raw before the jump: 9.7e-4, 2.5e-4, 6.2e-5 N).
TEST_F(CrankSpunUpToAConstantRate, FilteredReactionsConvergeAtSecondOrderAcrossTheJump) {
  Errors before[2], after[2], rawBefore[2];
  const double dts[2] = {1e-2, 5e-3};
  for (int i = 0; i < 2; ++i) {
    const RunResult r = run(dts[i]), raw = run(dts[i], "integrator=\"trapezoidal\"", "raw");
    before[i] = errors(r, 0.05, T);
    after[i] = errors(r, T + 5 * dts[i], 1.5);
    rawBefore[i] = errors(raw, 0.05, T);
    std::printf("[table] crank, filtered, dt = %g: before the jump %.3g N (raw %.3g), after %.3g N; torque %.3g N m\n",
                dts[i], before[i].force, rawBefore[i].force, after[i].force, after[i].torque);
    // Within 20 % of the scheme's own error where nothing rings.
    EXPECT_LT(before[i].force, 1.2 * rawBefore[i].force);
  }
  for (const Errors* e : {before, after}) {
    EXPECT_GT(e[0].force / e[1].force, 3.0) << "second order: the error falls by 4 when dt halves";
    EXPECT_GT(e[0].torque / e[1].torque, 3.0);
  }
  EXPECT_LT(after[1].force, 1e-4);
}

// Generalized-α with ρ∞ = 1 has the trapezoidal rule's undamped modes and is filtered;
// below 1 the modes decay and the reactions are written as computed.
TEST_F(CrankSpunUpToAConstantRate, GeneralizedAlphaIsFilteredOnlyWithoutDamping) {
  const std::string alpha1 = "integrator=\"generalizedAlpha\" rhoInf=\"1\"",
                    alpha09 = "integrator=\"generalizedAlpha\" rhoInf=\"0.9\"";
  EXPECT_LT(errors(run(5e-3, alpha1), T + 0.025, 1.5).force, 1e-4);
  EXPECT_GT(errors(run(5e-3, alpha1, "raw"), T + 0.025, 1.5).force, 1.0);
  const RunResult damped = run(5e-3, alpha09), dampedRaw = run(5e-3, alpha09, "raw");
  EXPECT_EQ(damped.sensors.column("pivot.lambda_y"), dampedRaw.sensors.column("pivot.lambda_y"));
}

// A start whose positions violate a constraint (docs/theory.md (T-34a)): the crank is
// placed δ = 5e-10 m off its pivot (a joint refuses more than 1e-9 m at the start) and
// spun up at α with no jump. Projected at the start, the raw pivot force follows the
// exact m·a_cm as a consistent start does (the same crank placed on its pivot). Left to
// the first step, the pull back by δ starts the modes, (−1)ⁿ of order 4mδ/h² = 4e-3 N at
// h = 1e-3 s and n(−1)ⁿ growing from it: measured 3.6 N by 0.45 s, against the scheme's
// own 1e-5 N.
TEST_F(CrankSpunUpToAConstantRate, AStartOffThePivotIsProjectedOntoIt) {
  const auto runFrom = [](const std::string& x, bool project) {
    const std::string xml = R"xml(
<scene name="crank_off_pivot">
  <rigidBody name="b" m="2" J="0.1" position=")xml" +
                            x + R"xml( 0"/>
  <joint name="pivot" type="revolute" point1="0 0" body2="b" point2="-0.3 0"/>
  <prescribe name="spin" body="b" coordinate="phi" value="2*t^2" velocity="4*t" acceleration="4"/>
  <sensor name="pivot" constraint="pivot"/>
  <sensor name="spin" constraint="spin"/>
  <dynamic integrator="trapezoidal" dt="1e-3" tEnd="0.45"/>
  <output vtk="0" reactions="raw"/>
</scene>)xml";
    return runProjectedOrNot(xml, project);
  };
  const RunResult onPivot = runFrom("0.3", true), projected = runFrom("0.3000000005", true),
                  unprojected = runFrom("0.3000000005", false);
  const double eOn = errors(onPivot, 0.0, 0.45).force, eProjected = errors(projected, 0.0, 0.45).force,
               eUnprojected = errors(unprojected, 0.0, 0.45).force;
  std::printf(
      "[table] crank started 5e-10 m off its pivot, raw pivot force error: %.3g N projected, %.3g N not (on the "
      "pivot: %.3g N); violation removed %.3g m\n",
      eProjected, eUnprojected, eOn, projected.counters.projectedViolation);
  EXPECT_NEAR(projected.counters.projectedViolation, 5e-10, 1e-15);
  EXPECT_EQ(onPivot.counters.projectedViolation, 0.0);
  EXPECT_LT(eProjected, 1.1 * eOn);
  EXPECT_GT(eUnprojected, 30 * eOn);
}

// A start whose rates violate a constraint (docs/theory.md (T-34b)): a body on a revolute
// pivot given ω = 2 rad/s and no velocity, where the pivot demands v = ω d. The start
// takes the rates onto the constraint by the kinetic-energy metric, the impulse of an
// inelastic arrest: angular momentum about the pivot is kept, ω' = J ω/(J + m d²). The
// run is then the run started consistently at ω', v = ω' d (equal to round-off). Left to
// the first step, the velocity error 0.6 m/s starts the modes: the raw pivot force is
// thousands of newtons off by 0.2 s, against 0.306 N.
TEST(ConsistentStart, RatesThatViolateAJointAreProjectedAsAnImpulse) {
  constexpr double m = 2, J = 0.1, d = 0.3, w = 2, w1 = J * w / (J + m * d * d);
  const auto run = [](const std::string& rates, bool project) {
    const std::string xml = R"xml(
<scene name="spun_body">
  <rigidBody name="b" m="2" J="0.1" position="0.3 0" )xml" +
                            rates + R"xml(/>
  <joint name="pivot" type="revolute" point1="0 0" body2="b" point2="-0.3 0"/>
  <sensor name="pivot" constraint="pivot"/>
  <sensor name="b" body="b" fields="x y phi"/>
  <dynamic integrator="trapezoidal" dt="1e-3" tEnd="0.2"/>
  <output vtk="0" reactions="raw"/>
</scene>)xml";
    return runProjectedOrNot(xml, project);
  };
  const RunResult projected = run("omega=\"2\"", true), unprojected = run("omega=\"2\"", false),
                  consistent =
                      run("omega=\"" + test::formatNumber(w1) + "\" velocity=\"0 " + test::formatNumber(w1 * d) + "\"",
                          true);
  EXPECT_NEAR(projected.counters.projectedRateViolation, w * d, 1e-6);
  EXPECT_EQ(consistent.counters.projectedRateViolation, 0.0);
  // States to round-off; the raw pivot forces to 1e-4 N: even the consistent run's raw
  // multipliers carry modes that Newton's accepted errors start (0.1 N by 0.2 s here), and
  // their realization follows the round-off (1e-5 N apart for states 1e-12 apart).
  double offState = 0, offForce = 0, offUnprojected = 0;
  for (const std::string& col : {"b.x", "b.y", "b.phi", "pivot.lambda_x", "pivot.lambda_y"}) {
    const bool force = col.rfind("pivot", 0) == 0;
    const auto a = projected.sensors.column(col), b = consistent.sensors.column(col),
               c = unprojected.sensors.column(col);
    for (std::size_t i = 0; i < a.size(); ++i) {
      (force ? offForce : offState) = std::max(force ? offForce : offState, std::abs(a[i] - b[i]));
      if (force) offUnprojected = std::max(offUnprojected, std::abs(c[i] - b[i]));
    }
  }
  std::printf(
      "[table] body spun at 2 rad/s on a pivot with no velocity: projected run within %.2g m, rad and %.2g N of the "
      "consistent start at %.6f rad/s; raw pivot force %.3g N off without the projection\n",
      offState, offForce, w1, offUnprojected);
  EXPECT_LT(offState, 1e-10);
  EXPECT_LT(offForce, 1e-4);
  EXPECT_GT(offUnprojected, 1e3);
}

}  // namespace
}  // namespace slidebeam
