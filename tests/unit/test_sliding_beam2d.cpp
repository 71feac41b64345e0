// SlidingBeam2D assembled in a System: exact tangents with guides, supports and loads
// on moving boundaries; equivalence with BeamGE2D when all boundaries are material.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "elements/beam_ge2d.h"
#include "elements/sliding_beam2d.h"
#include "tests/support/random_state.h"
#include "tests/support/scene_fixture.h"

namespace slidebeam {
namespace {

const char* kGuided = R"(<scene>
  <slidingBeam name="b" EA="2e3" GA="8e2" EI="7" rhoA="2" rhoI="0.01">
    <domain name="in" length="1" elements="3"/>
    <domain name="mid" length="2" elements="4"/>
    <domain name="out" length="1.5" elements="3"/>
  </slidingBeam>
  <prescribe beam="b" xi="0" coordinate="u1" value="-0.1*t^2"/>
  <prismaticGuide name="g" beam="b" domain="in" opening="1 0" direction="1 0" fixRotation="1"/>
  <section name="s" beam="b" at="mid.end" x="3"/>
  <distributedLoad beam="b" domain="mid" f1="1" f2="-20" m="2"/>
  <distributedLoad beam="b" f2="-5"/>
  <pointLoad beam="b" at="mid.end" F1="3" F2="-7" M="1"/>
  <pointLoad beam="b" xi="3.7" F2="-2"/>
  <boundary beam="b" at="out.end" kinematic="4.5 - 0.2*t"/>
  <dynamic dt="1e-3" tEnd="1e-3"/>
</scene>)";

TEST(SlidingBeam2D, AssembledTangentsMatchFiniteDifferences) {
  Scene sc = test::sceneFromText(kGuided);
  State s = sc.model.system().makeState(0.3);
  test::perturb(sc.model.system(), s, 0.05, 17);
  const auto c = test::checkTangents(sc.model.system(), s);
  EXPECT_LT(c.k, 1e-6);
  EXPECT_LT(c.d, 1e-7);
  EXPECT_LT(c.m, 1e-7);
}

TEST(SlidingBeam2D, OpeningTermOffKeepsTangentsExact) {
  std::string xml = kGuided;
  xml.replace(xml.find("fixRotation=\"1\""), 15, "openingTerm=\"0\"");
  Scene sc = test::sceneFromText(xml);
  State s = sc.model.system().makeState(0.1);
  test::perturb(sc.model.system(), s, 0.05, 4);
  EXPECT_LT(test::checkTangents(sc.model.system(), s).k, 1e-6);
}

TEST(SlidingBeam2D, StaticStiffnessOfGuidedBeamIsSymmetricWithoutOpeningTerm) {
  // Without the opening term, with loads over the whole beam (a potential) and ground
  // constraints, statics is a constrained minimum: the tangent is symmetric.
  Scene sc = test::sceneFromText(R"(<scene>
    <slidingBeam name="b" EA="2e3" GA="8e2" EI="7" rhoA="2" rhoI="0.01">
      <domain name="in" length="1" elements="3"/><domain name="out" length="2" elements="4"/>
    </slidingBeam>
    <prismaticGuide name="g" beam="b" domain="in" opening="1 0" openingTerm="0"/>
    <distributedLoad beam="b" f1="1" f2="-20" m="2"/>
    <static/></scene>)");
  State s = sc.model.system().makeState(0.0);
  test::perturb(sc.model.system(), s, 0.05, 9);
  s.zd.setZero();
  s.zdd.setZero();
  const Eigen::MatrixXd K = test::denseJacobian(sc.model.system(), s, {1, 0, 0});
  EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-9 * K.cwiseAbs().maxCoeff());
}

// A load acts on whatever material is under it; moving a boundary while the material
// field stays put must not do work: r_load · δQ = 0 along δX_k = 1, δŨ_j = U' ∂X(ξ_j)/∂X_k.
TEST(SlidingBeam2D, LoadsDoNoWorkWhenOnlyTheMeshSlides) {
  for (const char* load : {R"(<distributedLoad name="L" beam="b" domain="mid" f1="1" f2="-20" m="2"/>)",
                           R"(<pointLoad name="L" beam="b" at="mid.start" F1="3" F2="-7" M="1"/>)",
                           R"(<pointLoad name="L" beam="b" xi="1.7" F1="3" F2="-7" M="1"/>)"}) {
    const std::string xml = std::string(R"(<scene>
      <slidingBeam name="b" EA="2e3" GA="8e2" EI="7" rhoA="2" rhoI="0.01">
        <domain name="in" length="1" elements="3"/><domain name="mid" length="2" elements="4"/>
        <domain name="out" length="1.5" elements="3"/>
      </slidingBeam>
      <section beam="b" at="mid.start" x="1"/><section beam="b" at="mid.end" x="3"/>)") +
                            load + "<static/></scene>";
    Scene sc = test::sceneFromText(xml);
    auto& beam = dynamic_cast<SlidingBeam2D&>(*sc.model.system().find("b"));
    State s = sc.model.system().makeState();
    // Material field U(X) = A + B X (linear: exact in every domain), boundaries moved.
    const double A[3] = {0.01, -0.02, 0.03}, B[3] = {0.05, 0.1, -0.04};
    s.z[beam.boundaryIndex(1)] = 1.1;
    s.z[beam.boundaryIndex(2)] = 2.9;
    for (int n = 0; n < beam.numNodes(); ++n) {
      const double X = beam.materialCoordinate(beam.node(n).xi, s.eval());
      for (int c = 0; c < 3; ++c) s.z[beam.index(n, c)] = A[c] + B[c] * X;
    }
    for (int k : {1, 2}) {
      Eigen::VectorXd dz = Eigen::VectorXd::Zero(s.z.size());
      dz[beam.boundaryIndex(k)] = 1.0;
      State probe = s;
      probe.z += 1e-6 * dz;
      for (int n = 0; n < beam.numNodes(); ++n) {
        const double dX = (beam.materialCoordinate(beam.node(n).xi, probe.eval()) -
                           beam.materialCoordinate(beam.node(n).xi, s.eval())) /
                          1e-6;
        for (int c = 0; c < 3; ++c) dz[beam.index(n, c)] = B[c] * dX;
      }
      std::array<Eigen::VectorXd, 4> r;
      sc.model.system().channelResiduals(s.eval(), r);
      EXPECT_NEAR(r[static_cast<int>(WorkChannel::Load)].dot(dz), 0.0, 1e-9) << load << " boundary " << k;
    }
  }
}

TEST(SlidingBeam2D, MaterialBoundariesReproduceBeamGE2DResidual) {
  const std::string section = R"(EA="2e3" GA="8e2" EI="7" rhoA="2" rhoI="0.01")";
  Scene sb = test::sceneFromText("<scene><slidingBeam name=\"b\" " + section + R"(>
      <domain name="a" length="1" elements="4"/><domain name="b" length="0.5" elements="3"/>
      <domain name="c" length="1.5" elements="5"/></slidingBeam><static/></scene>)");
  // Same nodes as the sliding mesh: xi = 0..1 by 4, 1..1.5 by 3, 1.5..3 by 5.
  std::string nodes;
  auto add = [&](double a, double b, int n, bool first) {
    char buf[64];
    for (int i = first ? 0 : 1; i <= n; ++i) {
      // The sliding mesh places node i of a domain at a + (b − a)·i/n: same arithmetic here.
      std::snprintf(buf, sizeof buf, "%.17g 0;", a + (b - a) * i / n);
      nodes += buf;
    }
  };
  add(0, 1, 4, true);
  add(1, 1.5, 3, false);
  add(1.5, 3, 5, false);
  Scene ge = test::sceneFromText("<scene><beam name=\"b\" nodes=\"" + nodes + "\" " + section + "/><static/></scene>");
  auto& S = dynamic_cast<SlidingBeam2D&>(*sb.model.system().find("b"));
  auto& G = dynamic_cast<BeamGE2D&>(*ge.model.system().find("b"));
  ASSERT_EQ(S.numNodes(), G.numNodes());
  State ss = sb.model.system().makeState(), sg = ge.model.system().makeState();
  test::perturb(ge.model.system(), sg, 0.2, 8);
  for (int n = 0; n < G.numNodes(); ++n)
    for (int c = 0; c < 3; ++c) {
      ss.z[S.index(n, c)] = sg.z[G.index(n, c)];
      ss.zd[S.index(n, c)] = sg.zd[G.index(n, c)];
      ss.zdd[S.index(n, c)] = sg.zdd[G.index(n, c)];
    }
  Eigen::VectorXd rs, rg;
  sb.model.system().residual(ss.eval(), rs);
  ge.model.system().residual(sg.eval(), rg);
  double d = 0, m = 0;
  for (int n = 0; n < G.numNodes(); ++n)
    for (int c = 0; c < 3; ++c) {
      d = std::max(d, std::abs(rs[S.index(n, c)] - rg[G.index(n, c)]));
      m = std::max(m, std::abs(rg[G.index(n, c)]));
    }
  EXPECT_LT(d, 1e-12 * m);
}

TEST(SlidingBeam2D, OuterBoundaryCannotDependOnTheDeformation) {
  Scene sc = test::sceneFromText(R"(<scene>
    <slidingBeam name="b" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"><domain name="a" length="1" elements="2"/>
      <domain name="c" length="1" elements="2"/></slidingBeam><static/></scene>)");
  auto& beam = dynamic_cast<SlidingBeam2D&>(*sc.model.system().find("b"));
  for (int k : {0, 2}) {
    try {
      beam.setBoundaryFree(k, "test");
      FAIL() << "no error for boundary " << k;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("outer boundary"), std::string::npos) << e.what();
    }
  }
  // In a scene: a guide over the whole beam would make its opening an outer boundary.
  const std::string e = test::sceneError(R"(<scene>
    <slidingBeam name="b" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"><domain name="a" length="1" elements="2"/></slidingBeam>
    <prismaticGuide name="g" beam="b" domain="a" opening="1 0"/><static/></scene>)");
  EXPECT_NE(e.find("test.xml:3: <prismaticGuide> 'g'"), std::string::npos) << e;
}

TEST(SlidingBeam2D, CollapsedDomainStopsWithAClearMessage) {
  Scene sc = test::sceneFromText(R"(<scene>
    <slidingBeam name="b" EA="1" GA="1" EI="1" rhoA="1" rhoI="1"><domain name="a" length="1" elements="2"/>
      <domain name="c" length="1" elements="2"/></slidingBeam><static/></scene>)");
  auto& beam = dynamic_cast<SlidingBeam2D&>(*sc.model.system().find("b"));
  State s = sc.model.system().makeState();
  s.z[beam.boundaryIndex(1)] = 2.0 - 1e-5;
  try {
    sc.model.system().checkState(s.eval());
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("domain 'c' collapsed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace slidebeam
