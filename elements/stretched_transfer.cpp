#include "elements/stretched_transfer.h"

#include <algorithm>

#include "core/errors.h"

namespace slidebeam {

void transferStretched(const StretchedNodes& from, StretchedNodes& to) {
  const int m = static_cast<int>(from.X.size());
  require(m >= 2 && from.Xdot.size() == from.X.size() && from.u.size() == from.X.size() &&
              from.udot.size() == from.X.size() && to.Xdot.size() == to.X.size(),
          "transferStretched: inconsistent sizes");
  to.u.resize(to.X.size());
  to.udot.resize(to.X.size());
  for (std::size_t j = 0; j < to.X.size(); ++j) {
    const double X = std::clamp(to.X[j], from.X.front(), from.X.back());
    // Old element [a, a + 1] holding X; an X on an old node takes that node exactly.
    const int b = static_cast<int>(std::lower_bound(from.X.begin(), from.X.end(), X) - from.X.begin());
    if (b < m && from.X[b] == X) {
      to.u[j] = from.u[b];
      for (int c = 0; c < 3; ++c) {
        // U_X at a node: the mean of the one-sided slopes (the correction vanishes where
        // Ẋ is unchanged, at every domain boundary).
        double slope = 0;
        int sides = 0;
        for (int e : {b - 1, b})
          if (e >= 0 && e + 1 < m) {
            slope += (from.u[e + 1][c] - from.u[e][c]) / (from.X[e + 1] - from.X[e]);
            ++sides;
          }
        to.udot[j][c] = from.udot[b][c] + slope / sides * (to.Xdot[j] - from.Xdot[b]);
      }
      continue;
    }
    const int a = std::max(0, b - 1);
    const double len = from.X[a + 1] - from.X[a], w = (X - from.X[a]) / len;
    const double Xdot = (1 - w) * from.Xdot[a] + w * from.Xdot[a + 1];
    for (int c = 0; c < 3; ++c) {
      const double slope = (from.u[a + 1][c] - from.u[a][c]) / len;
      to.u[j][c] = (1 - w) * from.u[a][c] + w * from.u[a + 1][c];
      to.udot[j][c] = (1 - w) * from.udot[a][c] + w * from.udot[a + 1][c] + slope * (to.Xdot[j] - Xdot);
    }
  }
}

}  // namespace slidebeam
