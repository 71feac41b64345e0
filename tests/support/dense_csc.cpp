#include "tests/support/dense_csc.h"

namespace slidebeam::test {

CscMatrix toCsc(const Eigen::MatrixXd& A) {
  CscMatrix c;
  c.n = static_cast<int>(A.rows());
  c.colPtr.push_back(0);
  for (int j = 0; j < c.n; ++j) {
    for (int i = 0; i < c.n; ++i)
      if (A(i, j) != 0 || i == j) {
        c.rowIdx.push_back(i);
        c.values.push_back(A(i, j));
      }
    c.colPtr.push_back(static_cast<int>(c.rowIdx.size()));
  }
  return c;
}

}  // namespace slidebeam::test
