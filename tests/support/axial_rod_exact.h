// Exact solution of the fixed–free rod (docs/theory.md §T-11.1) under a uniform load f and a
// tip force F applied suddenly at t = 0: u = u_s(X) − Σ a_n sin(k_n X) cos(c k_n t),
// k_n = (2n−1)π/(2L), c² = EA/ρA. The tip-force part sums in closed form to a pair of
// triangle waves (d'Alembert); the load part converges like n⁻³ and is summed.
#pragma once

namespace slidebeam::test {

struct AxialRod {
  double L = 2, EA = 100, rhoA = 2, f = 10, F = -5;
  int modes = 1500;  // the load part decays like n⁻³: the tail is below 1e-8 m
  /// u(X, t) [m] at material point X.
  double u(double X, double t) const;
  /// ũ1 of the material point currently at axial position x: solves X + u(X,t) = x.
  double uAtPosition(double x, double t) const;
  /// Energy input F u(L) + ∫ f u dX is not needed: tests use the model's own balance.
};

}  // namespace slidebeam::test
