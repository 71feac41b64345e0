// Lee's frame (models/benchmarks/lee_frame.xml) traced by arc length against an
// independent reference computed here: a shooting solution of the Reissner beam
// equations of the frame (extensible and shearable like the elements), followed by
// pseudo-arclength continuation in (θ₀, H, V, P). The limit loads and the snap-back
// turning points converge at second order in the element count; the whole path is
// compared at many points (docs/validation.md "Path following").
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>

#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

constexpr double kE = 7.2e6, kEA = kE * 6, kEI = kE * 2, kGA = 5.0 / 6.0 * kE / 2.6 * 6, kL = 120, kA = 24;

struct Point {
  double P, u1, u2;  // load, load-point displacements
};

// Integrates from the pinned foot with rotation θ₀, base force n = (H, V) (the force the
// upper part exerts on the lower), for load P at the load point; returns the three end
// conditions (x − 120, y − 120, m at the pinned end) and the load point's displacement.
Eigen::Vector3d shoot(const Eigen::Vector4d& q, Point* at = nullptr) {
  const double P = q[3];
  double x = 0, y = 0, th = M_PI / 2 + q[0], m = 0, H = q[1], V = q[2];
  auto f = [&](const std::array<double, 4>& s) {  // s = x, y, θ, m
    const double c = std::cos(s[2]), sn = std::sin(s[2]);
    const double N = H * c + V * sn, Q = -H * sn + V * c;
    const double e = N / kEA, g = Q / kGA;
    const double xp = (1 + e) * c - g * sn, yp = (1 + e) * sn + g * c;
    return std::array<double, 4>{xp, yp, s[3] / kEI, -(xp * V - yp * H)};
  };
  auto integrate = [&](double length, int steps) {
    const double h = length / steps;
    std::array<double, 4> s{x, y, th, m};
    for (int i = 0; i < steps; ++i) {
      auto add = [](const std::array<double, 4>& a, const std::array<double, 4>& b, double w) {
        return std::array<double, 4>{a[0] + w * b[0], a[1] + w * b[1], a[2] + w * b[2], a[3] + w * b[3]};
      };
      const auto k1 = f(s), k2 = f(add(s, k1, h / 2)), k3 = f(add(s, k2, h / 2)), k4 = f(add(s, k3, h));
      for (int j = 0; j < 4; ++j) s[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    x = s[0], y = s[1], th = s[2], m = s[3];
  };
  integrate(kL, 1200);  // the column
  th -= M_PI / 2;       // the rigid corner: the beam's reference direction is 90° lower
  integrate(kA, 240);
  if (at) *at = {P, x - kA, y - kL};
  V += P;  // the downward load P: n⁺ = n⁻ − F, F = (0, −P)
  integrate(kL - kA, 960);
  return {x - kL, y - kL, m / kEI};
}

// The reference path by pseudo-arclength continuation; P scaled by 1e-4 in the metric.
std::vector<Point> referencePath(double u2Stop) {
  const Eigen::Vector4d w(1.0, 1e-4, 1e-4, 1e-4);  // metric weights: θ, H, V, P
  auto F = [&](const Eigen::Vector4d& q) { return shoot(q); };
  auto jac = [&](const Eigen::Vector4d& q) {
    Eigen::Matrix<double, 3, 4> J;
    for (int j = 0; j < 4; ++j) {
      Eigen::Vector4d a = q, b = q;
      const double h = 1e-7 * std::max(1.0, std::abs(q[j]));
      a[j] += h;
      b[j] -= h;
      J.col(j) = (F(a) - F(b)) / (2 * h);
    }
    return J;
  };
  Eigen::Vector4d q = Eigen::Vector4d::Zero(), tprev(0, 0, 0, 1);
  std::vector<Point> path{{0, 0, 0}};
  const double ds = 0.004;  // in the weighted metric
  for (int k = 0; k < 100000; ++k) {
    const Eigen::Matrix<double, 3, 4> J = jac(q);
    // Tangent: the null vector of J, oriented along the previous one.
    Eigen::Matrix4d A;
    A.topRows(3) = J;
    A.row(3) = tprev.cwiseProduct(w.cwiseProduct(w)).transpose();
    Eigen::Vector4d t = A.fullPivLu().solve(Eigen::Vector4d(0, 0, 0, 1));
    t /= t.cwiseProduct(w).norm();
    Eigen::Vector4d qn = q + ds * t;
    for (int it = 0; it < 20; ++it) {
      Eigen::Matrix4d B;
      B.topRows(3) = jac(qn);
      B.row(3) = t.cwiseProduct(w.cwiseProduct(w)).transpose();
      Eigen::Vector4d r;
      r.head(3) = F(qn);
      r[3] = (qn - q).cwiseProduct(w.cwiseProduct(w)).dot(t) - ds;
      const Eigen::Vector4d d = B.fullPivLu().solve(-r);
      qn += d;
      if (d.cwiseProduct(w).norm() < 1e-12) break;
    }
    tprev = t;
    q = qn;
    Point p;
    shoot(q, &p);
    path.push_back(p);
    if (p.u2 <= u2Stop) break;
  }
  return path;
}

// Turning points of a sampled path: local extrema of P (limit loads) and of u2 (snap-back
// points), each refined by the parabola through the three samples around it.
struct Turning {
  std::vector<Point> limits, snaps;
};
Turning turningPoints(const std::vector<Point>& p) {
  Turning t;
  auto vertex = [](double a, double b, double c) { return 0.5 * (a - c) / (a - 2 * b + c); };  // offset in samples
  auto at = [](double a, double b, double c, double s) {
    return b + 0.5 * s * (c - a) + 0.5 * s * s * (a - 2 * b + c);
  };
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Point &a = p[i - 1], &b = p[i], &c = p[i + 1];
    if ((b.P - a.P) * (c.P - b.P) < 0) {
      const double s = vertex(a.P, b.P, c.P);
      t.limits.push_back({at(a.P, b.P, c.P, s), at(a.u1, b.u1, c.u1, s), at(a.u2, b.u2, c.u2, s)});
    }
    if ((b.u2 - a.u2) * (c.u2 - b.u2) < 0) {
      const double s = vertex(a.u2, b.u2, c.u2);
      t.snaps.push_back({at(a.P, b.P, c.P, s), at(a.u1, b.u1, c.u1, s), at(a.u2, b.u2, c.u2, s)});
    }
  }
  return t;
}

std::vector<Point> modelPath(int n, double step) {
  const auto c = test::runModel("models/benchmarks/lee_frame.xml",
                                {{"n", std::to_string(n)}, {"step", test::formatNumber(step)}, {"increments", "5000"}});
  const auto P = c.col("lambda"), u1 = c.col("load_point.u1"), u2 = c.col("load_point.u2");
  std::vector<Point> p;
  for (std::size_t i = 0; i < P.size(); ++i) p.push_back({P[i], u1[i], u2[i]});
  return p;
}

// Computed once for the tests of this file (about 7 s).
const std::vector<Point>& reference() {
  static const std::vector<Point> r = referencePath(-90);
  return r;
}

TEST(LeeFrame, LimitLoadsAndSnapBackConvergeToTheShootingReference) {
  const auto& ref = reference();
  const Turning rt = turningPoints(ref);
  ASSERT_EQ(rt.limits.size(), 2u) << "a maximum and a minimum of the load";
  ASSERT_GE(rt.snaps.size(), 1u) << "the vertical displacement turns back";
  std::printf(
      "[table] Lee frame reference: P_max %.3f at u1 %.3f u2 %.3f; P_min %.3f at u1 %.3f u2 %.3f; "
      "snap-back at P %.3f u1 %.3f u2 %.3f\n",
      rt.limits[0].P, rt.limits[0].u1, rt.limits[0].u2, rt.limits[1].P, rt.limits[1].u1, rt.limits[1].u2, rt.snaps[0].P,
      rt.snaps[0].u1, rt.snaps[0].u2);
  std::vector<std::array<double, 4>> err;  // P_max, P_min, snap-back u2, snap-back P (relative to P_max)
  for (int n : {10, 20, 40}) {
    const Turning t = turningPoints(modelPath(n, 20));  // small steps: the turning points are sampled finely
    ASSERT_EQ(t.limits.size(), 2u) << "n " << n;
    ASSERT_GE(t.snaps.size(), 1u) << "n " << n;
    err.push_back({std::abs(t.limits[0].P / rt.limits[0].P - 1), std::abs(t.limits[1].P / rt.limits[1].P - 1),
                   std::abs(t.snaps[0].u2 / rt.snaps[0].u2 - 1),
                   std::abs(t.snaps[0].P - rt.snaps[0].P) / rt.limits[0].P});
    std::printf("[table] Lee frame n=%d per member: P_max %.3f (%.1e), P_min %.3f (%.1e), snap-back u2 %.3f (%.1e)\n",
                n, t.limits[0].P, err.back()[0], t.limits[1].P, err.back()[1], t.snaps[0].u2, err.back()[2]);
  }
  for (int q = 0; q < 3; ++q) {
    const double order = std::log2(err[1][q] / err[2][q]);
    EXPECT_GT(order, 1.7) << "quantity " << q;
    EXPECT_LT(order, 2.3) << "quantity " << q;
  }
  EXPECT_LT(err[2][0], 2e-3);
}

TEST(LeeFrame, WholePathFollowsTheReference) {
  const auto& ref = reference();
  const auto fe = modelPath(40, 200);
  // For every FE point, the distance to the reference polyline in (u1, u2, P/P_scale).
  const double scale = 18600.0 / 100.0;  // load per unit of displacement in the metric
  double worst = 0;
  for (const Point& p : fe) {
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < ref.size(); ++i) {
      const Eigen::Vector3d a(ref[i].u1, ref[i].u2, ref[i].P / scale),
          b(ref[i + 1].u1, ref[i + 1].u2, ref[i + 1].P / scale);
      const Eigen::Vector3d x(p.u1, p.u2, p.P / scale);
      const double s = std::clamp((x - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
      best = std::min(best, (x - a - s * (b - a)).norm());
    }
    worst = std::max(worst, best);
  }
  std::printf("[table] Lee frame n=40: %zu path points, max distance to the reference path %.3e (of 100)\n", fe.size(),
              worst);
  EXPECT_GT(fe.size(), 30u);
  EXPECT_LT(worst, 0.5);  // 0.5 % of the displacement range; the n = 40 limit-load error is 1e-3 of 18600
}

}  // namespace
}  // namespace slidebeam
