// BeamGE2D: exact tangents, symmetric mass and stiffness, rigid-body invariance of the
// strain energy, and general reference geometry (inclined, arc meshes).
#include <gtest/gtest.h>

#include <cmath>

#include "constraints/prescribed_coordinates.h"
#include "elements/beam_ge2d.h"
#include "elements/loads/distributed_load.h"
#include "elements/loads/point_load.h"
#include "model/model.h"
#include "tests/support/random_state.h"

namespace slidebeam {
namespace {

// An arc beam (6 elements, sweep 1.2 rad) pinned at its root, under a distributed and a
// point load, built through the C++ API.
class ArcBeam : public ::testing::Test {
 protected:
  ArcBeam() {
    beam = &m.add<BeamGE2D>("b", BeamSection{1e4, 5e3, 2, 3, 0.01}, BeamGE2D::mesh({0, 0}, {1, 1}, 6, 1.2));
    auto zero = std::make_shared<ConstantFunction>(0.0);
    m.add<PrescribedCoordinates>("root", std::vector<PrescribedCoordinates::Item>{{beam->coord(0, 0), zero, "u1"},
                                                                                  {beam->coord(0, 1), zero, "u2"}});
    m.add<DistributedLoad>("q", *beam, 0, beam->numElements() - 1, std::array<double, 3>{1, -2, 0.5}, nullptr);
    m.add<PointLoad>("P", *beam, 0.3, std::array<double, 3>{1, 3, 0}, nullptr);
    m.finalize();
  }
  Model m;
  BeamGE2D* beam = nullptr;
};

TEST_F(ArcBeam, TangentsMatchFiniteDifferences) {
  test::expectExactTangents(m.system(), m.system().makeState(), 0.2, 3, 1e-6, 1e-9);
}

TEST_F(ArcBeam, MassAndStiffnessAreSymmetric) {
  State s = m.system().makeState();
  test::perturb(m.system(), s, 0.3, 5);
  for (const JacobianCoefficients c : {JacobianCoefficients{1, 0, 0}, JacobianCoefficients{0, 0, 1}}) {
    const Eigen::MatrixXd J = test::denseJacobian(m.system(), s, c);
    EXPECT_LT((J - J.transpose()).cwiseAbs().maxCoeff(), 1e-10 * J.cwiseAbs().maxCoeff());
  }
}

TEST_F(ArcBeam, StrainEnergyIsInvariantUnderRigidMotion) {
  const BeamGE2D& b = *beam;
  State s = m.system().makeState();
  // Displacements are in the free coordinates except the fixed root; build the state
  // directly: deform, then superpose a rigid rotation α about the origin and a shift.
  Eigen::VectorXd z = s.z;
  auto strain = [&](const Eigen::VectorXd& zz) {
    State y = s;
    y.z = zz;
    return b.energy(y.eval()).strain;
  };
  for (int n = 0; n < b.numNodes(); ++n) {
    z[b.index(n, 0)] = 0.01 * n * n;
    z[b.index(n, 1)] = -0.02 * n;
    z[b.index(n, 2)] = 0.05 * std::sin(n);
  }
  const double W0 = strain(z);
  EXPECT_GT(W0, 1e-3);
  const double a = 0.7, c = std::cos(a), sn = std::sin(a), tx = 0.3, ty = -1.1;
  Eigen::VectorXd zr = z;
  for (int n = 0; n < b.numNodes(); ++n) {
    const auto X = b.referencePosition(n);
    const double x = X[0] + z[b.index(n, 0)], y = X[1] + z[b.index(n, 1)];
    zr[b.index(n, 0)] = c * x - sn * y + tx - X[0];
    zr[b.index(n, 1)] = sn * x + c * y + ty - X[1];
    zr[b.index(n, 2)] = z[b.index(n, 2)] + a;
  }
  EXPECT_NEAR(strain(zr), W0, 1e-10 * W0);
  // A rigid motion of the reference configuration carries no strain at all.
  Eigen::VectorXd z0 = s.z;
  for (int n = 0; n < b.numNodes(); ++n) {
    const auto X = b.referencePosition(n);
    z0[b.index(n, 0)] = c * X[0] - sn * X[1] + tx - X[0];
    z0[b.index(n, 1)] = sn * X[0] + c * X[1] + ty - X[1];
    z0[b.index(n, 2)] = a;
  }
  EXPECT_LT(strain(z0), 1e-20);
}

TEST(BeamGE2D, ArcMeshEndsAtItsEndsAndTurnsBySweep) {
  const auto p = BeamGE2D::mesh({0, 0}, {1, 1}, 8, 1.2);
  EXPECT_NEAR(p.back()[0], 1.0, 1e-14);
  EXPECT_NEAR(p.back()[1], 1.0, 1e-14);
  const double a0 = std::atan2(p[1][1] - p[0][1], p[1][0] - p[0][0]);
  const double a1 = std::atan2(p[8][1] - p[7][1], p[8][0] - p[7][0]);
  EXPECT_NEAR(a1 - a0, 1.2 * 7.0 / 8.0, 1e-12);  // chords turn by sweep/n per element
  // All points on one circle.
  const auto q = BeamGE2D::mesh({0, 0}, {2, 0}, 4, M_PI);
  for (const auto& x : q) EXPECT_NEAR(std::hypot(x[0] - 1, x[1]), 1.0, 1e-12);
}

}  // namespace
}  // namespace slidebeam
