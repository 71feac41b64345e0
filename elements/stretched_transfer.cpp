#include "elements/stretched_transfer.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace slidebeam {

namespace {

// Axial and shear strain of old element e: (1 + g0, g1) = R(θ̄)(1 + ε, γ).
std::array<double, 2> elementStrains(const StretchedNodes& o, int e) {
  const double dX = o.X[e + 1] - o.X[e];
  const double g0 = (o.u[e + 1][0] - o.u[e][0]) / dX, g1 = (o.u[e + 1][1] - o.u[e][1]) / dX;
  const double phi = 0.5 * (o.u[e][2] + o.u[e + 1][2]), c = std::cos(phi), s = std::sin(phi);
  return {c * (1 + g0) + s * g1 - 1.0, -s * (1 + g0) + c * g1};
}

}  // namespace

void conserveStrains(const StretchedNodes& from, StretchedNodes& to, int first, int last) {
  if (last - first < 2) return;  // one element: its two ends fix it
  const int m = static_cast<int>(from.X.size());
  // ε̄, γ̄ of each new element: old strains weighted by the overlap of material spans.
  std::vector<std::array<double, 2>> target;
  for (int j = first; j < last; ++j) {
    const double a = to.X[j], b = to.X[j + 1];
    std::array<double, 2> sum{0, 0};
    double w = 0;
    int e = std::max(0, static_cast<int>(std::upper_bound(from.X.begin(), from.X.end(), a) - from.X.begin()) - 1);
    for (; e + 1 < m && from.X[e] < b; ++e) {
      const double overlap = std::min(b, from.X[e + 1]) - std::max(a, from.X[e]);
      if (overlap <= 0) continue;
      const auto st = elementStrains(from, e);
      sum[0] += overlap * st[0];
      sum[1] += overlap * st[1];
      w += overlap;
    }
    target.push_back(w > 0 ? std::array<double, 2>{sum[0] / w, sum[1] / w} : elementStrains(from, std::min(e, m - 2)));
  }
  const double L = to.X[last] - to.X[first];
  const std::array<double, 2> r0{to.X[first] + to.u[first][0], to.u[first][1]};
  const std::array<double, 2> rEnd{to.X[last] + to.u[last][0], to.u[last][1]};
  auto bump = [&](int j) {
    const double s = (to.X[j] - to.X[first]) / L;
    return 6.0 * s * (1.0 - s);
  };
  // Positions from the chords with rotation bump c and uniform strain ec; returns the
  // miss at the last node, and writes the nodes when asked.
  auto build = [&](double c, double ec, bool write) {
    std::array<double, 2> p = r0;
    for (int j = first; j < last; ++j) {
      const double phi = 0.5 * (to.u[j][2] + c * bump(j) + to.u[j + 1][2] + c * bump(j + 1));
      const double dX = to.X[j + 1] - to.X[j], e = 1.0 + target[j - first][0] + ec, g = target[j - first][1];
      p[0] += dX * (std::cos(phi) * e - std::sin(phi) * g);
      p[1] += dX * (std::sin(phi) * e + std::cos(phi) * g);
      if (write && j + 1 < last) {
        to.u[j + 1][0] = p[0] - to.X[j + 1];
        to.u[j + 1][1] = p[1];
      }
    }
    return std::array<double, 2>{p[0] - rEnd[0], p[1] - rEnd[1]};
  };
  // Two unknowns close the two components of the miss (Newton, difference Jacobian).
  double c = 0, ec = 0;
  for (int it = 0; it < 4; ++it) {
    const auto f = build(c, ec, false);
    const double d = 1e-7;
    const auto fc = build(c + d, ec, false), fe = build(c, ec + d, false);
    const double a00 = (fc[0] - f[0]) / d, a10 = (fc[1] - f[1]) / d, a01 = (fe[0] - f[0]) / d, a11 = (fe[1] - f[1]) / d;
    const double det = a00 * a11 - a01 * a10;
    if (det == 0) break;
    c -= (a11 * f[0] - a01 * f[1]) / det;
    ec -= (-a10 * f[0] + a00 * f[1]) / det;
  }
  build(c, ec, true);
  for (int j = first + 1; j < last; ++j) to.u[j][2] += c * bump(j);
}

void transferStretched(const StretchedNodes& from, StretchedNodes& to,
                       const std::vector<std::array<int, 2>>& segments) {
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
  for (const auto& sg : segments) conserveStrains(from, to, sg[0], sg[1]);
}

}  // namespace slidebeam
