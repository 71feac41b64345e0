// Where a beam's element coordinates lie in the global vectors, for the gathers and
// scatters of its residual loop (docs/theory.md §T-7.4). Entries 0…5 of an element's
// index array are its two nodes' (u1, u2, θ); entries 6… (the sliding beam's domain
// boundaries) are shared by the elements of a domain. Along a node chain the node entries
// are consecutive (ix[c] = ix[0] + c, and the next element starts three further on), so an
// element reads and writes six consecutive entries and four elements in a row fifteen,
// with no index loads. Elements that break the chain (a node with a prescribed
// coordinate, whose index lies among the driven ones; a closed ring's last element) use
// their indices. Gathers read the same values either way. A chained group's scatter sums
// the two elements' shares at each inner node (and the four at a shared boundary) before
// adding them once: no addition then waits for the store of the one before it, and the
// result differs from the element-by-element order only in rounding.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/simd_pack.h"

namespace slidebeam {

template <int N>
class ChainLayout {
  static_assert(N >= 6, "two nodes of three coordinates first");

 public:
  using Indices = std::array<int, N>;

  /// Classifies the elements of idx (kept by the caller; build again after it changes).
  void build(const std::vector<Indices>& idx) {
    const int n = static_cast<int>(idx.size());
    element_.assign(n, 0);
    for (int e = 0; e < n; ++e) {
      bool ok = true;
      for (int c = 1; c < 6; ++c) ok = ok && idx[e][c] == idx[e][0] + c;
      element_[e] = ok;
    }
    group_.assign(n / 4, 0);
    for (int g = 0; g < n / 4; ++g) {
      const Indices& first = idx[4 * g];
      bool ok = true;
      for (int i = 0; i < 4; ++i) {
        const Indices& ix = idx[4 * g + i];
        ok = ok && element_[4 * g + i] && ix[0] == first[0] + 3 * i;
        for (int j = 6; j < N; ++j) ok = ok && ix[j] == first[j];
      }
      group_[g] = ok;
    }
  }
  /// Whether elements e0 … e0 + 3 (e0 a multiple of 4) form a chain.
  bool chainedGroup(int e0) const { return group_[e0 / 4] != 0; }
  /// out[j] lane i = v[ix_{e0+i}[j]] for a chained group whose first element has indices first.
  static void gatherGroup(const double* v, const Indices& first, Pack4* out) {
    const double* p = v + first[0];
    for (int j = 0; j < 6; ++j) out[j] = Pack4(p[j], p[3 + j], p[6 + j], p[9 + j]);
    for (int j = 6; j < N; ++j) out[j] = Pack4(v[first[j]]);
  }
  /// out[j] lane i = v[idx[e0 + i][j]] for any group.
  static void gatherAny(const double* v, const Indices* idx, Pack4* out) {
    const int* ix[4] = {idx[0].data(), idx[1].data(), idx[2].data(), idx[3].data()};
    for (int j = 0; j < N; ++j) out[j] = Pack4::gather(v, ix, j);
  }
  /// Four elements' values of v from their first element's index array (idx = &idx[e0]).
  void gather(int e0, const double* v, const Indices* idx, Pack4* out) const {
    if (chainedGroup(e0))
      gatherGroup(v, idx[0], out);
    else
      gatherAny(v, idx, out);
  }
  /// r[ix[j]] += re[j], or |re[j]| with `magnitudes` (a residual's scale), for element e
  /// with indices ix.
  void scatter(int e, const Indices& ix, const double* re, double* r, bool magnitudes) const {
    if (magnitudes)
      scatter(e, ix, re, r, [](double v) { return std::abs(v); });
    else
      scatter(e, ix, re, r, [](double v) { return v; });
  }
  /// The same for elements e0 … e0 + 3 (e0 a multiple of 4; idx = &idx[e0]), whose N
  /// values each lie one after the other in re, `width` apart.
  void scatterGroup(int e0, const Indices* idx, const double* re, int width, double* r, bool magnitudes) const {
    if (magnitudes)
      scatterGroup(e0, idx, re, width, r, [](double v) { return std::abs(v); });
    else
      scatterGroup(e0, idx, re, width, r, [](double v) { return v; });
  }

 private:
  template <class F>
  void scatterGroup(int e0, const Indices* idx, const double* re, int width, double* r, F&& f) const {
    if (!chainedGroup(e0)) {
      for (int i = 0; i < 4; ++i) scatter(e0 + i, idx[i], re + i * width, r, f);
      return;
    }
    const double *a = re, *b = re + width, *c = re + 2 * width, *d = re + 3 * width;
    double* p = r + idx[0][0];  // the group's five nodes, fifteen consecutive entries
    for (int j = 0; j < 3; ++j) {
      p[j] += f(a[j]);
      p[3 + j] += f(a[3 + j]) + f(b[j]);
      p[6 + j] += f(b[3 + j]) + f(c[j]);
      p[9 + j] += f(c[3 + j]) + f(d[j]);
      p[12 + j] += f(d[3 + j]);
    }
    for (int j = 6; j < N; ++j) r[idx[0][j]] += (f(a[j]) + f(b[j])) + (f(c[j]) + f(d[j]));
  }
  template <class F>
  void scatter(int e, const Indices& ix, const double* re, double* r, F&& f) const {
    if (element_[e]) {
      double* p = r + ix[0];
      for (int j = 0; j < 6; ++j) p[j] += f(re[j]);
      for (int j = 6; j < N; ++j) r[ix[j]] += f(re[j]);
    } else {
      for (int j = 0; j < N; ++j) r[ix[j]] += f(re[j]);
    }
  }

  std::vector<char> element_, group_;
};

}  // namespace slidebeam
