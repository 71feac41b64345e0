// Exact local tangents by forward-mode automatic differentiation (Eigen AutoDiff).
//
// One pass yields the whole iteration-matrix block J = k ∂r/∂q + d ∂r/∂q̇ + m ∂r/∂q̈:
// the seed of local unknown j is k·e_j on q_j, d·e_j on q̇_j and m·e_j on q̈_j, so the
// derivative of r along that seed is column j of J (docs/theory.md §T-8.4).
#pragma once
#include <Eigen/Core>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>

#include "core/eval.h"

namespace slidebeam {

template <int N>
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

/// Computes the column-major N×N block `J` of kernel `f`, which must be callable as
/// f(const S* q, const S* qd, const S* qdd, S* r) for S = double and S = Scalar: AD<N>
/// (Eigen's AutoDiff, any kernel) or Dual<N> (core/dual.h: arithmetic and sinCos only,
/// 3.3× faster).
template <int N, class Scalar = AD<N>, class F>
void localJacobian(const double* q, const double* qd, const double* qdd, const JacobianCoefficients& c, F&& f,
                   double* J) {
  using S = Scalar;
  S aq[N], aqd[N], aqdd[N], ar[N];
  for (int j = 0; j < N; ++j) {
    if constexpr (std::is_same_v<S, AD<N>>) {
      aq[j] = S(q[j], Eigen::Matrix<double, N, 1>::Unit(j) * c.k);
      aqd[j] = S(qd[j], Eigen::Matrix<double, N, 1>::Unit(j) * c.d);
      aqdd[j] = S(qdd[j], Eigen::Matrix<double, N, 1>::Unit(j) * c.m);
      ar[j] = S(0.0, Eigen::Matrix<double, N, 1>::Zero());
    } else {
      aq[j] = S::seed(q[j], j, c.k);
      aqd[j] = S::seed(qd[j], j, c.d);
      aqdd[j] = S::seed(qdd[j], j, c.m);
      ar[j] = S(0.0);
    }
  }
  f(aq, aqd, aqdd, ar);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      if constexpr (std::is_same_v<S, AD<N>>)
        J[i + N * j] = ar[i].derivatives()(j);
      else
        J[i + N * j] = ar[i].derivative(j);
    }
}

/// Value of a scalar that may be an AD type.
inline double valueOf(double x) { return x; }
template <class D>
double valueOf(const Eigen::AutoDiffScalar<D>& x) {
  return x.value();
}

}  // namespace slidebeam
