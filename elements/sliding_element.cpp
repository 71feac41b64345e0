#include "elements/sliding_element.h"

#include <cmath>

namespace slidebeam {

SlidingElementConstants SlidingElementConstants::make(double xa, double xb, double xi_i, double xi_i1) {
  SlidingElementConstants E{};
  E.h = xb - xa;
  E.l0 = xi_i1 - xi_i;
  E.inv_h = 1.0 / E.h;
  E.inv_l0 = 1.0 / E.l0;
  E.pv[0] = E.pv[1] = E.pw[0] = E.pw[1] = 0;
  // 2-point Gauss is exact: every integrand is at most quadratic in ξ.
  const double g = 0.5 / std::sqrt(3.0);
  for (double gp : {0.5 - g, 0.5 + g}) {
    const double xi = xa + gp * E.h, wt = 0.5 * E.h;
    const double n[2] = {1.0 - gp, gp};
    const double ci = xi_i - xi, ci1 = xi_i1 - xi;
    for (int j = 0; j < 2; ++j) {
      E.pv[j] += wt * n[j] * ci;
      E.pw[j] += wt * n[j] * ci1;
    }
    E.cr += wt * ci * ci;
    E.cs += wt * ci * ci1;
    E.ct += wt * ci1 * ci1;
  }
  return E;
}

SlidingConstantsOf<Pack4> packConstants(const SlidingElementConstants* first) {
  SlidingConstantsOf<Pack4> p;
  for (int i = 0; i < 4; ++i) {
    const SlidingElementConstants& E = first[i];
    p.h[i] = E.h;
    p.l0[i] = E.l0;
    p.inv_h[i] = E.inv_h;
    p.inv_l0[i] = E.inv_l0;
    for (int j = 0; j < 2; ++j) {
      p.pv[j][i] = E.pv[j];
      p.pw[j][i] = E.pw[j];
    }
    p.cr[i] = E.cr;
    p.cs[i] = E.cs;
    p.ct[i] = E.ct;
  }
  return p;
}

}  // namespace slidebeam
