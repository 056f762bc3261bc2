// kanegen biomech: first derivatives of the contact, torque-generator and passive laws, for the
// implicit integrator's Jacobian. Each is the law's own code (src/laws.h) evaluated on dual
// numbers (Eigen's AutoDiffScalar, forward mode), so it cannot drift from the value it
// differentiates. Every function is noexcept and allocation-free.
#pragma once

#include <cstddef>

#include "kanegen/biomech/contact.h"
#include "kanegen/biomech/generators.h"
#include "kanegen/biomech/passive.h"

namespace kanegen::biomech {

// ground_contact_mcerlain_naylor2017 and its derivatives by the point state (y, z, ydot, zdot)
struct ContactForceDerivative {
  ContactForce f;
  double dfy[4] = {}, dfz[4] = {};  // d fy / d (y, z, ydot, zdot), d fz / d (...)
};
ContactForceDerivative ground_contact_mcerlain_naylor2017_derivative(const ContactVertical& v,
                                                                     const ContactHorizontal& h,
                                                                     const ContactOptions& opt, const PointState& s,
                                                                     const ContactAnchor& anchor) noexcept;

// derivatives of net_joint_torques_direct's tau (njoints) by the joint angles q and rates u
// (njoints), ACCUMULATED into dtau_dq and dtau_du (njoints x njoints, row-major: d tau_j / d q_k)
void net_joint_torques_direct_derivative(const GeneratorSet& set, const double* act, const double* q, const double* u,
                                         std::size_t njoints, double* dtau_dq, double* dtau_du) noexcept;

// derivatives of net_joint_torques_sec's tau (njoints) and theta_cc_rate (n = generators), by q, u
// (njoints) and theta_cc (n): ACCUMULATED into dtau_dq, dtau_du (njoints x njoints), dtau_dcc
// (njoints x n), drate_dq, drate_du (n x njoints), all row-major; drate_dcc (n) the diagonal of
// d rate / d theta_cc (each generator's rate reads only its own theta_cc), overwritten
void net_joint_torques_sec_derivative(const GeneratorSet& set, const double* act, const double* q, const double* u,
                                      const double* theta_cc, std::size_t njoints, double* dtau_dq, double* dtau_du,
                                      double* dtau_dcc, double* drate_dq, double* drate_du,
                                      double* drate_dcc) noexcept;

// passive_moments_riener_edrich1999 (moment (3)) and d moment_i / d angle_j (3 x 3, row-major, per rad)
void passive_moments_riener_edrich1999_derivative(double ankle_pf_rad, double knee_flex_rad, double hip_flex_rad,
                                                  double* moment, double* dmoment) noexcept;

// d passive_mtp_moment_allen2010 / d d (N m/rad)
double passive_mtp_moment_allen2010_slope(double d_rad, MtpPassiveSide side) noexcept;

}  // namespace kanegen::biomech
