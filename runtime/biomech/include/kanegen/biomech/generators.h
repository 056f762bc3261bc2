// kanegen biomech: torque generators (thesis §5.4.7, §6.5) wired to joint coordinates through the
// torque-generator angles of Table 5.5.
//
// Joints are indices into the caller's joint arrays q, u, tau (njoints): a joint coordinate in rad,
// its rate in rad/s and the generalised torque conjugate to it in N m (the scenario's [[joint]]
// table says which model coordinate each is; for the thesis model the listing's q22..q27).
// Each generator component angle is theta = offset + gain * q[joint] (rad, gain = +-1), chosen so that
// theta grows as the muscles lengthen (§5.4.7; docs/biomech.md gives the derivation and the resulting
// anatomical angles), and omega = -gain * u[joint] (rad/s, positive concentric). A biarticular
// component adds r times its secondary angle and velocity (§6.5.2). Generator torque T (N m) acts on
// the joint as the generalised torque tau[joint] = -gain * T (and -gain_s * r * T on the secondary
// joint when secondary_torque is set), so tau . u = T * omega: power is positive when concentric.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "kanegen/biomech/activation.h"
#include "kanegen/biomech/series_elastic.h"
#include "kanegen/biomech/torque.h"

namespace kanegen::biomech {

// one Table 5.5 angle: theta = offset + gain * q[joint]
struct GeneratorAngle {
  int joint = 0;      // index into the joint arrays
  double offset = 0;  // rad
  double gain = 1;    // +1 or -1
  std::string name;   // Table 5.5 name, e.g. "posterior ankle"
};

enum class GeneratorKind { monoarticular_king2006, biarticular_lewis2011, mtp_allen2010 };

struct TorqueGenerator {
  std::string name;                    // e.g. "ankle_plantar_flexion_biarticular"
  GeneratorKind kind = GeneratorKind::monoarticular_king2006;
  TorqueGeneratorKing2006 f;           // mono / bi (tv used alone for mtp)
  TetanicInverse inverse;              // for the SEC formulation
  GeneratorAngle primary;
  GeneratorAngle secondary;            // biarticular only
  double r = 0;                        // moment-arm ratio d_S / d_P (1), biarticular only
  bool secondary_torque = false;       // apply r*T at the secondary joint (hip for the knee biarticulars, §6.5.3)
  double sec_stiffness = 0;            // K (N m/rad), Tables 5.7-5.10 (scaled for MTP and elbow)
};

struct GeneratorSet {
  std::vector<TorqueGenerator> generators;  // sized once at load (at most kMaxGenerators)
  // joint torque = bilateral_factor x generator torque: the dynamometer measured one leg (one arm),
  // the model combines both (Table 6.13 masses summed), so the thesis data set it to 2. Generator
  // torques T, SEC states and the torque outputs stay one limb's (docs/biomech.md "Both legs").
  double bilateral_factor = 1.0;
  std::size_t index(const std::string& name) const;  // throws std::out_of_range
};

constexpr std::size_t kMaxGenerators = 64;  // the size of the torque functions' scratch arrays

// the component angle and velocity of every generator: q, u (njoints) joint angles (rad) and rates (rad/s);
// theta, omega (n = generators.size()). noexcept, no allocation.
void generator_kinematics(const GeneratorSet& set, const double* q, const double* u, double* theta,
                          double* omega) noexcept;

// maximal (act = 1) torque of generator g at its component theta (rad), omega (rad/s), in N m
double generator_max_torque(const TorqueGenerator& g, double theta, double omega) noexcept;
// its torque-angle factor (1) at theta (1 for the MTP generators)
double generator_torque_angle(const TorqueGenerator& g, double theta) noexcept;

// generator torques T (n, N m, one limb) -> generalised joint torques tau (njoints, N m, both limbs:
// times bilateral_factor), ACCUMULATED into tau
void add_joint_torques(const GeneratorSet& set, const double* torque, double* tau) noexcept;

// direct formulation (no SEC): T_i = act_i * T_max,i(theta_i, omega_i), accumulated into tau (njoints).
// act (n), q, u (njoints); torque_out (n) may be null. noexcept, no allocation.
void net_joint_torques_direct(const GeneratorSet& set, const double* act, const double* q, const double* u,
                              double* tau, double* torque_out) noexcept;

// SEC formulation: theta_cc (n) state; T_i = K_i (theta_i - theta_cc_i) accumulated into tau (njoints);
// theta_cc_rate (n) = -omega_cc. act (n), q, u (njoints); torque_out (n) may be null.
void net_joint_torques_sec(const GeneratorSet& set, const double* act, const double* q, const double* u,
                           const double* theta_cc, double* tau, double* theta_cc_rate,
                           double* torque_out) noexcept;

// touchdown state of theta_cc (n) for the SEC formulation: CC velocity = joint velocity (§5.4.8)
void sec_initial_theta_cc(const GeneratorSet& set, const double* act, const double* q, const double* u,
                          double* theta_cc) noexcept;

// activation levels of every generator at time t (s): profiles (n) -> act (n)
void activation_levels(const std::vector<ActivationQuinticYeadonHiley2000>& profiles, double t,
                       double* act) noexcept;

}  // namespace kanegen::biomech
