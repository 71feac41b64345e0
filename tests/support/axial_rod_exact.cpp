#include "tests/support/axial_rod_exact.h"

#include <cmath>

namespace slidebeam::test {
namespace {
// Triangle wave: odd, period 2π, tri(y) = 2y/π on [−π/2, π/2].
double tri(double y) {
  y = std::fmod(y, 2 * M_PI);
  if (y < 0) y += 2 * M_PI;
  if (y <= M_PI / 2) return 2 * y / M_PI;
  if (y <= 3 * M_PI / 2) return 2 - 2 * y / M_PI;
  return 2 * y / M_PI - 4;
}
}  // namespace

double AxialRod::u(double X, double t) const {
  const double c = std::sqrt(EA / rhoA);
  // Tip force: Σ (−1)^{n+1} sin(k_n z)/k_n² = (L²/2) tri(πz/(2L)).
  const double uF = F / EA * (X - 0.5 * L * (tri(M_PI * (X + c * t) / (2 * L)) + tri(M_PI * (X - c * t) / (2 * L))));
  // Uniform load: u_s = f (L X − X²/2)/EA, a_n = 2 f/(EA L k_n³).
  double uf = f / EA * (L * X - 0.5 * X * X);
  for (int n = 1; n <= modes; ++n) {
    const double k = (2 * n - 1) * M_PI / (2 * L);
    uf -= 2 * f / (EA * L * k * k * k) * std::sin(k * X) * std::cos(c * k * t);
  }
  return uF + uf;
}

double AxialRod::uAtPosition(double x, double t) const {
  // Bisection on X + u(X, t) − x, monotone while the strain stays above −1.
  double a = 0, b = L;
  for (int i = 0; i < 45; ++i) {
    const double m = 0.5 * (a + b);
    ((m + u(m, t) - x) > 0 ? b : a) = m;
  }
  const double X = 0.5 * (a + b);
  return u(X, t);
}

}  // namespace slidebeam::test
