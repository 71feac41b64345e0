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

/// Calls compute(e, out) for e in [0, n) (possibly concurrently; out has `width` ≤ 64
/// doubles) and then scatter(e, out) in order, chunk by chunk.
template <class Compute, class Scatter>
void forEachElement(int n, int width, std::vector<double>& buffer, Compute&& compute, Scatter&& scatter) {
  if (n < kParallelMinElements) {  // serial: no parallel region, no buffer pass
    double local[64];
    for (int e = 0; e < n; ++e) {
      compute(e, local);
      scatter(e, local);
    }
    return;
  }
  constexpr int chunk = 4096;
  buffer.resize(static_cast<std::size_t>(std::min(n, chunk)) * width);
  for (int e0 = 0; e0 < n; e0 += chunk) {
    const int m = std::min(chunk, n - e0);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < m; ++i) compute(e0 + i, &buffer[static_cast<std::size_t>(i) * width]);
    for (int i = 0; i < m; ++i) scatter(e0 + i, &buffer[static_cast<std::size_t>(i) * width]);
  }
}

}  // namespace slidebeam
