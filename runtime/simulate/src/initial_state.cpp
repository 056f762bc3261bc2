// kanegen simulate: the initial state of a scenario (thesis §7.4, generalised) and the standing
// reference of the jump height (§7.3.2).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "kanegen/simulate/simulation.h"

namespace kanegen::simulate {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// position/velocity outputs at (q, u); u' = 0 and r = 0 (those outputs depend on neither)
struct Outputs {
  const Model& m;
  const std::vector<double>& p;
  std::vector<double> y, zeros_u, zeros_r;
  Outputs(const Model& model, const std::vector<double>& par)
      : m(model), p(par), y(model.ny()), zeros_u(model.nu(), 0.0), zeros_r(model.nr(), 0.0) {}
  void run(const std::vector<double>& q, const std::vector<double>& u) {
    m.abi().outputs(0.0, q.data(), u.data(), zeros_u.data(), zeros_r.data(), p.data(), y.data());
  }
};

// q of joint j at anatomical angle a: a = sign q + offset
double joint_coordinate(const JointSpec& j, double a) { return (a - j.offset) / j.sign; }

void set_posture(const Simulation& s, const std::vector<std::pair<int, double>>& q,
                 const std::vector<std::pair<int, double>>& joint_angle, std::vector<double>& out) {
  for (const auto& [i, v] : q) out[i] = v;
  for (const auto& [j, a] : joint_angle) out[s.joints[j].q] = joint_coordinate(s.joints[j], a);
}

// the coordinate of `c.joint` that puts element c.element c.height above the ground element, ahead
// of it (anterior) or behind it: bracketed on a 0.5 deg grid over (-pi, pi] (the height has two roots per
// turn), then bisected
void solve_clearance(const Simulation& s, const InitialSpec::Clearance& c, std::vector<double>& q,
                     const std::vector<double>& u, Outputs& e) {
  const ContactElement& a = s.contacts[c.element];
  const ContactElement& g = s.contacts[s.initial.ground_element];
  const int iq = s.joints[c.joint].q;
  auto rise = [&](double x) {
    q[iq] = x;
    e.run(q, u);
    return e.y[a.outputs[1]] - e.y[g.outputs[1]] - c.height;
  };
  auto ahead = [&](double x) {
    q[iq] = x;
    e.run(q, u);
    return (e.y[a.outputs[0]] > e.y[g.outputs[0]]) == c.anterior;
  };
  constexpr int kGrid = 720;
  double lo = 0, hi = 0;
  bool found = false;
  double x0 = -kPi, f0 = rise(x0);
  for (int k = 1; k <= kGrid && !found; ++k) {
    const double x1 = -kPi + 2 * kPi * k / kGrid, f1 = rise(x1);
    if ((f0 <= 0) != (f1 <= 0) && ahead(0.5 * (x0 + x1))) {
      lo = x0;
      hi = x1;
      found = true;
    }
    x0 = x1;
    f0 = f1;
  }
  if (!found)
    throw ScenarioError(fmt::format("{}: initial state: no angle of joint '{}' puts '{}' {} m above '{}'", s.initial.at.str(),
                                    s.joints[c.joint].name, a.name, c.height, g.name));
  const bool lo_below = rise(lo) <= 0;
  for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((rise(mid) <= 0) == lo_below ? lo : hi) = mid;
  }
  rise(0.5 * (lo + hi));
  const JointSpec& j = s.joints[c.joint];
  const double angle = j.sign * q[iq] + j.offset;
  if (c.max_abs_angle > 0 && std::fabs(angle) > c.max_abs_angle)
    throw ScenarioError(fmt::format("{}: initial state: the touchdown posture puts joint '{}' at {:.0f} deg "
                                    "(more than {:.0f}) to clear '{}'", s.initial.at.str(), j.name, angle / kDeg,
                                    c.max_abs_angle / kDeg, a.name));
}

// the body moved so that the lowest of the ground elements is at the ground height (0: touching)
// and one element at a horizontal position
void place_on_ground(const Simulation& s, std::vector<double>& q, const std::vector<double>& u, Outputs& e) {
  const InitialSpec& in = s.initial;
  if (in.horizontal_element >= 0) {
    q[in.horizontal_coordinate] = 0.0;
    e.run(q, u);
    q[in.horizontal_coordinate] = in.horizontal_position - e.y[s.contacts[in.horizontal_element].outputs[0]];
  }
  q[in.vertical_coordinate] = 0.0;
  e.run(q, u);
  int lowest = in.ground_elements.front();
  for (int i : in.ground_elements)
    if (e.y[s.contacts[i].outputs[1]] < e.y[s.contacts[lowest].outputs[1]]) lowest = i;
  q[in.vertical_coordinate] = in.ground_height - e.y[s.contacts[lowest].outputs[1]];
  e.run(q, u);
  // the root coordinates translate the whole body (coefficient 1): checked
  if (std::fabs(e.y[s.contacts[lowest].outputs[1]] - in.ground_height) > 1e-9 ||
      (in.horizontal_element >= 0 &&
       std::fabs(e.y[s.contacts[in.horizontal_element].outputs[0]] - in.horizontal_position) > 1e-9))
    throw ScenarioError(fmt::format("{}: initial state: '{}' and '{}' do not translate the whole body",
                                    s.initial.at.str(), s.model->q_names()[in.vertical_coordinate],
                                    in.horizontal_coordinate >= 0 ? s.model->q_names()[in.horizontal_coordinate] : "-"));
  for (std::size_t i = 0; i < s.contacts.size(); ++i)
    if (e.y[s.contacts[i].outputs[1]] < -1e-12)
      throw ScenarioError(fmt::format("{}: initial state: the touchdown posture puts '{}' below ground ({:.4f} m)",
                                      s.initial.at.str(), s.contacts[i].name, e.y[s.contacts[i].outputs[1]]));
}

// the root speeds for the CoM velocity: the root translation moves the body rigidly, so it enters
// the CoM velocity with coefficient 1 (checked, with a few corrections where it is not)
void solve_com_velocity(const Simulation& s, const std::vector<double>& q, std::vector<double>& u, Outputs& e) {
  const InitialSpec& in = s.initial;
  for (int it = 0; it < 5; ++it) {
    e.run(q, u);
    const double d[2] = {in.com_target[0] - e.y[in.com_outputs[0]], in.com_target[1] - e.y[in.com_outputs[1]]};
    if (it > 0 && std::max(std::fabs(d[0]), std::fabs(d[1])) <= 1e-12) break;
    for (int k = 0; k < 2; ++k) u[in.com_speeds[k]] += d[k];
  }
  e.run(q, u);
  for (int k = 0; k < 2; ++k)
    if (std::fabs(e.y[in.com_outputs[k]] - in.com_target[k]) > 1e-9)
      throw ScenarioError(fmt::format("{}: initial state: the CoM velocity is not reached through '{}'", s.initial.at.str(),
                                      s.model->u_names()[in.com_speeds[k]]));
}

}  // namespace

ModelState initial_state(const Simulation& s) {
  const Model& m = *s.model;
  const InitialSpec& in = s.initial;
  ModelState st{std::vector<double>(m.nq(), 0.0), std::vector<double>(m.nu(), 0.0)};  // unstretched, at rest
  set_posture(s, in.q, in.joint_angle, st.q);
  Outputs e(m, s.p);
  for (const auto& c : in.clearances) solve_clearance(s, c, st.q, st.u, e);
  if (in.ground_element >= 0) place_on_ground(s, st.q, st.u, e);
  for (const auto& [i, v] : in.u) st.u[i] = v;
  for (const auto& [j, w] : in.joint_rate) st.u[s.joints[j].u] = w / s.joints[j].sign;
  if (in.com_velocity) solve_com_velocity(s, st.q, st.u, e);
  return st;
}

double standing_com_height(const Simulation& s) {
  const Model& m = *s.model;
  std::vector<double> q(m.nq(), 0.0), u(m.nu(), 0.0);
  set_posture(s, s.jump.standing_q, s.jump.standing_joint_angle, q);
  Outputs e(m, s.p);
  e.run(q, u);
  double low = HUGE_VAL;
  for (const ContactElement& c : s.contacts) low = std::min(low, e.y[c.outputs[1]]);
  return e.y[s.jump.com_height] - low;
}

}  // namespace kanegen::simulate
