// Dense matrices as the CSC matrices the linear solvers take (tests only).
#pragma once
#include <Eigen/Dense>

#include "core/sparse_assembler.h"

namespace slidebeam::test {

/// The non-zeros of A, and its whole diagonal (kept in the pattern, as the assembler does).
CscMatrix toCsc(const Eigen::MatrixXd& A);

}  // namespace slidebeam::test
