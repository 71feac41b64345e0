// A constant force crossing a simply supported beam (models/benchmarks/moving_load_bridge.xml)
// in the Euler–Bernoulli limit (GA = EA = 1e10, tiny ρI), against the classical modal
// series (Frýba, "Vibration of solids and structures under moving loads", §1): with
// φ_n = sin(nπx/L), ω_n = (nπ/L)² √(EI/ρA), Ω_n = nπv/L, φ0 = nπx0/L, F = 2P/(ρA L),
//   q_n = F/(ω_n² − Ω_n²) [sin(Ω_n t + φ0) − sin φ0 cos ω_n t − (Ω_n/ω_n) cos φ0 sin ω_n t]
// while the force is on the beam (it enters at x0 at t = 0), free vibration after.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

struct Bridge {
  double L = 10, EI = 1e6, rhoA = 100, P = -1000, x0 = 0.5, x1 = 9.5, v = 20;
  int modes = 60;
  double t1() const { return (x1 - x0) / v; }
  // Mid-span deflection [m] at time t.
  double mid(double t) const {
    double w = 0;
    for (int n = 1; n <= modes; ++n) {
      const double k = n * M_PI / L, om = k * k * std::sqrt(EI / rhoA), Om = k * v, ph = k * x0;
      const double A = 2 * P / (rhoA * L) / (om * om - Om * Om);
      auto q = [&](double s) {
        return A *
               (std::sin(Om * s + ph) - std::sin(ph) * std::cos(om * s) - Om / om * std::cos(ph) * std::sin(om * s));
      };
      auto qd = [&](double s) {
        return A * (Om * std::cos(Om * s + ph) + om * std::sin(ph) * std::sin(om * s) -
                    Om * std::cos(ph) * std::cos(om * s));
      };
      double qn;
      if (t <= t1()) {
        qn = q(t);
      } else {
        const double q1 = q(t1()), v1 = qd(t1()), s = t - t1();
        qn = q1 * std::cos(om * s) + v1 / om * std::sin(om * s);
      }
      w += qn * std::sin(n * M_PI / 2);
    }
    return w;
  }
};

struct Compare {
  double maxError, maxExact, maxFe;
};

Compare compare(double v, int n) {
  const auto c =
      test::runModel("models/benchmarks/moving_load_bridge.xml", {{"v", std::to_string(v)}, {"n", std::to_string(n)}});
  Bridge b;
  b.v = v;
  const auto t = c.col("t"), w = c.col("mid.u2");
  Compare r{0, 0, 0};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double e = b.mid(t[i]);
    r.maxError = std::max(r.maxError, std::abs(w[i] - e));
    r.maxExact = std::max(r.maxExact, std::abs(e));
    r.maxFe = std::max(r.maxFe, std::abs(w[i]));
  }
  return r;
}

TEST(MovingLoad, ModalSeriesIsConverged) {
  Bridge a, b;
  b.modes = 240;
  double d = 0;
  for (double t = 0; t < a.t1() + 0.5; t += 1e-3) d = std::max(d, std::abs(a.mid(t) - b.mid(t)));
  EXPECT_LT(d, 1e-7);
  // Quasi-static limit: a slow load entering at the support gives, when it reaches
  // mid-span, the static deflection P L³/(48 EI).
  a.v = 1e-4;  // the transient left by the entry is (Ω1/ω1) = 3e-6 of the static value
  a.x0 = 0.0;
  a.x1 = 10.0;
  EXPECT_NEAR(a.mid(5.0 / a.v) / (a.P * std::pow(a.L, 3) / (48 * a.EI)), 1.0, 1e-4);
}

TEST(MovingLoad, MidSpanHistoryConvergesToTheModalSolution) {
  std::vector<double> err;
  for (int n : {32, 64, 128}) {
    const Compare c = compare(20, n);
    err.push_back(c.maxError / c.maxExact);
  }
  std::printf("[table] moving load v=20 m/s: max |w_FE - w_modal| / max |w| at mid-span, n=32,64,128: %.3e %.3e %.3e\n",
              err[0], err[1], err[2]);
  EXPECT_LT(err[1], err[0]);
  EXPECT_LT(err[2], err[1]);
  EXPECT_LT(err[1], 2e-2);
}

TEST(MovingLoad, DynamicAmplificationAtSeveralSpeeds) {
  const double wStatic = 1000.0 * 1000.0 / (48 * 1e6);  // P L³ / (48 EI)
  for (double v : {10.0, 20.0, 40.0}) {
    const Compare c = compare(v, 64);
    std::printf("[table] moving load v=%g m/s: dynamic amplification FE %.4f, modal %.4f\n", v, c.maxFe / wStatic,
                c.maxExact / wStatic);
    EXPECT_NEAR(c.maxFe / c.maxExact, 1.0, 1e-2) << "v=" << v;
  }
}

}  // namespace
}  // namespace slidebeam
