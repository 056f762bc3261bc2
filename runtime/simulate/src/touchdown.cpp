// touchdown initial conditions of the drop-jump simulation (thesis §7.4) and the standing reference.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "kanegen/simulate/drop_jump.h"

namespace kanegen::simulate {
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

double number(const toml::table& t, const char* table, const char* key, double fallback, const std::string& file) {
  const toml::node* n = t.at_path(std::string(table) + "." + key).node();
  if (!n) return fallback;
  if (auto v = n->value<double>()) return *v;
  const auto& s = n->source().begin;
  throw std::runtime_error(fmt::format("{}:{}:{}: {}.{} must be a number", file, s.line, s.column, table, key));
}

}  // namespace

TouchdownPosture load_touchdown(const std::string& path) {
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(fmt::format("{}:{}:{}: {}", path, e.source().begin.line, e.source().begin.column,
                                         e.description()));
  }
  if (t["format"].value_or(std::string()) != "kanegen.simulate.touchdown/1")
    throw std::runtime_error(fmt::format("{}: format must be \"kanegen.simulate.touchdown/1\"", path));
  TouchdownPosture p;
  p.source = path;
  p.orientation = number(t, "whole_body", "orientation_rad", p.orientation, path);
  p.orientation_rate = number(t, "whole_body", "orientation_rate_rad_s", p.orientation_rate, path);
  p.com_vx = number(t, "whole_body", "com_vx_m_s", p.com_vx, path);
  p.com_vy = number(t, "whole_body", "com_vy_m_s", p.com_vy, path);
  p.hip_flexion_deg = number(t, "joint_angles_deg", "hip_flexion", p.hip_flexion_deg, path);
  p.knee_flexion_deg = number(t, "joint_angles_deg", "knee_flexion", p.knee_flexion_deg, path);
  p.ankle_plantar_flexion_deg = number(t, "joint_angles_deg", "ankle_plantar_flexion", p.ankle_plantar_flexion_deg, path);
  p.shoulder_flexion_deg = number(t, "joint_angles_deg", "shoulder_flexion", p.shoulder_flexion_deg, path);
  p.elbow_flexion_deg = number(t, "joint_angles_deg", "elbow_flexion", p.elbow_flexion_deg, path);
  p.hip_flexion_rate_deg_s = number(t, "joint_rates_deg_s", "hip_flexion", 0, path);
  p.knee_flexion_rate_deg_s = number(t, "joint_rates_deg_s", "knee_flexion", 0, path);
  p.ankle_plantar_flexion_rate_deg_s = number(t, "joint_rates_deg_s", "ankle_plantar_flexion", 0, path);
  p.shoulder_flexion_rate_deg_s = number(t, "joint_rates_deg_s", "shoulder_flexion", 0, path);
  p.elbow_flexion_rate_deg_s = number(t, "joint_rates_deg_s", "elbow_flexion", 0, path);
  p.mtp_rate_deg_s = number(t, "joint_rates_deg_s", "mtp", 0, path);
  p.toe_clearance_m = number(t, "foot", "toe_clearance_m", p.toe_clearance_m, path);
  if (!(p.toe_clearance_m >= 0)) throw std::runtime_error(fmt::format("{}: foot.toe_clearance_m must be >= 0", path));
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
  set(m, s.q, "q23", td.ankle_plantar_flexion_deg * kDeg - kPi / 2 + thetarfoot, false);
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

}  // namespace kanegen::simulate
