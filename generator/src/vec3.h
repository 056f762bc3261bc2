// kanegen generator: 3-vectors and 3x3 matrices of GiNaC expressions (shared by the Kane
// derivation and the Autolev importer). Matrices are rows of components.
#pragma once

#include <array>

#include <ginac/ginac.h>

#include "kanegen/gen/system.h"

namespace kanegen::gen::vec3 {

inline Vec3 zero3() { return {0, 0, 0}; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const GiNaC::ex& k, const Vec3& a) { return {k * a[0], k * a[1], k * a[2]}; }
inline GiNaC::ex dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// R v
inline Vec3 mul(const Mat3& R, const Vec3& v) {
  Vec3 o;
  for (int i = 0; i < 3; ++i) o[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
  return o;
}
// R^T v
inline Vec3 mul_t(const Mat3& R, const Vec3& v) {
  Vec3 o;
  for (int i = 0; i < 3; ++i) o[i] = R[0][i] * v[0] + R[1][i] * v[1] + R[2][i] * v[2];
  return o;
}
// A B
inline Mat3 mul(const Mat3& A, const Mat3& B) {
  Mat3 C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
  return C;
}
inline bool is_zero(const Vec3& v) { return v[0].is_zero() && v[1].is_zero() && v[2].is_zero(); }
inline Mat3 identity() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

// R_PC of a simple rotation about P's axis (0, 1, 2): columns are C's unit vectors in P components
inline Mat3 simple_rotation(int axis, const GiNaC::ex& angle) {
  GiNaC::ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
  Mat3 R = identity();
  int a = (axis + 1) % 3, b = (axis + 2) % 3;
  R[a][a] = c;
  R[a][b] = -s;
  R[b][a] = s;
  R[b][b] = c;
  return R;
}

}  // namespace kanegen::gen::vec3
