// Sparse iteration-matrix assembly into a pattern computed once.
//
// During binding, each object declares dense square blocks by their unified indices
// (PatternBuilder::addBlock). finalize() builds the compressed-column pattern of the
// leading nUnknowns×nUnknowns matrix and, for every block entry, its position in the
// value array (-1 where a row or column is a driven coordinate). Assembly then writes
// values in place with no search and no allocation (MatrixAssembler::add).
#pragma once
#include <span>
#include <vector>

namespace slidebeam {

/// Handle of a declared block.
struct BlockId {
  int offset = -1;     // first slot in the slot table (cumulative n² of earlier blocks)
  int n = 0;           // block dimension
  bool arrow = false;  // declared Shape::Arrow: only its last row and column are kept
};

/// Compressed sparse column matrix (0-based, sorted row indices per column).
struct CscMatrix {
  int n = 0;
  std::vector<int> colPtr, rowIdx;
  std::vector<double> values;
  /// Returns entry (i, j) or 0; for tests and diagnostics.
  double coeff(int i, int j) const;
};

class SparseAssembler {
 public:
  /// Starts a pattern for a system of `nUnknowns` equations.
  explicit SparseAssembler(int nUnknowns = 0) : n_(nUnknowns) {}
  /// Which entries of a block may be non-zero: all, or only the last row and column
  /// (a linear constraint: gradient row, its transpose, no coordinate–coordinate part).
  enum class Shape { Dense, Arrow };
  /// Declares a block coupling `indices` (unified indices; those >= nUnknowns or < 0 are
  /// ignored). Local matrices passed to add() are always dense n×n; entries outside the
  /// shape are dropped. Must precede finalize().
  BlockId addBlock(std::span<const int> indices, Shape shape = Shape::Dense);
  /// Also reserve the diagonal (so that a structurally empty row is still present).
  void finalize();

  CscMatrix& matrix() { return A_; }
  const CscMatrix& matrix() const { return A_; }
  void setZero();
  /// Adds the column-major n×n `local` matrix of block `b`.
  void add(BlockId b, const double* local) {
    const int* s = &slots_[b.offset];
    double* v = A_.values.data();
    const int nn = b.n * b.n;
    for (int k = 0; k < nn; ++k)
      if (s[k] >= 0) v[s[k]] += local[k];
  }
  /// Adds values[k] at entry local[k] (row + n·column) of block `b`: for a block whose few
  /// nonzeros are known, instead of its whole n×n matrix.
  void addEntries(BlockId b, std::span<const int> local, const double* values) {
    const int* s = &slots_[b.offset];
    double* v = A_.values.data();
    for (std::size_t k = 0; k < local.size(); ++k)
      if (const int slot = s[local[k]]; slot >= 0) v[slot] += values[k];
  }
  int nUnknowns() const { return n_; }

 private:
  bool inShape(std::size_t block, int r, int c) const;
  int n_;
  std::vector<int> blockIdx_;  // flattened index lists of all blocks
  std::vector<int> blockStart_, blockDim_;
  std::vector<Shape> blockShape_;
  int nSlots_ = 0;
  std::vector<int> slots_;
  CscMatrix A_;
  bool finalized_ = false;
};

}  // namespace slidebeam
