// Exact local tangents by forward-mode automatic differentiation (Eigen AutoDiff).
//
// One pass yields the whole iteration-matrix block J = k ∂r/∂q + d ∂r/∂q̇ + m ∂r/∂q̈:
// the seed of local unknown j is k·e_j on q_j, d·e_j on q̇_j and m·e_j on q̈_j, so the
// derivative of r along that seed is column j of J (docs/theory.md §T-8.4).
#pragma once
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "core/eval.h"

namespace slidebeam {

template <int N>
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

/// Seeding and read-out of a forward-mode scalar: x with derivative `scale` along seed
/// j, and derivative j. Overloaded for AD<N> here and for Dual<N> in core/dual.h (the
/// pointer argument only selects the overload).
template <int N>
AD<N> seeded(const AD<N>*, double x, int j, double scale) {
  return AD<N>(x, Eigen::Matrix<double, N, 1>::Unit(j) * scale);
}
template <int N>
double derivative(const AD<N>& x, int j) {
  return x.derivatives()(j);
}

/// Computes the column-major N×N block `J` of kernel `f`, which must be callable as
/// f(const S* q, const S* qd, const S* qdd, S* r) for S = double and S = Scalar: AD<N>
/// (Eigen's AutoDiff, any kernel) or Dual<N> (core/dual.h: arithmetic and sinCos only,
/// 3.3× faster).
template <int N, class Scalar = AD<N>, class F>
void localJacobian(const double* q, const double* qd, const double* qdd, const JacobianCoefficients& c, F&& f,
                   double* J) {
  using S = Scalar;
  const S* tag = nullptr;
  S aq[N], aqd[N], aqdd[N], ar[N];
  for (int j = 0; j < N; ++j) {
    aq[j] = seeded(tag, q[j], j, c.k);
    aqd[j] = seeded(tag, qd[j], j, c.d);
    aqdd[j] = seeded(tag, qdd[j], j, c.m);
    ar[j] = seeded(tag, 0.0, j, 0.0);
  }
  f(aq, aqd, aqdd, ar);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) J[i + N * j] = derivative(ar[i], j);
}

/// Value of a scalar that may be an AD type.
inline double valueOf(double x) { return x; }
template <class D>
double valueOf(const Eigen::AutoDiffScalar<D>& x) {
  return x.value();
}

}  // namespace slidebeam
