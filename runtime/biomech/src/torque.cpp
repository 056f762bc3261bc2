// kanegen biomech: torque generators (thesis eqs 5.14-5.23)
#include "kanegen/biomech/torque.h"

#include <cmath>
#include <stdexcept>

#include "laws.h"

namespace kanegen::biomech {

namespace {
void require(bool ok, const std::string& what, const char* why) {
  if (!ok) throw std::invalid_argument(what + ": " + why);
}
}  // namespace

TorqueVelocityCurve make_torque_velocity_curve(const TorqueVelocityParams& p, const std::string& what) {
  // validate the seven parameters (and the slope ratio)
  for (double v : {p.tmax_nm, p.t0_nm, p.omega_max, p.omega_c, p.a_min, p.m, p.omega_1, p.slope_ratio})
    require(std::isfinite(v), what, "every torque-velocity parameter must be finite");
  require(p.t0_nm > 0, what, "T0 must be > 0");
  require(p.tmax_nm > p.t0_nm, what, "Tmax must exceed T0 (eq 5.19 needs omega_e > 0)");
  require(p.omega_max > 0, what, "omega_max must be > 0");
  require(p.omega_c > 0, what, "omega_c must be > 0");
  require(p.a_min >= 0 && p.a_min <= 1, what, "a_min must lie in [0, 1]");
  require(p.m > 0, what, "m must be > 0 (eq 5.22 divides by it)");
  require(p.slope_ratio > 0, what, "the slope ratio must be > 0");

  // derived constants: eqs 5.16, 5.17, 5.19, 5.20
  TorqueVelocityCurve tv;
  tv.p = p;
  tv.tc = p.t0_nm * p.omega_c / p.omega_max;
  tv.c = tv.tc * (p.omega_max + p.omega_c);
  tv.omega_e = (p.tmax_nm - p.t0_nm) * p.omega_max * p.omega_c /
               (p.t0_nm * p.slope_ratio * (p.omega_max + p.omega_c));
  tv.e = -(p.tmax_nm - p.t0_nm) * tv.omega_e;
  return tv;
}

TorqueGeneratorKing2006 make_torque_generator_king2006(const TorqueVelocityParams& tv, const TorqueAngleParams& ta,
                                                       const std::string& what) {
  require(std::isfinite(ta.k2) && std::isfinite(ta.theta_opt), what, "k2 and theta_opt must be finite");
  require(ta.k2 >= 0, what, "k2 must be >= 0");
  return TorqueGeneratorKing2006{make_torque_velocity_curve(tv, what), ta};
}

TorqueGeneratorAllen2010 make_torque_generator_allen2010(const TorqueVelocityParams& tv, const std::string& what) {
  return TorqueGeneratorAllen2010{make_torque_velocity_curve(tv, what)};
}

double tetanic_torque_yeadon2006(const TorqueVelocityCurve& tv, double omega) noexcept {
  return laws::tetanic_torque(tv, omega);
}

double tetanic_torque_slope_yeadon2006(const TorqueVelocityCurve& tv, double omega) noexcept {
  if (omega >= 0) {
    const double d = tv.p.omega_c + omega;
    return -tv.c / (d * d);
  }
  const double d = tv.omega_e - omega;
  return tv.e / (d * d);
}

double differential_activation_forrester2011(const TorqueVelocityParams& p, double omega) noexcept {
  return laws::differential_activation(p, omega);
}

double differential_activation_slope_forrester2011(const TorqueVelocityParams& p, double omega) noexcept {
  const double e = std::exp(-(omega - p.omega_1) / p.m);
  const double d = 1.0 + e;
  return (1.0 - p.a_min) * e / (p.m * d * d);
}

double torque_angle_king2006(const TorqueAngleParams& ta, double theta) noexcept {
  return laws::torque_angle(ta, theta);
}

double torque_velocity(const TorqueVelocityCurve& tv, double omega) noexcept { return laws::torque_velocity(tv, omega); }

double torque_velocity_slope(const TorqueVelocityCurve& tv, double omega) noexcept {
  return tetanic_torque_slope_yeadon2006(tv, omega) * differential_activation_forrester2011(tv.p, omega) +
         tetanic_torque_yeadon2006(tv, omega) * differential_activation_slope_forrester2011(tv.p, omega);
}

double torque_monoarticular_king2006(const TorqueGeneratorKing2006& g, double theta, double omega) noexcept {
  // eq 5.14: T = T_(4) T_theta a
  return torque_velocity(g.tv, omega) * torque_angle_king2006(g.ta, theta);
}

double torque_biarticular_lewis2011(const TorqueGeneratorKing2006& g, double r, double theta_p, double theta_s,
                                    double omega_p, double omega_s) noexcept {
  // combined component angle and velocity (§6.5.2)
  return torque_monoarticular_king2006(g, theta_p + r * theta_s, omega_p + r * omega_s);
}

double torque_mtp_allen2010(const TorqueGeneratorAllen2010& g, double omega) noexcept {
  return torque_velocity(g.tv, omega);
}

}  // namespace kanegen::biomech
