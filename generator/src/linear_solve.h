// kanegen generator: dense linear solves in GiNaC's arbitrary-precision numbers (Gaussian
// elimination with partial pivoting), for the numeric stages at the working precision.
#pragma once

#include <stdexcept>
#include <vector>

#include <ginac/ginac.h>

namespace kanegen::gen {

using NumMatrix = std::vector<std::vector<GiNaC::numeric>>;  // rows

// X with A X = B (A n x n, B n x k); throws std::runtime_error when A is singular
inline NumMatrix solve_linear(NumMatrix A, NumMatrix B) {
  const size_t n = A.size(), k = n ? B[0].size() : 0;
  for (size_t col = 0; col < n; ++col) {
    size_t piv = col;
    for (size_t r = col + 1; r < n; ++r)
      if (GiNaC::abs(A[r][col]) > GiNaC::abs(A[piv][col])) piv = r;
    if (A[piv][col].is_zero()) throw std::runtime_error("singular matrix");
    std::swap(A[piv], A[col]);
    std::swap(B[piv], B[col]);
    for (size_t r = col + 1; r < n; ++r) {
      if (A[r][col].is_zero()) continue;
      GiNaC::numeric f = A[r][col] / A[col][col];
      for (size_t c = col; c < n; ++c) A[r][c] -= f * A[col][c];
      for (size_t c = 0; c < k; ++c) B[r][c] -= f * B[col][c];
    }
  }
  for (size_t col = n; col-- > 0;) {
    for (size_t c = 0; c < k; ++c) {
      GiNaC::numeric s = B[col][c];
      for (size_t j = col + 1; j < n; ++j) s -= A[col][j] * B[j][c];
      B[col][c] = s / A[col][col];
    }
  }
  return B;
}

}  // namespace kanegen::gen
