// Four doubles processed together (docs/theory.md §T-7.4): the scalar type with which the
// element kernels, templated on their scalar, evaluate four elements at once. Lane i
// holds element e0 + i; every operation is lane-wise, so each lane computes exactly what
// the double kernel computes for its element (the same operations in the same order;
// results differ only where the compiler contracts a multiply-add differently).
//
// GCC's vector extension: with AVX2 one instruction per operation, without it two SSE2
// instructions (correct on every x86-64).
#pragma once
#include <cmath>
#include <cstdint>

#include "core/sin_cos.h"

namespace slidebeam {

struct Pack4 {
  using V = double __attribute__((vector_size(32)));
  V v;

  Pack4() : v{0.0, 0.0, 0.0, 0.0} {}
  Pack4(double x) : v{x, x, x, x} {}  // NOLINT: implicit, as a double promotes in mixed arithmetic
  explicit Pack4(V x) : v(x) {}
  /// Lanes from four values: built in registers (setting lanes one by one in memory and
  /// then loading the vector stalls on store forwarding).
  Pack4(double a, double b, double c, double d) : v{a, b, c, d} {}
  /// Lane i = p[idx[i][j]]: entry j of four elements' index arrays.
  template <class Index>
  static Pack4 gather(const double* p, const Index* const idx[4], int j) {
    return Pack4(p[idx[0][j]], p[idx[1][j]], p[idx[2][j]], p[idx[3][j]]);
  }
  /// v[0 … n) to out[4j + i] = lane i of v[j] (lane-major: each Pack4 as it is).
  static void toLanes(const Pack4* v, int n, double* out) {
    for (int j = 0; j < n; ++j) __builtin_memcpy(out + 4 * j, &v[j].v, sizeof(V));
  }
  /// The Pack4 whose lanes are p[0 … 4): entry j of a lane-major array is fromLanes(out + 4j).
  static Pack4 fromLanes(const double* p) {
    Pack4 x;
    __builtin_memcpy(&x.v, p, sizeof(V));
    return x;
  }
  double operator[](int i) const { return v[i]; }
  double& operator[](int i) { return v[i]; }

  Pack4& operator+=(const Pack4& o) {
    v += o.v;
    return *this;
  }
  Pack4& operator-=(const Pack4& o) {
    v -= o.v;
    return *this;
  }
  Pack4& operator*=(const Pack4& o) {
    v *= o.v;
    return *this;
  }
};

inline Pack4 operator+(const Pack4& a, const Pack4& b) { return Pack4(a.v + b.v); }
inline Pack4 operator-(const Pack4& a, const Pack4& b) { return Pack4(a.v - b.v); }
inline Pack4 operator*(const Pack4& a, const Pack4& b) { return Pack4(a.v * b.v); }
inline Pack4 operator/(const Pack4& a, const Pack4& b) { return Pack4(a.v / b.v); }
inline Pack4 operator-(const Pack4& a) { return Pack4(-a.v); }

/// Lane-wise (T-64). When a lane lies outside the reduction range (or is not finite),
/// all four go through the scalar sinCos, which then calls the C library for that lane.
inline void sinCos(const Pack4& x, Pack4& s, Pack4& c) {
  using I = std::int64_t __attribute__((vector_size(32)));
  const Pack4::V ax = x.v < 0 ? -x.v : x.v;  // comparison masks: all ones where true
  const I inRange = ax <= kSinCosRange;
  if (!(inRange[0] && inRange[1] && inRange[2] && inRange[3])) {
    for (int i = 0; i < 4; ++i) sinCos(x.v[i], s.v[i], c.v[i]);
    return;
  }
  Pack4::V q, sr, cr;
  detail::sinCosReduced(x.v, q, sr, cr);
  const I n = __builtin_convertvector(q, I) & 3;
  const I odd = (n & 1) != 0, negS = (n & 2) != 0, negC = ((n + 1) & 2) != 0;
  const Pack4::V a = odd ? cr : sr, b = odd ? sr : cr;
  s.v = negS ? -a : a;
  c.v = negC ? -b : b;
}

}  // namespace slidebeam
