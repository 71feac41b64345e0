// sin and cos of one angle together, inline (docs/theory.md §T-7.4, (T-64)).
//
// Every beam element evaluates the sine and cosine of its section angle once per
// residual; through the C library that call was 15 % of a 600-element cantilever's run
// and 7 % of the spaghetti's. This is the classic Cody–Waite reduction to r ∈ [−π/4, π/4]
// with the minimax polynomials of Cephes (Moshier), inlined so that the compiler
// schedules it with the element's other arithmetic (≈ 4 ns against the library's 10).
// Accuracy, checked by tests/unit/test_sin_cos.cpp against the C library: within 2 ulp
// for |x| ≤ kSinCosRange, and within 10⁻³⁰ |q| absolute of a value that nearly vanishes
// at x ≈ q π/2 (where the library reduces with π to hundreds of bits). Beyond the range,
// and for ±∞ and NaN, it calls the C library.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <unsupported/Eigen/AutoDiff>

namespace slidebeam {

/// |x| [rad] up to which sinCos reduces the argument itself (three-part π/2: the
/// products q·P1 and q·P2 are exact for |q| < 2²⁶).
inline constexpr double kSinCosRange = 1e5;

namespace detail {

/// The reduction and the polynomials of (T-64) for a double or a GCC vector of doubles
/// (lane-wise): x = q π/2 + r, sr = sin r, cr = cos r. Precondition: |x| ≤ kSinCosRange.
template <class V>
inline void sinCosReduced(const V& x, V& q, V& sr, V& cr) {
  // q = nearest integer to x/(π/2): adding and subtracting 1.5·2⁵² rounds to an integer
  // in the current (nearest) rounding mode without a library call.
  constexpr double twoOverPi = 0.63661977236758134308, round = 6755399441055744.0;
  q = (x * twoOverPi + round) - round;
  // π/2 = P1 + P2 + P3 with P1 and P2 of few significant bits (Cephes' π/4 parts, doubled).
  constexpr double P1 = 1.57079625129699707031, P2 = 7.54978941586159635335e-8, P3 = 5.39030285815811905290e-15;
  const V r = ((x - q * P1) - q * P2) - q * P3, z = r * r;
  sr = r + r * z *
               (((((1.58962301576546568060e-10 * z - 2.50507477628578072866e-8) * z + 2.75573136213857245213e-6) * z -
                  1.98412698295895385996e-4) *
                     z +
                 8.33333333332211858878e-3) *
                    z -
                1.66666666666666307295e-1);
  cr = 1.0 - 0.5 * z +
       z * z *
           (((((-1.13585365213876817300e-11 * z + 2.08757008419747316778e-9) * z - 2.75573141792967388112e-7) * z +
              2.48015872888517045348e-5) *
                 z -
             1.38888888888730564116e-3) *
                z +
            4.16666666666665929218e-2);
}

}  // namespace detail

/// s = sin x, c = cos x [x in rad].
inline void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) <= kSinCosRange)) {  // also ±∞ and NaN
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  double q, sr, cr;
  detail::sinCosReduced(x, q, sr, cr);
  // x = q π/2 + r: quadrant n = q mod 4 rotates (sin r, cos r) by n quarter turns.
  const auto n = static_cast<std::int64_t>(q) & 3;
  const double a = (n & 1) ? cr : sr, b = (n & 1) ? sr : cr;
  s = (n & 2) ? -a : a;
  c = ((n + 1) & 2) ? -b : b;
}

/// The same for a forward-mode AD scalar: d sin = cos dx, d cos = −sin dx.
template <class D>
void sinCos(const Eigen::AutoDiffScalar<D>& x, Eigen::AutoDiffScalar<D>& s, Eigen::AutoDiffScalar<D>& c) {
  double sv, cv;
  sinCos(x.value(), sv, cv);
  s = Eigen::AutoDiffScalar<D>(sv, x.derivatives() * cv);
  c = Eigen::AutoDiffScalar<D>(cv, x.derivatives() * -sv);
}

}  // namespace slidebeam
