// kanegen biomech: maximal voluntary joint torque as a function of angle and angular velocity
// (thesis §5.4.7, §6.5; eqs 5.14-5.23). Permissive like the rest of the runtime.
//
// Sign conventions (thesis §5.4.7): a generator's angle theta grows as its muscles lengthen, and its
// angular velocity omega is positive when they shorten (concentric), negative when they lengthen
// (eccentric). The torques returned are magnitudes in the generator's own direction of action; see
// generators.h for the mapping to and from the model's joint angles.
//
// Every per-step function here is noexcept and allocation-free; parameter sets are validated once,
// by the make_* functions (which throw std::invalid_argument naming the bad parameter).
#pragma once

#include <string>

namespace kanegen::biomech {

// seven-parameter torque / angular-velocity relationship: the four-parameter tetanic hyperbolas of
// Yeadon et al. (2006) (eqs 5.15-5.21) times the three-parameter sigmoid differential activation of
// Jackson (2010) / Forrester et al. (2011) (eq 5.22). Units as named.
struct TorqueVelocityParams {
  double tmax_nm = 0;         // maximum eccentric torque T_max (N m); eq 5.21 gives 1.4 T0 before the §6.5.1 raise
  double t0_nm = 0;           // maximum isometric torque T0 (N m)
  double omega_max = 0;       // maximum concentric angular velocity (rad/s)
  double omega_c = 0;         // vertical asymptote of the concentric hyperbola, omega = -omega_c (rad/s)
  double a_min = 0;           // minimum differential activation (1), 0 <= a_min <= 1
  double m = 0;               // rate of the differential activation ramp (rad/s), > 0
  double omega_1 = 0;         // point of inflexion of the differential activation (rad/s)
  double slope_ratio = 4.3;   // eccentric:concentric slope ratio at omega = 0 (Huxley 1957), k in eq 5.19
};

// quadratic torque-angle relationship of King et al. (2006), eq 5.23
struct TorqueAngleParams {
  double k2 = 0;              // width of the torque-angle curve (rad^-2), >= 0
  double theta_opt = 0;       // optimum component angle (rad)
};

// constants derived once from TorqueVelocityParams (eqs 5.16, 5.17, 5.19, 5.20)
struct TorqueVelocityCurve {
  TorqueVelocityParams p;
  double tc = 0;              // T_c (N m), eq 5.16
  double c = 0;               // c (N m rad/s), eq 5.17
  double omega_e = 0;         // eccentric asymptote omega_e (rad/s), eq 5.19
  double e = 0;               // E (N m rad/s), eq 5.20
};

// nine-parameter monoarticular generator (King et al. 2006, §6.5.1): seven torque-velocity plus two
// torque-angle parameters; the 10-parameter biarticular component (Lewis 2011, §6.5.2) adds the
// moment-arm ratio r and is evaluated by the same function at (theta_B, omega_B).
struct TorqueGeneratorKing2006 {
  TorqueVelocityCurve tv;
  TorqueAngleParams ta;
};

// seven-parameter MTP generator (Allen 2010 method, §6.5.4): no torque-angle term
struct TorqueGeneratorAllen2010 {
  TorqueVelocityCurve tv;
};

// validate and derive; throw std::invalid_argument("<what>: <why>") on an impossible parameter set
TorqueVelocityCurve make_torque_velocity_curve(const TorqueVelocityParams& p, const std::string& what);
TorqueGeneratorKing2006 make_torque_generator_king2006(const TorqueVelocityParams& tv, const TorqueAngleParams& ta,
                                                       const std::string& what);
TorqueGeneratorAllen2010 make_torque_generator_allen2010(const TorqueVelocityParams& tv, const std::string& what);

// tetanic torque T_(4)(omega) (N m) of eqs 5.15 (omega >= 0, concentric) and 5.18 (omega < 0,
// eccentric; with + T_max, see docs/biomech.md: the printed "- T_max" is not continuous at 0).
// omega (rad/s). Continuous at 0 with value T0 and slope ratio slope_ratio.
double tetanic_torque_yeadon2006(const TorqueVelocityCurve& tv, double omega) noexcept;
// d T_(4) / d omega (N m s/rad)
double tetanic_torque_slope_yeadon2006(const TorqueVelocityCurve& tv, double omega) noexcept;

// differential activation a(omega) (1) of eq 5.22; omega (rad/s)
double differential_activation_forrester2011(const TorqueVelocityParams& p, double omega) noexcept;
double differential_activation_slope_forrester2011(const TorqueVelocityParams& p, double omega) noexcept;  // (s/rad)

// torque-angle factor T_theta (1) of eq 5.23, clipped at 0 (a proportion cannot be negative; the
// printed quadratic goes negative far from theta_opt); theta (rad)
double torque_angle_king2006(const TorqueAngleParams& ta, double theta) noexcept;

// torque-velocity part T_(4)(omega) a(omega) (N m) and its omega-derivative (N m s/rad)
double torque_velocity(const TorqueVelocityCurve& tv, double omega) noexcept;
double torque_velocity_slope(const TorqueVelocityCurve& tv, double omega) noexcept;

// maximal voluntary torque T = T_(4) T_theta a (N m), eq 5.14; theta (rad), omega (rad/s)
double torque_monoarticular_king2006(const TorqueGeneratorKing2006& g, double theta, double omega) noexcept;

// biarticular component (Lewis 2011, §6.5.2): theta_B = theta_P + r theta_S,
// omega_B = omega_P + r omega_S, then eq 5.14 at (theta_B, omega_B). Angles (rad), velocities (rad/s),
// r (1). Returns the primary-joint torque (N m); the secondary joint receives r times it (generators.h).
double torque_biarticular_lewis2011(const TorqueGeneratorKing2006& g, double r, double theta_p, double theta_s,
                                    double omega_p, double omega_s) noexcept;

// seven-parameter MTP torque T = T_(4)(omega) a(omega) (N m); omega (rad/s)
double torque_mtp_allen2010(const TorqueGeneratorAllen2010& g, double omega) noexcept;

}  // namespace kanegen::biomech
