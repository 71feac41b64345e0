// Cantilever rolled up by an end moment M = m·2π EI/L: the continuum beam bends into an
// arc of curvature κ = M/EI (N = Q = 0, so ε = γ = 0 exactly). With one Gauss point per
// element each element carries ε = γ = 0 at its midpoint, i.e. a chord of length h along
// t1(θ_mid), and θ is linear: the discrete beam is the regular polygon inscribed in a
// circle of radius R_h = h / (2 sin(κh/2)). At m = 1 the turning angles add up to 2π and
// the polygon closes exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

struct Tip {
  double u1, u2, th;
};

Tip run(double m, int n) {
  const auto c = test::runModel("models/benchmarks/cantilever_end_moment.xml",
                                {{"m", std::to_string(m)}, {"n", std::to_string(n)}});
  return {c.col("tip.u1")[0], c.col("tip.u2")[0], c.col("tip.theta")[0]};
}

Tip arc(double m, double R) {  // tip of an arc of radius R turning by 2πm, L = 1
  const double phi = 2 * M_PI * m;
  return {R * std::sin(phi) - 1.0, R * (1 - std::cos(phi)), phi};
}

TEST(EndMoment, FullCircleClosesIntoARegularPolygon) {
  for (int n : {8, 32}) {
    const Tip t = run(1.0, n);
    EXPECT_LT(std::hypot(t.u1 + 1.0, t.u2), 1e-6) << "tip returns to the root, n=" << n;
    EXPECT_NEAR(t.th, 2 * M_PI, 1e-9);
  }
}

TEST(EndMoment, DiscreteSolutionIsTheInscribedPolygon) {
  for (double m : {0.25, 0.5}) {
    const int n = 16;
    const double h = 1.0 / n, kappa = 2 * M_PI * m;
    const Tip t = run(m, n), p = arc(m, h / (2 * std::sin(kappa * h / 2)));
    EXPECT_NEAR(t.u1, p.u1, 1e-9);
    EXPECT_NEAR(t.u2, p.u2, 1e-9);
  }
}

TEST(EndMoment, TipConvergesAtSecondOrderToTheClosedForm) {
  for (double m : {0.25, 0.5}) {
    const Tip exact = arc(m, 1.0 / (2 * M_PI * m));
    std::vector<double> err;
    for (int n : {8, 16, 32, 64}) {
      const Tip t = run(m, n);
      err.push_back(std::hypot(t.u1 - exact.u1, t.u2 - exact.u2));
    }
    std::printf("[table] end moment m=%g tip position error n=8,16,32,64: %.3e %.3e %.3e %.3e\n", m, err[0], err[1],
                err[2], err[3]);
    for (std::size_t i = 1; i < err.size(); ++i) EXPECT_NEAR(std::log2(err[i - 1] / err[i]), 2.0, 0.05);
  }
}

}  // namespace
}  // namespace slidebeam
