// the reference driver's touchdown initial conditions (thesis §7.4) and standing reference, for the
// thesis model's names.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include "legacy_drop_jump.h"

namespace kanegen::legacy {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct Eval {
  const Model& m;
  const std::vector<double>& p;
  std::vector<double> y, zeros_u, zeros_r;
  Eval(const Model& model, const std::vector<double>& par)
      : m(model), p(par), y(model.ny()), zeros_u(model.nu(), 0.0), zeros_r(model.nr(), 0.0) {}
  // position/velocity outputs at (q, u); u' = 0 and r = 0 (those outputs depend on neither)
  void run(const std::vector<double>& q, const std::vector<double>& u) {
    m.abi().outputs(0.0, q.data(), u.data(), zeros_u.data(), zeros_r.data(), p.data(), y.data());
  }
  double out(const char* n) const {
    const int i = m.output_index(n);
    if (i < 0) throw std::runtime_error(fmt::format("model '{}' has no output '{}'", m.name(), n));
    return y[i];
  }
};

void set(const Model& m, std::vector<double>& v, const char* name, double x, bool speed) {
  const int i = speed ? m.u_index(name) : m.q_index(name);
  if (i < 0) throw std::runtime_error(fmt::format("model '{}' has no coordinate '{}'", m.name(), name));
  v[i] = x;
}

double parameter(const Model& m, const std::vector<double>& p, const char* name) {
  const int i = m.parameter_index(name);
  if (i < 0) throw std::runtime_error(fmt::format("model '{}' has no parameter '{}'", m.name(), name));
  return p.at(i);
}

double number(const simulate::ScenarioFile& f, const std::string& name) {
  const simulate::Value* v = f.find(name);
  if (!v || !v->is_number()) throw std::runtime_error("touchdown_of: no number " + name);
  return v->number;
}

}  // namespace

TouchdownPosture touchdown_of(const simulate::ScenarioFile& f, const simulate::Simulation& sim,
                              bool scenario_arithmetic) {
  TouchdownPosture p;
  if (scenario_arithmetic) p.ankle_offset_rad = sim.joints[1].offset;
  p.orientation = number(f, "initial.coordinates.q3");
  p.orientation_rate = number(f, "initial.speeds.u3");
  p.com_vx = number(f, "initial.com_velocity.x");
  p.com_vy = number(f, "initial.com_velocity.y");
  p.hip_flexion_deg = number(f, "initial.joint_angles_deg.hip");
  p.knee_flexion_deg = number(f, "initial.joint_angles_deg.knee");
  p.ankle_plantar_flexion_deg = number(f, "initial.joint_angles_deg.ankle");
  p.shoulder_flexion_deg = number(f, "initial.joint_angles_deg.shoulder");
  p.elbow_flexion_deg = number(f, "initial.joint_angles_deg.elbow");
  p.hip_flexion_rate_deg_s = number(f, "initial.joint_rates_deg_s.hip");
  p.knee_flexion_rate_deg_s = number(f, "initial.joint_rates_deg_s.knee");
  p.ankle_plantar_flexion_rate_deg_s = number(f, "initial.joint_rates_deg_s.ankle");
  p.shoulder_flexion_rate_deg_s = number(f, "initial.joint_rates_deg_s.shoulder");
  p.elbow_flexion_rate_deg_s = number(f, "initial.joint_rates_deg_s.elbow");
  p.mtp_rate_deg_s = number(f, "initial.joint_rates_deg_s.mtp");
  p.toe_clearance_m = number(f, "initial.clearance.toe.height_m");
  return p;
}

ModelState touchdown_state(const Model& m, const std::vector<double>& p, const TouchdownPosture& td) {
  if (p.size() != static_cast<size_t>(m.np())) throw std::invalid_argument("touchdown_state: wrong parameter count");
  ModelState s{std::vector<double>(m.nq(), 0.0), std::vector<double>(m.nu(), 0.0)};  // springs unstretched, at rest
  const double thetarfoot = parameter(m, p, "thetarfoot");
  set(m, s.q, "q3", td.orientation, false);
  // model joint coordinates from the anatomical angles (docs/biomech.md "Passive torques"):
  // hip flexion = -q25, knee flexion = q24, ankle plantar flexion = q23 + pi/2 - thetarfoot,
  // shoulder flexion = q26, elbow flexion = q27
  set(m, s.q, "q25", -td.hip_flexion_deg * kDeg, false);
  set(m, s.q, "q24", td.knee_flexion_deg * kDeg, false);
  set(m, s.q, "q23",
      std::isfinite(td.ankle_offset_rad) ? td.ankle_plantar_flexion_deg * kDeg - td.ankle_offset_rad
                                         : td.ankle_plantar_flexion_deg * kDeg - kPi / 2 + thetarfoot,
      false);
  set(m, s.q, "q26", td.shoulder_flexion_deg * kDeg, false);
  set(m, s.q, "q27", td.elbow_flexion_deg * kDeg, false);
  Eval e(m, p);
  // MTP angle: toe `toe_clearance_m` above the MTP (the MTP is the first point of contact, §7.4)
  const int i22 = m.q_index("q22");
  if (i22 < 0) throw std::runtime_error("touchdown_state: no q22");
  auto rise = [&](double x) {
    s.q[i22] = x;
    e.run(s.q, s.u);
    return e.out("pop1_y") - e.out("pop3_y") - td.toe_clearance_m;
  };
  auto toe_anterior = [&](double x) {
    s.q[i22] = x;
    e.run(s.q, s.u);
    return e.out("pop1_x") > e.out("pop3_x");
  };
  // rise(x) has two roots per turn (forefoot pointing forward or back): bracket the one with the
  // toe anterior of the MTP on a grid over (-pi, pi], then bisect (q22 stays in (-pi, pi])
  constexpr int kGrid = 720;
  double lo = 0, hi = 0;
  bool found = false;
  double x0 = -kPi, f0 = rise(x0);
  for (int k = 1; k <= kGrid && !found; ++k) {
    const double x1 = -kPi + 2 * kPi * k / kGrid, f1 = rise(x1);
    if ((f0 <= 0) != (f1 <= 0) && toe_anterior(0.5 * (x0 + x1))) {
      lo = x0;
      hi = x1;
      found = true;
    }
    x0 = x1;
    f0 = f1;
  }
  if (!found)
    throw std::runtime_error(fmt::format("touchdown_state: no MTP angle puts the toe {} m above the MTP",
                                         td.toe_clearance_m));
  const bool lo_below = rise(lo) <= 0;
  for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((rise(mid) <= 0) == lo_below ? lo : hi) = mid;
  }
  const double x = 0.5 * (lo + hi);
  rise(x);
  // the forefoot at most 90 deg from the sole line (q22 = -thetarfoot: in line): beyond that the
  // posture has the rear foot past vertical, which no landing has
  const double toe_from_sole = x + thetarfoot;
  if (std::fabs(toe_from_sole) > kPi / 2)
    throw std::runtime_error(fmt::format(
        "touchdown posture (hip {:g}, knee {:g}, ankle {:g} deg) tilts the sole {:.0f} deg from the flat forefoot "
        "(more than 90)",
        td.hip_flexion_deg, td.knee_flexion_deg, td.ankle_plantar_flexion_deg, std::fabs(toe_from_sole) / kDeg));
  // toe at x = 0 (anterior), MTP at height 0
  set(m, s.q, "q1", 0.0, false);
  set(m, s.q, "q2", 0.0, false);
  e.run(s.q, s.u);
  set(m, s.q, "q2", -e.out("pop3_y"), false);
  e.run(s.q, s.u);
  if (e.out("pop5_y") < 0 || e.out("pop1_y") < -1e-12)
    throw std::runtime_error(fmt::format("touchdown posture puts the heel ({:.4f} m) or toe ({:.4f} m) below ground",
                                         e.out("pop5_y"), e.out("pop1_y")));
  // rates
  set(m, s.u, "u3", td.orientation_rate, true);
  set(m, s.u, "u25", -td.hip_flexion_rate_deg_s * kDeg, true);
  set(m, s.u, "u24", td.knee_flexion_rate_deg_s * kDeg, true);
  set(m, s.u, "u23", td.ankle_plantar_flexion_rate_deg_s * kDeg, true);
  set(m, s.u, "u26", td.shoulder_flexion_rate_deg_s * kDeg, true);
  set(m, s.u, "u27", td.elbow_flexion_rate_deg_s * kDeg, true);
  set(m, s.u, "u22", td.mtp_rate_deg_s * kDeg, true);
  // CoM velocity: the toe translation (u1, u2) moves the whole body rigidly, so it enters the CoM
  // velocity with coefficient 1
  e.run(s.q, s.u);
  set(m, s.u, "u1", td.com_vx - e.out("vocm_x"), true);
  set(m, s.u, "u2", td.com_vy - e.out("vocm_y"), true);
  e.run(s.q, s.u);
  if (std::fabs(e.out("vocm_x") - td.com_vx) > 1e-9 || std::fabs(e.out("vocm_y") - td.com_vy) > 1e-9)
    throw std::runtime_error("touchdown_state: CoM velocity not reproduced");
  return s;
}

double standing_com_height(const Model& m, const std::vector<double>& p) {
  std::vector<double> q(m.nq(), 0.0), u(m.nu(), 0.0);
  const double thetarfoot = parameter(m, p, "thetarfoot");
  set(m, q, "q3", kPi / 2, false);
  set(m, q, "q22", -thetarfoot, false);
  set(m, q, "q23", -kPi / 2 + thetarfoot, false);
  Eval e(m, p);
  e.run(q, u);
  const double low = std::min({e.out("pop1_y"), e.out("pop3_y"), e.out("pop5_y")});
  return e.out("poCM_y") - low;
}

}  // namespace kanegen::legacy
