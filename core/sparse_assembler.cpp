#include "core/sparse_assembler.h"

#include <algorithm>

#include "core/errors.h"

namespace slidebeam {

double CscMatrix::coeff(int i, int j) const {
  auto b = rowIdx.begin() + colPtr[j], e = rowIdx.begin() + colPtr[j + 1];
  auto it = std::lower_bound(b, e, i);
  return (it != e && *it == i) ? values[it - rowIdx.begin()] : 0.0;
}

BlockId SparseAssembler::addBlock(std::span<const int> indices, Shape shape) {
  require(!finalized_, "SparseAssembler::addBlock after finalize()");
  const int n = static_cast<int>(indices.size());
  blockStart_.push_back(static_cast<int>(blockIdx_.size()));
  blockDim_.push_back(n);
  blockShape_.push_back(shape);
  blockIdx_.insert(blockIdx_.end(), indices.begin(), indices.end());
  BlockId b{nSlots_, n, shape == Shape::Arrow};
  nSlots_ += n * n;
  return b;
}

bool SparseAssembler::inShape(std::size_t k, int r, int c) const {
  if (blockShape_[k] == Shape::Dense) return true;
  const int last = blockDim_[k] - 1;
  return r == last || c == last;
}

void SparseAssembler::finalize() {
  require(!finalized_, "SparseAssembler::finalize called twice");
  // Collect the column lists, then sort and deduplicate each.
  std::vector<std::vector<int>> cols(n_);
  for (int j = 0; j < n_; ++j) cols[j].push_back(j);
  for (std::size_t k = 0; k < blockDim_.size(); ++k) {
    const int* idx = &blockIdx_[blockStart_[k]];
    const int nb = blockDim_[k];
    for (int c = 0; c < nb; ++c) {
      if (idx[c] < 0 || idx[c] >= n_) continue;
      for (int r = 0; r < nb; ++r)
        if (idx[r] >= 0 && idx[r] < n_ && inShape(k, r, c)) cols[idx[c]].push_back(idx[r]);
    }
  }
  A_.n = n_;
  A_.colPtr.assign(n_ + 1, 0);
  A_.rowIdx.clear();
  for (int j = 0; j < n_; ++j) {
    auto& c = cols[j];
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    A_.rowIdx.insert(A_.rowIdx.end(), c.begin(), c.end());
    A_.colPtr[j + 1] = static_cast<int>(A_.rowIdx.size());
  }
  A_.values.assign(A_.rowIdx.size(), 0.0);
  // Slot table: for block entry (r, c) in column-major order, its value position.
  slots_.clear();
  slots_.reserve(nSlots_);
  for (std::size_t k = 0; k < blockDim_.size(); ++k) {
    const int* idx = &blockIdx_[blockStart_[k]];
    const int nb = blockDim_[k];
    for (int c = 0; c < nb; ++c)
      for (int r = 0; r < nb; ++r) {
        const int i = idx[r], j = idx[c];
        if (i < 0 || j < 0 || i >= n_ || j >= n_ || !inShape(k, r, c)) {
          slots_.push_back(-1);
          continue;
        }
        auto beg = A_.rowIdx.begin() + A_.colPtr[j], end = A_.rowIdx.begin() + A_.colPtr[j + 1];
        slots_.push_back(static_cast<int>(std::lower_bound(beg, end, i) - A_.rowIdx.begin()));
      }
  }
  finalized_ = true;
}

void SparseAssembler::setZero() { std::fill(A_.values.begin(), A_.values.end(), 0.0); }

}  // namespace slidebeam
