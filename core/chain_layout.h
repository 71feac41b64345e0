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
#include <cstdint>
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
  /// The same for elements e0 … e0 + 3 (e0 a multiple of 4; idx = &idx[e0]), whose
  /// values lie lane-major in re: re[4j + i] = value j of element e0 + i (Pack4::toLanes).
  void scatterGroup(int e0, const Indices* idx, const double* re, double* r, bool magnitudes) const {
    if (magnitudes)
      scatterGroup(e0, idx, re, r, [](Pack4::V v) { return v < 0 ? -v : v; });
    else
      scatterGroup(e0, idx, re, r, [](Pack4::V v) { return v; });
  }

 private:
  template <class F>
  void scatterGroup(int e0, const Indices* idx, const double* re, double* r, F&& f) const {
    Pack4::V v[N];
    for (int j = 0; j < N; ++j) v[j] = f(Pack4::fromLanes(re + 4 * j).v);
    if (!chainedGroup(e0)) {
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < N; ++j) r[idx[i][j]] += v[j][i];
      return;
    }
    // Node k of the group (k = 0 … 4) receives element k's a-end (lanes of v[c]) and element
    // k − 1's b-end (lanes of v[3 + c] moved up by one): S_c lane k, node 4 from v[3 + c]
    // lane 3 alone. The 12 sums of nodes 0 … 3 interleaved (u1, u2, θ per node) are the 12
    // consecutive entries from the group's first index, added as three vectors.
    using V = Pack4::V;
    using I = std::int64_t __attribute__((vector_size(32)));
    const V zero = {0.0, 0.0, 0.0, 0.0};
    V S[3];
    for (int c = 0; c < 3; ++c) S[c] = v[c] + __builtin_shuffle(v[3 + c], zero, I{4, 0, 1, 2});
    const V t01 = __builtin_shuffle(S[0], S[1], I{0, 4, 1, 5});  // S0_0 S1_0 S0_1 S1_1
    const V t23 = __builtin_shuffle(S[0], S[1], I{2, 6, 3, 7});  // S0_2 S1_2 S0_3 S1_3
    const V u = __builtin_shuffle(t01, S[2], I{3, 5, 0, 0});     // S1_1 S2_1 · ·
    const V out[3] = {__builtin_shuffle(t01, S[2], I{0, 1, 4, 2}), __builtin_shuffle(u, t23, I{0, 1, 4, 5}),
                      __builtin_shuffle(S[2], t23, I{2, 6, 7, 3})};
    double* p = r + idx[0][0];  // the group's five nodes, fifteen consecutive entries
    for (int k = 0; k < 3; ++k) {
      V x;
      __builtin_memcpy(&x, p + 4 * k, sizeof x);
      x += out[k];
      __builtin_memcpy(p + 4 * k, &x, sizeof x);
    }
    for (int c = 0; c < 3; ++c) p[12 + c] += v[3 + c][3];
    for (int j = 6; j < N; ++j) r[idx[0][j]] += (v[j][0] + v[j][1]) + (v[j][2] + v[j][3]);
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
