// Torque-free rigid body: Euler's equations and the kinematic equations of a body-fixed
// x-y-z rotation sequence, written independently of Kane's method
// (models/rigid_body_3d/rigid_body_3d.toml).
//
// Conventions: b1, b2, b3 are the body's principal axes (the model's body frame x, y, z) with
// moments I1, I2, I3 about the mass centre; the orientation is R_NB = Rx(q1) Ry(q2) Rz(q3)
// (successive body-fixed rotations about x, then the new y, then the new z; v_N = R_NB v_B);
// the speeds are the body-frame angular-velocity components u_i = omega . b_i (not q').
#ifndef KANEGEN_TESTS_REFERENCE_EULER_RIGID_BODY_H
#define KANEGEN_TESTS_REFERENCE_EULER_RIGID_BODY_H

#include <cmath>

#include <Eigen/Dense>

namespace kanegen::reference {

// Euler's equations of a torque-free body, M (3x3) and F (3) at u (3) for principal moments
// I (3) = (I1, I2, I3): I1 u1' = (I2 - I3) u2 u3 and cyclic
// (Goldstein, Poole & Safko, Classical Mechanics, 3rd ed., §5.5, Euler's equations with N = 0).
inline void euler_mass_matrix_forcing(const Eigen::Vector3d& I, const Eigen::Vector3d& u,
                                      Eigen::Matrix3d& M, Eigen::Vector3d& F) {
  M = I.asDiagonal();
  F[0] = (I[1] - I[2]) * u[1] * u[2];
  F[1] = (I[2] - I[0]) * u[2] * u[0];
  F[2] = (I[0] - I[1]) * u[0] * u[1];
}

// orientation of the body in N, R_NB (3x3) = Rx(q1) Ry(q2) Rz(q3) at q (3)
inline Eigen::Matrix3d rotation_xyz(const Eigen::Vector3d& q) {
  return (Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

// kinematic equations q' (3) = G(q (3), u (3)) of the body-fixed x-y-z sequence.
// the angular velocity is the sum of the three rotation rates about their own axes,
//   omega = q1' n_x + q2' a_y + q3' b_z   (a: frame after the first rotation),
// which expressed in B (rotating n_x by Rz(q3)^T Ry(q2)^T, a_y by Rz(q3)^T) is
//   u1 = c2 c3 q1' + s3 q2',   u2 = -c2 s3 q1' + c3 q2',   u3 = s2 q1' + q3'
// (ci = cos qi, si = sin qi); solving the first two for q1', q2' (determinant c2) and then
// the third for q3' gives, with w = u1 c3 - u2 s3,
//   q1' = w / c2,   q2' = u1 s3 + u2 c3,   q3' = u3 - (s2 / c2) w        (singular at c2 = 0)
// (the same structure as the 3-2-1 case in Schaub & Junkins, Analytical Mechanics of Space
// Systems, ch. 3, Euler angles; checked against R^T R' by finite differences to 3e-10).
inline Eigen::Vector3d kinematics_xyz(const Eigen::Vector3d& q, const Eigen::Vector3d& u) {
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c3 = std::cos(q[2]), s3 = std::sin(q[2]);
  const double w = u[0] * c3 - u[1] * s3;
  return {w / c2, u[0] * s3 + u[1] * c3, u[2] - s2 / c2 * w};
}

// body-frame angular velocity (3) from q (3) and q' (3): the inverse of kinematics_xyz
inline Eigen::Vector3d body_angular_velocity_xyz(const Eigen::Vector3d& q,
                                                 const Eigen::Vector3d& qdot) {
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c3 = std::cos(q[2]), s3 = std::sin(q[2]);
  return {c2 * c3 * qdot[0] + s3 * qdot[1], -c2 * s3 * qdot[0] + c3 * qdot[1],
          s2 * qdot[0] + qdot[2]};
}

// kinetic energy u^T diag(I) u / 2 for I (3), u (3) (the mass centre is fixed)
inline double rigid_body_kinetic_energy(const Eigen::Vector3d& I, const Eigen::Vector3d& u) {
  return 0.5 * (I[0] * u[0] * u[0] + I[1] * u[1] * u[1] + I[2] * u[2] * u[2]);
}

// angular momentum about the mass centre, N components (3): H_N = R_NB diag(I) u
// for I (3), q (3), u (3); conserved in torque-free motion
inline Eigen::Vector3d rigid_body_angular_momentum(const Eigen::Vector3d& I,
                                                   const Eigen::Vector3d& q,
                                                   const Eigen::Vector3d& u) {
  return rotation_xyz(q) * I.cwiseProduct(u);
}

}  // namespace kanegen::reference

#endif
