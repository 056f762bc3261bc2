// Closed-form equations of motion of the simple and the double pendulum, written from Lagrange's
// equations (independent of Kane's method), in the form the generated models use:
//
//     M(q, p) u' = F(t, q, u, p),    u = q'.
//
// Conventions (models/pendulum/pendulum.toml, models/double_pendulum/double_pendulum.toml):
// angles from the downward vertical (-y), positive counter-clockwise about z; gravity g > 0 acts
// along -y; point masses on massless rods; the pivot is N's origin. The double pendulum uses
// ABSOLUTE angles: q1 is rod 1's angle, q2 is rod 2's angle (the elbow's own angle is q2 - q1).
#ifndef KANEGEN_TESTS_REFERENCE_DOUBLE_PENDULUM_H
#define KANEGEN_TESTS_REFERENCE_DOUBLE_PENDULUM_H

#include <cmath>

#include <Eigen/Dense>

namespace kanegen::reference {

// parameters of models/pendulum (names as in the model file)
struct PendulumParameters {
  double m = 1.0;   // bob mass [kg]
  double l = 1.0;   // rod length [m]
  double g = 9.81;  // gravitational acceleration, positive, acting along -y [m/s^2]
};

// parameters of models/double_pendulum (names as in the model file)
struct DoublePendulumParameters {
  double m1 = 1.0;  // bob 1 mass [kg]
  double m2 = 0.8;  // bob 2 mass [kg]
  double l1 = 1.0;  // rod 1 length [m]
  double l2 = 0.7;  // rod 2 length [m]
  double g = 9.81;  // gravitational acceleration, positive, acting along -y [m/s^2]
};

// simple pendulum: M (1x1) and F (1) at angle q1 and rate u1.
// T = m l^2 u1^2 / 2, V = -m g l cos q1; Lagrange's equations (Goldstein, Poole & Safko,
// Classical Mechanics, 3rd ed., §1.4) give m l^2 u1' = -m g l sin q1.
inline void pendulum_mass_matrix_forcing(const PendulumParameters& p, double q1, double u1,
                                         double& M, double& F) {
  (void)u1;  // F does not depend on the rate
  M = p.m * p.l * p.l;
  F = -p.m * p.g * p.l * std::sin(q1);
}

// simple pendulum: kinetic energy and gravity energy (zero at the pivot)
inline double pendulum_kinetic_energy(const PendulumParameters& p, double u1) {
  return 0.5 * p.m * p.l * p.l * u1 * u1;
}
inline double pendulum_gravity_energy(const PendulumParameters& p, double q1) {
  return -p.m * p.g * p.l * std::cos(q1);
}

// double pendulum: M (2x2) and F (2) at q = (q1, q2) (2) and u = (u1, u2) (2), absolute angles.
// positions r1 = l1 (sin q1, -cos q1), r2 = r1 + l2 (sin q2, -cos q2) give
//   T = (m1 + m2) l1^2 u1^2 / 2 + m2 l2^2 u2^2 / 2 + m2 l1 l2 cos(q1 - q2) u1 u2,
//   V = -(m1 + m2) g l1 cos q1 - m2 g l2 cos q2,
// and Lagrange's equations (Goldstein, Poole & Safko, 3rd ed., §1.4) give
//   M = [(m1 + m2) l1^2,          m2 l1 l2 cos(q1 - q2)]
//       [m2 l1 l2 cos(q1 - q2),   m2 l2^2              ]
//   F = [-m2 l1 l2 sin(q1 - q2) u2^2 - (m1 + m2) g l1 sin q1]
//       [ m2 l1 l2 sin(q1 - q2) u1^2 - m2 g l2 sin q2        ]
inline void double_pendulum_mass_matrix_forcing(const DoublePendulumParameters& p,
                                                const Eigen::Vector2d& q,
                                                const Eigen::Vector2d& u, Eigen::Matrix2d& M,
                                                Eigen::Vector2d& F) {
  const double c12 = std::cos(q[0] - q[1]);
  const double s12 = std::sin(q[0] - q[1]);
  const double coupling = p.m2 * p.l1 * p.l2;

  // mass matrix
  M(0, 0) = (p.m1 + p.m2) * p.l1 * p.l1;
  M(0, 1) = coupling * c12;
  M(1, 0) = coupling * c12;
  M(1, 1) = p.m2 * p.l2 * p.l2;

  // centripetal and gravity terms moved to the right-hand side
  F[0] = -coupling * s12 * u[1] * u[1] - (p.m1 + p.m2) * p.g * p.l1 * std::sin(q[0]);
  F[1] = coupling * s12 * u[0] * u[0] - p.m2 * p.g * p.l2 * std::sin(q[1]);
}

// double pendulum: bob positions in N, (x, y) each
inline Eigen::Vector2d double_pendulum_bob1(const DoublePendulumParameters& p,
                                            const Eigen::Vector2d& q) {
  return {p.l1 * std::sin(q[0]), -p.l1 * std::cos(q[0])};
}
inline Eigen::Vector2d double_pendulum_bob2(const DoublePendulumParameters& p,
                                            const Eigen::Vector2d& q) {
  return double_pendulum_bob1(p, q) + Eigen::Vector2d(p.l2 * std::sin(q[1]), -p.l2 * std::cos(q[1]));
}

// double pendulum: kinetic energy (T above) and gravity energy (V above, zero at the pivot)
inline double double_pendulum_kinetic_energy(const DoublePendulumParameters& p,
                                             const Eigen::Vector2d& q, const Eigen::Vector2d& u) {
  return 0.5 * (p.m1 + p.m2) * p.l1 * p.l1 * u[0] * u[0] + 0.5 * p.m2 * p.l2 * p.l2 * u[1] * u[1] +
         p.m2 * p.l1 * p.l2 * std::cos(q[0] - q[1]) * u[0] * u[1];
}
inline double double_pendulum_gravity_energy(const DoublePendulumParameters& p,
                                             const Eigen::Vector2d& q) {
  return -(p.m1 + p.m2) * p.g * p.l1 * std::cos(q[0]) - p.m2 * p.g * p.l2 * std::cos(q[1]);
}

}  // namespace kanegen::reference

#endif
