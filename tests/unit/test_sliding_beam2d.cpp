// SlidingBeam2D assembled in a System: exact tangents with guides, supports and loads
// on moving boundaries; equivalence with BeamGE2D when all boundaries are material.
// Models are built through the C++ API.
#include <gtest/gtest.h>

#include "constraints/moving_support.h"
#include "constraints/prescribed_coordinates.h"
#include "constraints/prismatic_guide.h"
#include "core/errors.h"
#include "elements/beam_ge2d.h"
#include "elements/loads/distributed_load.h"
#include "elements/loads/point_load.h"
#include "elements/sliding_beam2d.h"
#include "model/model.h"
#include "tests/support/random_state.h"

namespace slidebeam {
namespace {

const BeamSection kSection{2e3, 8e2, 7, 2, 0.01};

SlidingBeam2D& threeDomains(Model& m, double outLength = 1.5) {
  return m.add<SlidingBeam2D>(
      "b", kSection,
      std::vector<SlidingBeam2D::DomainSpec>{{"in", 1, 3, {}}, {"mid", 2, 4, {}}, {"out", outLength, 3, {}}},
      std::nullopt, 0.0, 0.0, 0.0);
}

// A beam retrieved into a guide through a spatially fixed section, with loads on a
// domain, at a boundary and inside a domain, and a kinematic end.
void guidedBeam(Model& m, PrismaticGuide::Options guide) {
  SlidingBeam2D& b = threeDomains(m);
  auto pull = timeFunction([](double t) { return TimeValue{-0.1 * t * t, -0.2 * t, -0.2}; });
  m.add<PrescribedCoordinates>("pull", std::vector<PrescribedCoordinates::Item>{{b.coord(0, 0), pull, "u1"}});
  m.add<PrismaticGuide>("g", b, 0, FrameSpec::ground(1, 0, 0), guide);
  m.add<MovingSupport>("s", b, b.boundaryXi(2), sectionFrame(b, 3.0), MovingSupport::Options{});
  const auto [e0, e1] = b.elementRange(1, 1);
  m.add<DistributedLoad>("q_mid", b, e0, e1, std::array<double, 3>{1, -20, 2}, nullptr);
  m.add<DistributedLoad>("q", b, 0, b.numElements() - 1, std::array<double, 3>{0, -5, 0}, nullptr);
  m.add<PointLoad>("P_boundary", b, b.boundaryXi(2), std::array<double, 3>{3, -7, 1}, nullptr);
  m.add<PointLoad>("P_inside", b, 3.7, std::array<double, 3>{0, -2, 0}, nullptr);
  b.setBoundaryKinematic(3, timeFunction([](double t) { return TimeValue{4.5 - 0.2 * t, -0.2, 0}; }), "test");
  m.finalize();
}

TEST(SlidingBeam2D, AssembledTangentsMatchFiniteDifferences) {
  Model m;
  PrismaticGuide::Options guide;
  guide.fixRotation = true;
  guidedBeam(m, guide);
  test::expectExactTangents(m.system(), m.system().makeState(0.3), 0.05, 17);
}

TEST(SlidingBeam2D, OpeningTermOffKeepsTangentsExact) {
  Model m;
  PrismaticGuide::Options guide;
  guide.openingTerm = false;
  guidedBeam(m, guide);
  State s = m.system().makeState(0.1);
  test::perturb(m.system(), s, 0.05, 4);
  EXPECT_LT(test::checkTangents(m.system(), s).k, 1e-6);
}

TEST(SlidingBeam2D, StaticStiffnessOfGuidedBeamIsSymmetricWithoutOpeningTerm) {
  // Without the opening term, with loads over the whole beam (a potential) and ground
  // constraints, statics is a constrained minimum: the tangent is symmetric.
  Model m;
  auto& b =
      m.add<SlidingBeam2D>("b", kSection, std::vector<SlidingBeam2D::DomainSpec>{{"in", 1, 3, {}}, {"out", 2, 4, {}}},
                           std::nullopt, 0.0, 0.0, 0.0);
  PrismaticGuide::Options guide;
  guide.openingTerm = false;
  m.add<PrismaticGuide>("g", b, 0, FrameSpec::ground(1, 0, 0), guide);
  m.add<DistributedLoad>("q", b, 0, b.numElements() - 1, std::array<double, 3>{1, -20, 2}, nullptr);
  m.finalize();
  State s = m.system().makeState(0.0);
  test::perturb(m.system(), s, 0.05, 9);
  s.zd.setZero();
  s.zdd.setZero();
  const Eigen::MatrixXd K = test::denseJacobian(m.system(), s, {1, 0, 0});
  EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-9 * K.cwiseAbs().maxCoeff());
}

TEST(SlidingBeam2D, LoadsDoNoWorkWhenOnlyTheMeshSlides) {
  const std::array<double, 3> f{1, -20, 2}, F{3, -7, 1};
  for (int load = 0; load < 3; ++load) {
    Model m;
    SlidingBeam2D& beam = threeDomains(m);
    m.add<MovingSupport>("s1", beam, beam.boundaryXi(1), sectionFrame(beam, 1.0), MovingSupport::Options{});
    m.add<MovingSupport>("s2", beam, beam.boundaryXi(2), sectionFrame(beam, 3.0), MovingSupport::Options{});
    const auto [e0, e1] = beam.elementRange(1, 1);
    if (load == 0) m.add<DistributedLoad>("L", beam, e0, e1, f, nullptr);        // on domain mid
    if (load == 1) m.add<PointLoad>("L", beam, beam.boundaryXi(1), F, nullptr);  // at mid.start
    if (load == 2) m.add<PointLoad>("L", beam, 1.7, F, nullptr);                 // inside mid
    m.finalize();
    State s = m.system().makeState();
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
      m.system().channelResiduals(s.eval(), r);
      EXPECT_NEAR(r[static_cast<int>(WorkChannel::Load)].dot(dz), 0.0, 1e-9) << "load " << load << " boundary " << k;
    }
  }
}

TEST(SlidingBeam2D, MaterialBoundariesReproduceBeamGE2DResidual) {
  Model sb, ge;
  auto& S = sb.add<SlidingBeam2D>(
      "b", kSection, std::vector<SlidingBeam2D::DomainSpec>{{"a", 1, 4, {}}, {"b", 0.5, 3, {}}, {"c", 1.5, 5, {}}},
      std::nullopt, 0.0, 0.0, 0.0);
  // Same nodes as the sliding mesh, which places node i of a domain at a + (b − a)·i/n.
  std::vector<std::array<double, 2>> nodes;
  auto add = [&](double a, double b, int n, bool first) {
    for (int i = first ? 0 : 1; i <= n; ++i) nodes.push_back({a + (b - a) * i / n, 0.0});
  };
  add(0, 1, 4, true);
  add(1, 1.5, 3, false);
  add(1.5, 3, 5, false);
  auto& G = ge.add<BeamGE2D>("b", kSection, nodes);
  sb.finalize();
  ge.finalize();
  ASSERT_EQ(S.numNodes(), G.numNodes());
  State ss = sb.system().makeState(), sg = ge.system().makeState();
  test::perturb(ge.system(), sg, 0.2, 8);
  for (int n = 0; n < G.numNodes(); ++n)
    for (int c = 0; c < 3; ++c) {
      ss.z[S.index(n, c)] = sg.z[G.index(n, c)];
      ss.zd[S.index(n, c)] = sg.zd[G.index(n, c)];
      ss.zdd[S.index(n, c)] = sg.zdd[G.index(n, c)];
    }
  Eigen::VectorXd rs, rg;
  sb.system().residual(ss.eval(), rs);
  ge.system().residual(sg.eval(), rg);
  double d = 0, m = 0;
  for (int n = 0; n < G.numNodes(); ++n)
    for (int c = 0; c < 3; ++c) {
      d = std::max(d, std::abs(rs[S.index(n, c)] - rg[G.index(n, c)]));
      m = std::max(m, std::abs(rg[G.index(n, c)]));
    }
  EXPECT_LT(d, 1e-12 * m);
}

SlidingBeam2D& twoUnitDomains(Model& m) {
  return m.add<SlidingBeam2D>("b", BeamSection{1, 1, 1, 1, 1},
                              std::vector<SlidingBeam2D::DomainSpec>{{"a", 1, 2, {}}, {"c", 1, 2, {}}}, std::nullopt,
                              0.0, 0.0, 0.0);
}

TEST(SlidingBeam2D, OuterBoundaryCannotDependOnTheDeformation) {
  Model m;
  SlidingBeam2D& beam = twoUnitDomains(m);
  for (int k : {0, 2}) {
    try {
      beam.setBoundaryFree(k, "test");
      FAIL() << "no error for boundary " << k;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("outer boundary"), std::string::npos) << e.what();
    }
  }
}

TEST(SlidingBeam2D, CollapsedDomainStopsWithAClearMessage) {
  Model m;
  SlidingBeam2D& beam = twoUnitDomains(m);
  m.finalize();
  State s = m.system().makeState();
  s.z[beam.boundaryIndex(1)] = 2.0 - 1e-5;
  try {
    m.system().checkState(s.eval());
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("domain 'c' collapsed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace slidebeam
