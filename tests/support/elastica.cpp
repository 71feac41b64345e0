#include "tests/support/elastica.h"

#include <array>
#include <cmath>
#include <stdexcept>

namespace slidebeam::test {
namespace {

using Y = std::array<double, 4>;  // x, y, θ, M

// The section force n = (Fx, Fy) is constant (no distributed load). With N = n·t1,
// Q = n·t2: r' = (1 + N/EA) t1 + (Q/GA) t2, θ' = M/EI, M' = −(r' × n).
Y rhs(const Y& s, double EA, double GA, double EI, double Fx, double Fy) {
  const double c = std::cos(s[2]), sn = std::sin(s[2]);
  const double N = Fx * c + Fy * sn, Q = -Fx * sn + Fy * c;
  const double e = N / EA, g = Q / GA;
  const double rx = (1 + e) * c - g * sn, ry = (1 + e) * sn + g * c;
  return {rx, ry, s[3] / EI, -(rx * Fy - ry * Fx)};
}

Y integrate(double M0, double L, double EA, double GA, double EI, double Fx, double Fy, int n) {
  Y s{0, 0, 0, M0};
  const double h = L / n;
  for (int i = 0; i < n; ++i) {
    auto add = [](const Y& a, const Y& b, double f) {
      return Y{a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2], a[3] + f * b[3]};
    };
    const Y k1 = rhs(s, EA, GA, EI, Fx, Fy), k2 = rhs(add(s, k1, h / 2), EA, GA, EI, Fx, Fy),
            k3 = rhs(add(s, k2, h / 2), EA, GA, EI, Fx, Fy), k4 = rhs(add(s, k3, h), EA, GA, EI, Fx, Fy);
    for (int j = 0; j < 4; ++j) s[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return s;
}

}  // namespace

ElasticaTip shootElastica(double L, double EA, double GA, double EI, double Fx, double Fy, int steps) {
  // Continuation in the load from the linear guess, secant iterations on M(0) for M(L) = 0.
  double M0 = 0;
  const int stages = 20;
  for (int k = 1; k <= stages; ++k) {
    const double fx = Fx * k / stages, fy = Fy * k / stages;
    double a = M0, fa = integrate(a, L, EA, GA, EI, fx, fy, steps / 4)[3];
    double b = M0 + 1e-3 * (1 + std::abs(M0)), fb = integrate(b, L, EA, GA, EI, fx, fy, steps / 4)[3];
    for (int it = 0; it < 60 && std::abs(fb) > 1e-14; ++it) {
      const double c = b - fb * (b - a) / (fb - fa);
      a = b;
      fa = fb;
      b = c;
      fb = integrate(b, L, EA, GA, EI, fx, fy, k == stages ? steps : steps / 4)[3];
    }
    M0 = b;
  }
  const Y tip = integrate(M0, L, EA, GA, EI, Fx, Fy, steps);
  if (std::abs(tip[3]) > 1e-10) throw std::runtime_error("elastica shooting did not converge");
  return {tip[0] - L, tip[1], tip[2]};
}

}  // namespace slidebeam::test
