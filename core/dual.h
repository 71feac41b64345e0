// Dual<N>: a forward-mode AD scalar whose N derivatives are one GCC vector (one or two
// SIMD registers), for the element tangents of the beams (docs/theory.md §T-8.4).
//
// Eigen's AutoDiffScalar builds an expression per operation and costs 3.3× as much on
// the sliding element's 8 × 8 tangent (484 against 148 ns per element, measured side by
// side). Dual<N> supports what the beam kernels use: + − × / with doubles and duals, the
// compound assignments, and sinCos (T-64). The derivative rules are the textbook ones
// (d(ab) = a db + b da, d(a/b) = (da − (a/b) db)/b); tests/unit/test_dual.cpp checks the
// tangents against Eigen's AD to round-off.
#pragma once
#include "core/sin_cos.h"

namespace slidebeam {

namespace detail {
// W doubles (and W 64-bit lane indices) as GCC vectors; W a power of two.
template <int W>
struct DualLanes {
  typedef double type __attribute__((vector_size(8 * W)));
  typedef long long index __attribute__((vector_size(8 * W)));
};
}  // namespace detail

template <int N>
struct Dual {
  static_assert(N >= 1 && N <= 16, "Dual<N>: 1 ≤ N ≤ 16");
  /// Lanes of the derivative vector: N rounded up to a power of two (the padding stays 0).
  static constexpr int kLanes = N <= 2 ? 2 : N <= 4 ? 4 : N <= 8 ? 8 : 16;
  using Derivatives = typename detail::DualLanes<kLanes>::type;
  using Index = typename detail::DualLanes<kLanes>::index;
  double v;       ///< value
  Derivatives d;  ///< derivatives ∂v/∂(seed j), j < N

  Dual() : v(0.0), d{} {}
  Dual(double x) : v(x), d{} {}  // NOLINT: implicit, a constant has zero derivatives
  Dual(double x, Derivatives g) : v(x), d(g) {}
  /// x with derivative `scale` along seed j. Built with a lane comparison in registers:
  /// writing lane j through memory and loading the vector stalls on store forwarding.
  static Dual seed(double x, int j, double scale) {
    Index lane;
    for (int i = 0; i < kLanes; ++i) lane[i] = i;
    const Derivatives zero{}, s = zero + scale;
    return Dual(x, lane == j ? s : zero);
  }
  double value() const { return v; }

  Dual& operator+=(const Dual& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    d = d * o.v + o.d * v;
    v *= o.v;
    return *this;
  }
};

template <int N>
inline Dual<N> operator+(const Dual<N>& a, const Dual<N>& b) {
  return {a.v + b.v, a.d + b.d};
}
template <int N>
inline Dual<N> operator+(const Dual<N>& a, double b) {
  return {a.v + b, a.d};
}
template <int N>
inline Dual<N> operator+(double a, const Dual<N>& b) {
  return {a + b.v, b.d};
}
template <int N>
inline Dual<N> operator-(const Dual<N>& a, const Dual<N>& b) {
  return {a.v - b.v, a.d - b.d};
}
template <int N>
inline Dual<N> operator-(const Dual<N>& a, double b) {
  return {a.v - b, a.d};
}
template <int N>
inline Dual<N> operator-(double a, const Dual<N>& b) {
  return {a - b.v, -b.d};
}
template <int N>
inline Dual<N> operator-(const Dual<N>& a) {
  return {-a.v, -a.d};
}
template <int N>
inline Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  return {a.v * b.v, a.d * b.v + b.d * a.v};
}
template <int N>
inline Dual<N> operator*(const Dual<N>& a, double b) {
  return {a.v * b, a.d * b};
}
template <int N>
inline Dual<N> operator*(double a, const Dual<N>& b) {
  return {a * b.v, a * b.d};
}
template <int N>
inline Dual<N> operator/(const Dual<N>& a, const Dual<N>& b) {
  const double q = a.v / b.v;
  return {q, (a.d - b.d * q) / b.v};
}
template <int N>
inline Dual<N> operator/(const Dual<N>& a, double b) {
  return {a.v / b, a.d / b};
}
template <int N>
inline Dual<N> operator/(double a, const Dual<N>& b) {
  const double q = a / b.v;
  return {q, b.d * (-q / b.v)};
}

/// The seeding and read-out of localJacobian (core/autodiff.h), as for AD<N>.
template <int N>
inline Dual<N> seeded(const Dual<N>*, double x, int j, double scale) {
  return Dual<N>::seed(x, j, scale);
}
template <int N>
inline double derivative(const Dual<N>& x, int j) {
  return x.d[j];
}

/// (T-64) with d sin = cos dx, d cos = −sin dx.
template <int N>
inline void sinCos(const Dual<N>& x, Dual<N>& s, Dual<N>& c) {
  double sv, cv;
  sinCos(x.v, sv, cv);
  s = Dual<N>(sv, x.d * cv);
  c = Dual<N>(cv, x.d * -sv);
}

}  // namespace slidebeam
