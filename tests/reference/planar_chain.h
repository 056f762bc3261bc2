// Planar chains of rigid links: recursive Newton-Euler inverse dynamics written out in N
// (world) components, and the mass matrix and forcing built from it. Independent of Kane's
// method; the reference for the chain models written by chain_models.h.
//
// Conventions. Link i (0-based here, "L<i+1>" in the model files) has mass m[i], length l[i]
// (proximal to distal joint), mass centre at distance c[i] from its proximal joint along the
// link and central moment of inertia I[i] about z. A link's frame is at its proximal joint
// point; the link points along the frame's -y axis, so with all angles 0 the chain hangs down.
// Angles are positive counter-clockwise about z. Gravity g > 0 acts along -y.
//   - fixed base: link 0 pinned at N's origin; link i pinned at the distal end of link i-1;
//     q[i] is link i's angle RELATIVE to link i-1 (link 0's angle is absolute, from the
//     downward vertical); u = q'.
//   - floating base (planar_chain_floating): link 0's proximal point is free in the plane,
//     q = (x, y, q_0, q_1, ...); x, y are its N coordinates.
//   - compliant joints (floating_compliant_joints): the joint of link i also translates: the
//     child's proximal point is displaced from the parent's distal point by (dx, dy) along the
//     PARENT's x, y axes, and the two points are joined by the spring-damper
//     force on the child = R_parent (-k dx - b dx', -k dy - b dy'), reaction on the parent's
//     distal point. Coordinates of such a joint are (dx, dy, angle), in that order.
// The equations are M(q) u' = F(q, u) + tau_applied, where tau_applied are generalised forces
// applied at the coordinates (zero in the models).
#ifndef KANEGEN_TESTS_REFERENCE_PLANAR_CHAIN_H
#define KANEGEN_TESTS_REFERENCE_PLANAR_CHAIN_H

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

namespace kanegen::reference {

// the links of a planar chain, all vectors of length n (the number of links)
struct PlanarChain {
  std::vector<double> m;  // (n) link masses [kg]
  std::vector<double> l;  // (n) link lengths, proximal to distal joint [m]
  std::vector<double> c;  // (n) mass-centre distance from the proximal joint, along the link [m]
  std::vector<double> I;  // (n) central moments of inertia about z [kg m^2]
  double g = 9.81;        // gravitational acceleration, positive, acting along -y [m/s^2]

  int links() const { return static_cast<int>(m.size()); }
};

// the joints of a planar chain: which ones translate, and their springs
struct PlanarChainJoints {
  bool floating_base = false;   // link 0's joint is planar (x, y, angle) instead of a pin
  std::vector<bool> compliant;  // (n or empty) compliant[i]: link i's joint (i >= 1) translates
  std::vector<double> k;        // (n or empty) spring stiffness of compliant joint i [N/m]
  std::vector<double> b;        // (n or empty) spring damping of compliant joint i [N s/m]
};

// default chain of n links, the same values as bench/sympy_kane.py: link number j = i + 1 has
// m = 1 + 0.1 ((j - 1) mod 4), l = 0.4, c = 0.2, I = m l^2 / 12 (a uniform rod), g = 9.81
inline PlanarChain default_planar_chain(int n) {
  PlanarChain chain;
  for (int i = 0; i < n; ++i) {
    const double mass = 1.0 + 0.1 * (i % 4);
    chain.m.push_back(mass);
    chain.l.push_back(0.4);
    chain.c.push_back(0.2);
    chain.I.push_back(mass * 0.4 * 0.4 / 12.0);
  }
  chain.g = 9.81;
  return chain;
}

// joints of the floating-base chain of n links without compliance: q = (x, y, q_0, ..., q_{n-1})
inline PlanarChainJoints planar_chain_floating(int n) {
  PlanarChainJoints joints;
  joints.floating_base = true;
  joints.compliant.assign(static_cast<std::size_t>(n), false);
  joints.k.assign(static_cast<std::size_t>(n), 0.0);
  joints.b.assign(static_cast<std::size_t>(n), 0.0);
  return joints;
}

// joints of the benchmark's floating compliant chain of n links: the joint of link number
// j = i + 1 (2 <= j <= n) is compliant when compliant_every > 0 and j % compliant_every == 0
// (n = 13, every 2: joints of links 2, 4, ..., 12, giving 3 + 12 + 6 * 2 = 27 DOF); each has
// stiffness k and damping b (defaults as in chain_models.h and bench/sympy_kane.py)
inline PlanarChainJoints floating_compliant_joints(int n, int compliant_every, double k = 2000.0,
                                                   double b = 5.0) {
  PlanarChainJoints joints = planar_chain_floating(n);
  for (int i = 1; i < n; ++i) {
    const int link_number = i + 1;
    if (compliant_every > 0 && link_number % compliant_every == 0) {
      joints.compliant[static_cast<std::size_t>(i)] = true;
      joints.k[static_cast<std::size_t>(i)] = k;
      joints.b[static_cast<std::size_t>(i)] = b;
    }
  }
  return joints;
}

namespace detail {

// where each link's coordinates sit in q: translation (2 entries, or -1) and angle
struct PlanarChainLayout {
  std::vector<int> translation;  // (n) index of dx (dy follows), -1 when the joint does not translate
  std::vector<int> angle;        // (n) index of the joint angle
  int dof = 0;
};

inline bool joint_translates(const PlanarChainJoints& joints, int i) {
  if (i == 0) return joints.floating_base;
  return !joints.compliant.empty() && joints.compliant[static_cast<std::size_t>(i)];
}

inline PlanarChainLayout planar_chain_layout(const PlanarChain& chain,
                                             const PlanarChainJoints& joints) {
  const int n = chain.links();
  if (chain.l.size() != chain.m.size() || chain.c.size() != chain.m.size() ||
      chain.I.size() != chain.m.size())
    throw std::invalid_argument("planar_chain_layout(): m, l, c, I must have the same length");
  if (!joints.compliant.empty() &&
      (joints.compliant.size() != chain.m.size() || joints.k.size() != chain.m.size() ||
       joints.b.size() != chain.m.size()))
    throw std::invalid_argument("planar_chain_layout(): compliant, k, b must have n entries");
  PlanarChainLayout layout;
  for (int i = 0; i < n; ++i) {
    if (joint_translates(joints, i)) {
      layout.translation.push_back(layout.dof);
      layout.dof += 2;
    } else {
      layout.translation.push_back(-1);
    }
    layout.angle.push_back(layout.dof);
    layout.dof += 1;
  }
  return layout;
}

// v rotated by angle a about z
inline Eigen::Vector2d rotate(double a, const Eigen::Vector2d& v) {
  const double ca = std::cos(a), sa = std::sin(a);
  return {ca * v.x() - sa * v.y(), sa * v.x() + ca * v.y()};
}

// (w z) x r for a scalar rate w about z
inline Eigen::Vector2d cross_z(double w, const Eigen::Vector2d& r) { return {-w * r.y(), w * r.x()}; }

// z component of a x b
inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace detail

// positions, velocities and accelerations of every link, N components
struct PlanarChainKinematics {
  std::vector<double> theta, omega, alpha;  // (n) absolute angle, its rate and acceleration
  // (n) parent's joint point of link i (the parent's distal end; N's origin for link 0)
  std::vector<Eigen::Vector2d> joint_point, joint_point_velocity, joint_point_acceleration;
  // (n) link i's proximal point (its frame origin; equals joint_point unless the joint translates)
  std::vector<Eigen::Vector2d> origin, origin_velocity, origin_acceleration;
  // (n) link i's mass centre
  std::vector<Eigen::Vector2d> mass_centre, mass_centre_velocity, mass_centre_acceleration;
  Eigen::Vector2d tip, tip_velocity;  // distal end of the last link
};

// forward kinematics at q, u, u' (each of length dof, the order described at the top)
inline PlanarChainKinematics planar_chain_kinematics(const PlanarChain& chain,
                                                     const PlanarChainJoints& joints,
                                                     const Eigen::VectorXd& q,
                                                     const Eigen::VectorXd& u,
                                                     const Eigen::VectorXd& udot) {
  using detail::cross_z;
  using detail::rotate;
  using Eigen::Vector2d;
  const detail::PlanarChainLayout layout = detail::planar_chain_layout(chain, joints);
  if (q.size() != layout.dof || u.size() != layout.dof || udot.size() != layout.dof)
    throw std::invalid_argument("planar_chain_kinematics(): q, u, udot must have dof entries");
  const int n = chain.links();
  PlanarChainKinematics k;

  // parent state: N at rest for link 0
  double parent_theta = 0.0, parent_omega = 0.0, parent_alpha = 0.0;
  Vector2d p = Vector2d::Zero(), v_p = Vector2d::Zero(), a_p = Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);

    // parent's joint point: distal end of link i-1, r = R(theta_{i-1}) (0, -l_{i-1}),
    // v = v_O + w x r, a = a_O + alpha x r - w^2 r (rigid-body kinematics)
    if (i > 0) {
      const Vector2d r = rotate(parent_theta, Vector2d(0.0, -chain.l[ui - 1]));
      p = k.origin[ui - 1] + r;
      v_p = k.origin_velocity[ui - 1] + cross_z(parent_omega, r);
      a_p = k.origin_acceleration[ui - 1] + cross_z(parent_alpha, r) - parent_omega * parent_omega * r;
    }
    k.joint_point.push_back(p);
    k.joint_point_velocity.push_back(v_p);
    k.joint_point_acceleration.push_back(a_p);

    // proximal point: moved by d = R(theta_parent) (dx, dy) in the parent; the velocity and
    // acceleration of a point moving in a rotating frame (Coriolis term 2 w x d')
    Vector2d o = p, v_o = v_p, a_o = a_p;
    const int t = layout.translation[ui];
    if (t >= 0) {
      const Vector2d d = rotate(parent_theta, Vector2d(q[t], q[t + 1]));
      const Vector2d d_rel_velocity = rotate(parent_theta, Vector2d(u[t], u[t + 1]));
      const Vector2d d_rel_acceleration = rotate(parent_theta, Vector2d(udot[t], udot[t + 1]));
      o = p + d;
      v_o = v_p + d_rel_velocity + cross_z(parent_omega, d);
      a_o = a_p + d_rel_acceleration + 2.0 * cross_z(parent_omega, d_rel_velocity) +
            cross_z(parent_alpha, d) - parent_omega * parent_omega * d;
    }
    k.origin.push_back(o);
    k.origin_velocity.push_back(v_o);
    k.origin_acceleration.push_back(a_o);

    // link orientation: parent's plus the joint angle
    const int a = layout.angle[ui];
    const double theta = parent_theta + q[a];
    const double omega = parent_omega + u[a];
    const double alpha = parent_alpha + udot[a];
    k.theta.push_back(theta);
    k.omega.push_back(omega);
    k.alpha.push_back(alpha);

    // mass centre, rigid-body kinematics from the proximal point
    const Vector2d r_g = rotate(theta, Vector2d(0.0, -chain.c[ui]));
    k.mass_centre.push_back(o + r_g);
    k.mass_centre_velocity.push_back(v_o + cross_z(omega, r_g));
    k.mass_centre_acceleration.push_back(a_o + cross_z(alpha, r_g) - omega * omega * r_g);

    parent_theta = theta;
    parent_omega = omega;
    parent_alpha = alpha;
  }

  // tip: distal end of the last link
  const Vector2d r_tip = rotate(parent_theta, Vector2d(0.0, -chain.l.back()));
  k.tip = k.origin.back() + r_tip;
  k.tip_velocity = k.origin_velocity.back() + cross_z(parent_omega, r_tip);
  return k;
}

// spring force of link i's compliant joint on link i (N components), zero for other joints:
// R(theta_parent) (-k dx - b dx', -k dy - b dy')
inline Eigen::Vector2d planar_chain_spring_force(const PlanarChain& chain,
                                                 const PlanarChainJoints& joints,
                                                 const PlanarChainKinematics& kin,
                                                 const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& u, int i) {
  const detail::PlanarChainLayout layout = detail::planar_chain_layout(chain, joints);
  const auto ui = static_cast<std::size_t>(i);
  const int t = layout.translation[ui];
  if (i == 0 || t < 0) return Eigen::Vector2d::Zero();
  const double k = joints.k[ui], b = joints.b[ui];
  const Eigen::Vector2d s(-k * q[t] - b * u[t], -k * q[t + 1] - b * u[t + 1]);
  return detail::rotate(kin.theta[ui - 1], s);
}

// recursive Newton-Euler inverse dynamics (Featherstone, Rigid Body Dynamics Algorithms, 2008,
// §5.3, Table 5.1, here written out in planar N components): the generalised forces tau (dof)
// the joints must apply for the motion q, u, u' (dof each). With with_loads, gravity and the
// compliant joints' spring-dampers act; without, only inertia (used for M's columns).
// The joint of link i applies a force f_i at the link's proximal point and a couple n_i, the
// reaction acting on the parent at the same point; tau is their projection on the joint's
// motion: tau_angle = n_i, tau_(dx, dy) = f_i . R(theta_parent) (e_x, e_y).
inline Eigen::VectorXd inverse_dynamics_rnea(const PlanarChain& chain,
                                             const PlanarChainJoints& joints,
                                             const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                             const Eigen::VectorXd& udot, bool with_loads = true) {
  using detail::cross;
  using detail::rotate;
  using Eigen::Vector2d;
  const detail::PlanarChainLayout layout = detail::planar_chain_layout(chain, joints);
  const PlanarChainKinematics kin = planar_chain_kinematics(chain, joints, q, u, udot);
  const int n = chain.links();
  const Vector2d gravity = with_loads ? Vector2d(0.0, -chain.g) : Vector2d::Zero();

  // applied point forces on each link besides gravity: the compliant springs (force, point)
  std::vector<std::vector<std::pair<Vector2d, Vector2d>>> applied(static_cast<std::size_t>(n));
  if (with_loads) {
    for (int i = 1; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const Vector2d f = planar_chain_spring_force(chain, joints, kin, q, u, i);
      if (layout.translation[ui] < 0) continue;
      applied[ui].emplace_back(f, kin.origin[ui]);            // on the child's proximal point
      applied[ui - 1].emplace_back(-f, kin.joint_point[ui]);  // reaction on the parent's distal point
    }
  }

  // backward pass, Newton's and Euler's laws for each link (about its mass centre):
  //   f_i - f_{i+1} + m g + sum F = m a_G
  //   n_i - n_{i+1} + (O_i - G) x f_i - (O_{i+1} - G) x f_{i+1} + sum (P - G) x F = I alpha
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(layout.dof);
  Vector2d f_child = Vector2d::Zero();
  double n_child = 0.0;
  for (int i = n - 1; i >= 0; --i) {
    const auto ui = static_cast<std::size_t>(i);
    const Vector2d& G = kin.mass_centre[ui];
    Vector2d applied_force = Vector2d::Zero();
    double applied_moment = 0.0;
    for (const auto& [force, point] : applied[ui]) {
      applied_force += force;
      applied_moment += cross(point - G, force);
    }

    const Vector2d f = chain.m[ui] * kin.mass_centre_acceleration[ui] - chain.m[ui] * gravity +
                       f_child - applied_force;
    double moment = chain.I[ui] * kin.alpha[ui] - cross(kin.origin[ui] - G, f) + n_child -
                    applied_moment;
    if (i + 1 < n) moment += cross(kin.origin[ui + 1] - G, f_child);

    // project on the joint's motion
    tau[layout.angle[ui]] = moment;
    const int t = layout.translation[ui];
    if (t >= 0) {
      const double parent_theta = i > 0 ? kin.theta[ui - 1] : 0.0;
      tau[t] = f.dot(rotate(parent_theta, Vector2d::UnitX()));
      tau[t + 1] = f.dot(rotate(parent_theta, Vector2d::UnitY()));
    }
    f_child = f;
    n_child = moment;
  }
  return tau;
}

// M (dof x dof) and F (dof) with M u' = F + tau_applied, from inverse dynamics (Walker & Orin,
// J. Dyn. Sys. Meas. Control 104, 1982, method 1): column j of M is the inverse dynamics at
// u = 0 with unit u'_j and no loads; F = -(inverse dynamics at u' = 0 with the loads)
inline void mass_matrix_forcing(const PlanarChain& chain, const PlanarChainJoints& joints,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                Eigen::MatrixXd& M, Eigen::VectorXd& F) {
  const int dof = detail::planar_chain_layout(chain, joints).dof;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dof);
  M.resize(dof, dof);
  for (int j = 0; j < dof; ++j)
    M.col(j) = inverse_dynamics_rnea(chain, joints, q, zero, Eigen::VectorXd::Unit(dof, j), false);
  F = -inverse_dynamics_rnea(chain, joints, q, u, zero, true);
}

// fixed base (q = relative angles, n entries): tau (n) for q, u, u' (n each)
inline Eigen::VectorXd inverse_dynamics_rnea(const PlanarChain& chain, const Eigen::VectorXd& q,
                                             const Eigen::VectorXd& u,
                                             const Eigen::VectorXd& udot) {
  return inverse_dynamics_rnea(chain, PlanarChainJoints{}, q, u, udot, true);
}

// fixed base: M (n x n) and F (n) at q, u (n each)
inline void mass_matrix_forcing(const PlanarChain& chain, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& u, Eigen::MatrixXd& M,
                                Eigen::VectorXd& F) {
  mass_matrix_forcing(chain, PlanarChainJoints{}, q, u, M, F);
}

// kinetic energy sum (m |v_G|^2 + I w^2) / 2 at q, u (dof each)
inline double planar_chain_kinetic_energy(const PlanarChain& chain,
                                          const PlanarChainJoints& joints,
                                          const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  const PlanarChainKinematics kin =
      planar_chain_kinematics(chain, joints, q, u, Eigen::VectorXd::Zero(u.size()));
  double energy = 0.0;
  for (std::size_t i = 0; i < chain.m.size(); ++i)
    energy += 0.5 * chain.m[i] * kin.mass_centre_velocity[i].squaredNorm() +
              0.5 * chain.I[i] * kin.omega[i] * kin.omega[i];
  return energy;
}

// gravity energy sum m g y_G (zero at N's origin) at q (dof)
inline double planar_chain_gravity_energy(const PlanarChain& chain,
                                          const PlanarChainJoints& joints,
                                          const Eigen::VectorXd& q) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  const PlanarChainKinematics kin = planar_chain_kinematics(chain, joints, q, zero, zero);
  double energy = 0.0;
  for (std::size_t i = 0; i < chain.m.size(); ++i)
    energy += chain.m[i] * chain.g * kin.mass_centre[i].y();
  return energy;
}

// spring energy sum k (dx^2 + dy^2) / 2 of the compliant joints at q (dof)
inline double planar_chain_spring_energy(const PlanarChain& chain,
                                         const PlanarChainJoints& joints,
                                         const Eigen::VectorXd& q) {
  const detail::PlanarChainLayout layout = detail::planar_chain_layout(chain, joints);
  double energy = 0.0;
  for (std::size_t i = 1; i < chain.m.size(); ++i) {
    const int t = layout.translation[i];
    if (t >= 0) energy += 0.5 * joints.k[i] * (q[t] * q[t] + q[t + 1] * q[t + 1]);
  }
  return energy;
}

// linear momentum sum m v_G (2, N components) at q, u (dof each)
inline Eigen::Vector2d planar_chain_linear_momentum(const PlanarChain& chain,
                                                   const PlanarChainJoints& joints,
                                                   const Eigen::VectorXd& q,
                                                   const Eigen::VectorXd& u) {
  const PlanarChainKinematics kin =
      planar_chain_kinematics(chain, joints, q, u, Eigen::VectorXd::Zero(u.size()));
  Eigen::Vector2d momentum = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < chain.m.size(); ++i)
    momentum += chain.m[i] * kin.mass_centre_velocity[i];
  return momentum;
}

// angular momentum about the system mass centre C, z component, at q, u (dof each):
// sum m (G - C) x (v_G - v_C) + I w
inline double planar_chain_angular_momentum(const PlanarChain& chain,
                                            const PlanarChainJoints& joints,
                                            const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  const PlanarChainKinematics kin =
      planar_chain_kinematics(chain, joints, q, u, Eigen::VectorXd::Zero(u.size()));
  double total_mass = 0.0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(), centre_velocity = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < chain.m.size(); ++i) {
    total_mass += chain.m[i];
    centre += chain.m[i] * kin.mass_centre[i];
    centre_velocity += chain.m[i] * kin.mass_centre_velocity[i];
  }
  centre /= total_mass;
  centre_velocity /= total_mass;
  double momentum = 0.0;
  for (std::size_t i = 0; i < chain.m.size(); ++i)
    momentum += chain.m[i] * detail::cross(kin.mass_centre[i] - centre,
                                           kin.mass_centre_velocity[i] - centre_velocity) +
                chain.I[i] * kin.omega[i];
  return momentum;
}

// names of q and u in the order used here and in the model files of chain_models.h:
// fixed base q1..qn; floating x, y, q1; compliant joint of link j: dx<j>, dy<j>, q<j>.
// speeds: u1..un, ux, uy, udx<j>, udy<j>
inline std::vector<std::string> planar_chain_coordinate_names(const PlanarChain& chain,
                                                             const PlanarChainJoints& joints) {
  std::vector<std::string> names;
  for (int i = 0; i < chain.links(); ++i) {
    const std::string j = std::to_string(i + 1);
    if (detail::joint_translates(joints, i)) {
      if (i == 0) {
        names.push_back("x");
        names.push_back("y");
      } else {
        names.push_back("dx" + j);
        names.push_back("dy" + j);
      }
    }
    names.push_back("q" + j);
  }
  return names;
}
inline std::vector<std::string> planar_chain_speed_names(const PlanarChain& chain,
                                                        const PlanarChainJoints& joints) {
  std::vector<std::string> names;
  for (const std::string& q : planar_chain_coordinate_names(chain, joints))
    names.push_back(q[0] == 'q' ? "u" + q.substr(1) : "u" + q);
  return names;
}

}  // namespace kanegen::reference

#endif
