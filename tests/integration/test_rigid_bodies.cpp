// Rigid bodies with beams: a compound pendulum against its exact period, momentum of a
// free body carrying a flexible beam, a guide mounted on a body (held still, and
// translating: Galilean invariance), and the spin-up manoeuvre.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "output/energy_sensor.h"
#include "tests/support/model_run.h"
#include "tests/support/scene_fixture.h"

namespace slidebeam {
namespace {

std::string slurp(const std::string& rel) {
  std::ifstream f(test::sourcePath(rel));
  return std::string((std::istreambuf_iterator<char>(f)), {});
}
std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) throw std::runtime_error("text to replace not found: " + from);
  return s.replace(p, from.size(), to);
}
test::Csv runText(const std::string& xml, bool energy = false) {
  Scene sc = test::sceneFromText(xml);
  if (energy) sc.model.addSensor<EnergySensor>("energy");
  return test::runLoaded(sc);
}

// K(k) by the arithmetic-geometric mean: K = π / (2 AGM(1, √(1−k²))).
double ellipticK(double k) {
  double a = 1, b = std::sqrt(1 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return M_PI / (2 * a);
}

double period(const std::vector<double>& t, const std::vector<double>& phi) {
  std::vector<double> c;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (phi[i - 1] > 0 && phi[i] <= 0) c.push_back(t[i - 1] + (t[i] - t[i - 1]) * phi[i - 1] / (phi[i - 1] - phi[i]));
  return (c.back() - c.front()) / (c.size() - 1);
}

TEST(RigidBodies, PendulumPeriodAndEnergy) {
  for (double theta0 : {0.5, 2.0, 3.0}) {
    const auto c = test::runModel("models/benchmarks/pendulum.xml", {{"theta0", std::to_string(theta0)}});
    const double m = 1, d = 0.5, g = 9.81, JO = m / 12 + m * d * d;
    const double exact = 4 * std::sqrt(JO / (m * g * d)) * ellipticK(std::sin(theta0 / 2));
    const double T = period(c.col("t"), c.col("rod.phi"));
    // Mechanical energy T + V (the gravity work is exact for a constant force).
    const auto kin = c.col("energy.kinetic"), wl = c.col("energy.work_load");
    double dE = 0;
    for (std::size_t i = 0; i < kin.size(); ++i) dE = std::max(dE, std::abs(kin[i] - wl[i]));
    const double E = m * g * d * (1 - std::cos(theta0));
    std::printf("[table] pendulum theta0=%.1f: period %.6f s, exact %.6f s, relative error %.2e; max |dE|/E %.2e\n",
                theta0, T, exact, T / exact - 1, dE / E);
    EXPECT_NEAR(T / exact, 1.0, 1e-4);
    // dt study at θ0 = 0.5 (dt = 1e-3, 5e-4, 2.5e-4): 1.2e-5, 3.1e-5, 1.2e-5, a floor
    // from generalized-α's small dissipation, not a dt trend (docs/validation.md).
    EXPECT_LT(dE / E, 5e-5);
  }
}

// A flexible beam clamped to a free rigid body in space, set moving and spinning, with
// a bending vibration: no external force, so linear and angular momentum are conserved.
TEST(RigidBodies, FreeBodyWithBeamConservesMomentum) {
  const std::string xml = R"(<scene>
    <rigidBody name="sat" m="20" J="5" position="0 0" velocity="0.3 -0.2"/>
    <beam name="boom" start="0.5 0" end="4.5 0" elements="16" EA="1e6" GA="5e5" EI="200" rhoA="2" rhoI="1e-3"/>
    <initial beam="boom" u1dot="0.3" u2dot="-0.2 + 0.05*xi^2"/>
    <joint name="clamp" type="rigid" body1="sat" point1="0.5 0" beam2="boom" xi2="0"/>
    <sensor name="p" momentum="1"/>
    <dynamic integrator="generalizedAlpha" rhoInf="0.9" dt="2e-3" tEnd="5" tol="1e-12"/></scene>)";
  const auto c = runText(xml);
  const auto px = c.col("p.px"), py = c.col("p.py"), L = c.col("p.L");
  double dpx = 0, dpy = 0, dL = 0;
  for (std::size_t i = 0; i < px.size(); ++i) {
    dpx = std::max(dpx, std::abs(px[i] - px[0]));
    dpy = std::max(dpy, std::abs(py[i] - py[0]));
    dL = std::max(dL, std::abs(L[i] - L[0]));
  }
  std::printf("[table] free body + beam: p0 = (%.6f, %.6f), L0 = %.6f; max drift |px| %.2e |py| %.2e |L| %.2e\n", px[0],
              py[0], L[0], dpx, dpy, dL);
  // Internal forces cancel in every step, so the linear momentum is conserved by the
  // time integrator up to the Newton tolerance; the angular momentum up to O(dt²).
  EXPECT_LT(dpx, 1e-8 * std::abs(px[0]) + 1e-9);
  EXPECT_LT(dpy, 1e-8 * std::abs(py[0]) + 1e-9);
  EXPECT_LT(dL, 1e-5 * std::max(1.0, std::abs(L[0])));
  EXPECT_GT(std::abs(L[0]), 0.1);  // the beam's vibration carries angular momentum
}

const std::string kGuideGround =
    R"(<prismaticGuide name="guide" beam="beam" domain="inside" opening="1 0" direction="1 0"
                  openingTerm="opening_term"/>)";

std::string spaghettiOnBody(const std::string& bodyMotion, const std::string& tip, const std::string& initial) {
  std::string s = slurp("models/paper/sliding_spaghetti.xml");
  s = replaced(s, kGuideGround,
               R"(<rigidBody name="frame" m="1" J="1"/>)" + bodyMotion +
                   R"(<prismaticGuide name="guide" beam="beam" domain="inside" body="frame" opening="1 0"
                                       direction="1 0" openingTerm="opening_term"/>)" +
                   initial);
  if (!tip.empty()) {
    const auto a = s.find("<prescribe name=\"tip_motion\"");
    const auto b = s.find("/>", a) + 2;
    s.replace(a, b - a, tip);
  }
  return replaced(s, R"(<parameter name="tEnd" value="4"/>)", R"(<parameter name="tEnd" value="1.5"/>)");
}

TEST(RigidBodies, GuideOnABodyHeldStillReproducesTheGroundGuide) {
  const std::string ground =
      replaced(slurp("models/paper/sliding_spaghetti.xml"), R"(<parameter name="tEnd" value="4"/>)",
               R"(<parameter name="tEnd" value="1.5"/>)");
  const auto a = runText(ground);
  const auto b = runText(spaghettiOnBody(R"(<fix body="frame" coordinates="x y phi"/>)", "", ""));
  ASSERT_EQ(a.size(), b.size());
  double d = 0;
  for (const char* col : {"tip.u1", "tip.u2", "opening.X"}) {
    const auto x = a.col(col), y = b.col(col);
    for (std::size_t i = 0; i < x.size(); ++i) d = std::max(d, std::abs(x[i] - y[i]));
  }
  EXPECT_LT(d, 1e-12);
}

TEST(RigidBodies, GuideOnATranslatingBodyIsGalileanInvariant) {
  const double V = 0.7;
  const std::string v = std::to_string(V);
  const auto ground =
      runText(replaced(slurp("models/paper/sliding_spaghetti.xml"), R"(<parameter name="tEnd" value="4"/>)",
                       R"(<parameter name="tEnd" value="1.5"/>)"));
  // The guide moves at V; the pull is relative to it; the beam starts moving with it.
  const auto moving = runText(
      spaghettiOnBody("<prescribe body=\"frame\" coordinate=\"x\" value=\"" + v + "*t\" velocity=\"" + v +
                          "\" acceleration=\"0\"/>"
                          "<fix body=\"frame\" coordinates=\"y phi\"/>",
                      "<prescribe name=\"tip_motion\" beam=\"beam\" xi=\"0\" coordinate=\"u1\" initialRate=\"" + v +
                          "\"\n"
                          "             acceleration=\"t &lt; T/2 ? -2*a0*t/T : (t &lt; T ? -2*a0*(1 - t/T) : 0)\"/>",
                      "<initial beam=\"beam\" u1dot=\"" + v + "\"/>"));
  ASSERT_EQ(ground.size(), moving.size());
  const auto t = ground.col("t");
  const auto u1 = ground.col("tip.u1"), u2 = ground.col("tip.u2"), X = ground.col("opening.X");
  const auto m1 = moving.col("tip.u1"), m2 = moving.col("tip.u2"), mX = moving.col("opening.X");
  double d = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    d = std::max({d, std::abs(m1[i] - V * t[i] - u1[i]), std::abs(m2[i] - u2[i]), std::abs(mX[i] - X[i])});
  std::printf("[table] spaghetti in a frame translating at %.1f m/s: max difference from the ground guide %.2e m\n", V,
              d);
  // The same equations in a moving frame: equal up to the Newton tolerance per step.
  EXPECT_LT(d, 1e-7);
}

TEST(RigidBodies, SpinUpStaysBoundedAndSmall) {
  const auto c = test::runModel("models/benchmarks/spin_up.xml");
  const auto t = c.col("t"), y = c.col("tip.y"), x = c.col("tip.x");
  ASSERT_NEAR(t.back(), 30.0, 1e-9);
  double ymax = 0, late = 0, xdev = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    ymax = std::max(ymax, std::abs(y[i]));
    xdev = std::max(xdev, std::abs(x[i] - 10.0));
    if (t[i] > 20) late = std::max(late, std::abs(y[i]));
  }
  std::printf(
      "[table] spin-up: max |tip deflection| in the hub frame %.4f m, after t = 20 s %.4f m, max axial %.4f m\n", ymax,
      late, xdev);
  EXPECT_LT(ymax, 0.1 * 10);  // small relative to L
  EXPECT_GT(ymax, 0.3);       // the lag during the spin-up (about 0.5 m)
  EXPECT_LT(late, 0.05);      // small oscillations after the manoeuvre
  EXPECT_LT(xdev, 0.05);
}

}  // namespace
}  // namespace slidebeam
