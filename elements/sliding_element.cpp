#include "elements/sliding_element.h"

#include <cmath>

namespace slidebeam {

SlidingElementConstants SlidingElementConstants::make(double xa, double xb, double xi_i, double xi_i1) {
  SlidingElementConstants E{};
  E.h = xb - xa;
  E.l0 = xi_i1 - xi_i;
  const double h = E.h, dn[2] = {-1.0 / h, 1.0 / h};
  for (double* A : {E.m, E.v, E.w, E.r, E.s, E.t})
    for (int k = 0; k < 4; ++k) A[k] = 0;
  // 2-point Gauss is exact: every integrand is at most quadratic in ξ.
  const double g = 0.5 / std::sqrt(3.0);
  for (double gp : {0.5 - g, 0.5 + g}) {
    const double xi = xa + gp * h, wt = 0.5 * h;
    const double n[2] = {1.0 - gp, gp};
    const double ci = xi_i - xi, ci1 = xi_i1 - xi;
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) {
        E.m[2 * j + k] += wt * n[j] * n[k];
        E.v[2 * j + k] += wt * n[j] * dn[k] * ci;
        E.w[2 * j + k] += wt * n[j] * dn[k] * ci1;
        E.r[2 * j + k] += wt * dn[j] * dn[k] * ci * ci;
        E.s[2 * j + k] += wt * dn[j] * dn[k] * ci * ci1;
        E.t[2 * j + k] += wt * dn[j] * dn[k] * ci1 * ci1;
      }
  }
  return E;
}

}  // namespace slidebeam
