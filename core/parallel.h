// Element loops that evaluate in parallel (OpenMP, when built with it) and scatter
// serially: elements share nodes and domain boundaries, so their results are written
// to a per-element buffer by the threads and added to the global vector or matrix by
// one thread. Small meshes stay serial (thread start-up would cost more).
#pragma once
#include <algorithm>
#include <vector>

namespace slidebeam {

/// Elements below which loops run serially.
constexpr int kParallelMinElements = 2000;

/// Calls compute4(e0, out) for e0 = 0, 4, 8, … (elements e0 … e0 + 3 together; out holds
/// their 4·width doubles, width ≤ 64, in the layout that compute4 and scatter4 agree on),
/// compute(e, out) for the remaining n mod 4 (possibly concurrently; width doubles), and
/// then, in element order and chunk by chunk, scatter4(e0, out) for each group of four and
/// scatter(e, out) for the rest.
template <class Compute4, class Compute, class Scatter4, class Scatter>
void forEachElement4(int n, int width, std::vector<double>& buffer, Compute4&& compute4, Compute&& compute,
                     Scatter4&& scatter4, Scatter&& scatter) {
  if (n < kParallelMinElements) {
    double local[4 * 64];
    int e = 0;
    for (; e + 4 <= n; e += 4) {
      compute4(e, local);
      scatter4(e, local);
    }
    for (; e < n; ++e) {
      compute(e, local);
      scatter(e, local);
    }
    return;
  }
  constexpr int chunk = 4096;  // a multiple of 4: groups start at multiples of 4
  buffer.resize(static_cast<std::size_t>(std::min(n, chunk)) * width);
  for (int e0 = 0; e0 < n; e0 += chunk) {
    const int m = std::min(chunk, n - e0), groups = m / 4;
#pragma omp parallel for schedule(static)
    for (int g = 0; g < groups; ++g) compute4(e0 + 4 * g, &buffer[static_cast<std::size_t>(4 * g) * width]);
    for (int i = 4 * groups; i < m; ++i) compute(e0 + i, &buffer[static_cast<std::size_t>(i) * width]);
    for (int g = 0; g < groups; ++g) scatter4(e0 + 4 * g, &buffer[static_cast<std::size_t>(4 * g) * width]);
    for (int i = 4 * groups; i < m; ++i) scatter(e0 + i, &buffer[static_cast<std::size_t>(i) * width]);
  }
}

/// The same with one element per call: compute(e, out) for e in [0, n).
template <class Compute, class Scatter>
void forEachElement(int n, int width, std::vector<double>& buffer, Compute&& compute, Scatter&& scatter) {
  forEachElement4(
      n, width, buffer,
      [&](int e0, double* out) {
        for (int i = 0; i < 4; ++i) compute(e0 + i, out + i * width);
      },
      compute,
      [&](int e0, const double* out) {
        for (int i = 0; i < 4; ++i) scatter(e0 + i, out + i * width);
      },
      scatter);
}

}  // namespace slidebeam
