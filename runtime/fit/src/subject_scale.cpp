// kanegen fit: a subject-specific drop-jump scenario from a recording (subject_scale.h,
// docs/subject-scaling.md)
#include "kanegen/fit/subject_scale.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <toml++/toml.h>

#include "kanegen/atomic_file.h"
#include "kanegen/data/joint_angles.h"
#include "kanegen/data/joint_centres.h"
#include "kanegen/data/recording_io.h"
#include "kanegen/data/sagittal.h"
#include "kanegen/fit/overlay.h"
#include "kanegen/simulate/simulation.h"

namespace kanegen::fit {
namespace {

namespace fs = std::filesystem;
using data::Recording;
using Eigen::Vector2d;
using Eigen::Vector3d;

const data::SagittalFrame kFrame = data::opensim_sagittal_frame();  // OpenSim / OpenCap: X anterior, Y up

// the joint-centre tracks and sagittal angles of r, made when r has the markers only (the Davis
// hip's leg length over samples [first, last))
void ensure_joint_centres(Recording& r, std::size_t first, std::size_t last) {
  if (!r.has("ankle_jc_r.x")) {
    if (!r.has("r.ASIS.x"))
      throw ScaleError(fmt::format("recording {}: neither joint-centre tracks (ankle_jc_r.x, ...) nor the OpenCap "
                                   "markers they are made from (r.ASIS.x, ...)", r.name));
    data::OpenCapJointCentreOptions o;
    o.leg_length_m = data::leg_length_opencap(r, first, last);
    data::opencap_joint_centres(r, o);
  }
  if (!r.has("knee_flexion")) data::add_sagittal_angles(r, kFrame);
}

std::vector<Vector3d> track(const Recording& r, const std::string& base) {
  if (!r.has(base + ".x")) throw ScaleError(fmt::format("recording {}: no track {} ({}.x, .y, .z)", r.name, base, base));
  return data::point_track(r, base);
}

std::vector<Vector3d> midpoint_track(const Recording& r, const std::string& joint) {
  const auto a = track(r, joint + "_jc_r"), b = track(r, joint + "_jc_l");
  std::vector<Vector3d> m(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) m[i] = 0.5 * (a[i] + b[i]);
  return m;
}

// mean of |a[i] - b[i]| over samples [first, last) where both are finite
double mean_distance(const std::vector<Vector3d>& a, const std::vector<Vector3d>& b, std::size_t first, std::size_t last,
                     const std::string& what) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = first; i < last && i < a.size(); ++i)
    if (const double d = (a[i] - b[i]).norm(); std::isfinite(d)) sum += d, ++n;
  if (n == 0) throw ScaleError(fmt::format("{}: no sample with both points in the standing frames", what));
  return sum / static_cast<double>(n);
}

// the left/right mean of the distance between joints ja and jb
double side_distance(const Recording& r, const std::string& ja, const std::string& jb, std::size_t first, std::size_t last) {
  double sum = 0;
  for (const char* s : {"r", "l"})
    sum += mean_distance(track(r, ja + "_jc_" + s), track(r, jb + "_jc_" + s), first, last,
                         fmt::format("recording {}: {} - {} ({})", r.name, ja, jb, s));
  return sum / 2;
}

double mean_vertical(const std::vector<Vector3d>& p, std::size_t first, std::size_t last) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = first; i < last && i < p.size(); ++i)
    if (const double y = data::project_sagittal(p[i], kFrame).y(); std::isfinite(y)) sum += y, ++n;
  return n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

// the sole's height: given, else the mean CoP height of loaded plates (ground_force_<k>_py where
// _vy > 20 N), else NaN: unknown
double sole_height(const Recording& r, std::size_t first, std::size_t last, const ScaleOptions& o, std::string& how) {
  if (o.sole_height_m) {
    how = fmt::format("given: {} m", *o.sole_height_m);
    return *o.sole_height_m;
  }
  double sum = 0;
  std::size_t n = 0;
  for (int k = 1; k <= 9; ++k) {
    const std::string f = fmt::format("ground_force_{}_vy", k), p = fmt::format("ground_force_{}_py", k);
    if (!r.has(f) || !r.has(p)) continue;
    const auto &fv = r.channel(f).v, &pv = r.channel(p).v;
    for (std::size_t i = first; i < last && i < fv.size() && i < pv.size(); ++i)
      if (fv[i] > 20 && std::isfinite(pv[i])) sum += pv[i], ++n;
  }
  if (n > 0) {
    how = fmt::format("the plates' centre-of-pressure height under load (ground_force_*_py, {} samples)", n);
    return sum / static_cast<double>(n);
  }
  // no floor under the feet (standing on the box): the markers sit on the shoe at unknown heights
  // above the sole, so the ankle height is not measured
  how = "unknown: no plate under the feet and no sole height given; the ankle height is not measured (the rear "
        "foot keeps the base subject's shape, scaled with the foot length)";
  return std::numeric_limits<double>::quiet_NaN();
}

double need(const std::map<std::string, double>& p, const std::string& name) {
  const auto it = p.find(name);
  if (it == p.end()) throw ScaleError(fmt::format("the base model has no parameter '{}' (a drop-jump model is expected)", name));
  return it->second;
}

void check_length(double v, const char* what) {
  if (!std::isfinite(v) || v <= 0) throw ScaleError(fmt::format("subject length {} = {}: must be finite and positive", what, v));
}

// least-squares quadratic through (t[i] - t0, v[i]) for i in [first, last): its slope at t0
double rate_at(const std::vector<double>& t, const std::vector<double>& v, std::size_t first, std::size_t last, double t0,
               const std::string& what) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = first; i < last; ++i) {
    if (!std::isfinite(v[i])) throw ScaleError(fmt::format("{}: missing sample at t = {} s before touchdown", what, t[i]));
    const double s = t[i] - t0;
    const Eigen::Vector3d phi(1, s, s * s);
    a += phi * phi.transpose();
    b += phi * v[i];
  }
  return a.ldlt().solve(b)(1);
}

Vector2d unit(const Vector2d& from, const Vector2d& to) { return (to - from).normalized(); }
Vector2d rotated(const Vector2d& d, double angle) {
  return {std::cos(angle) * d.x() - std::sin(angle) * d.y(), std::sin(angle) * d.x() + std::cos(angle) * d.y()};
}

std::string number(double v) { return fmt::format("{}", v); }

// the parameters of the model file (its [[parameter]] values), its includes first
void read_model_parameters(const fs::path& file, std::map<std::string, double>& out, int depth) {
  if (depth > 16) throw ScaleError(fmt::format("{}: model includes nested too deep", file.string()));
  toml::table t;
  try {
    t = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw ScaleError(fmt::format("{}:{}:{}: {}", file.string(), e.source().begin.line, e.source().begin.column,
                                 e.description()));
  } catch (const std::exception& e) {
    throw ScaleError(fmt::format("{}: cannot read the model file: {}", file.string(), e.what()));
  }
  if (const toml::array* inc = t["include"].as_array())
    for (const toml::node& n : *inc)
      if (const auto s = n.value<std::string>()) read_model_parameters(file.parent_path() / *s, out, depth + 1);
  if (const toml::array* ps = t["parameter"].as_array())
    for (const toml::node& n : *ps) {
      const toml::table* p = n.as_table();
      if (!p) continue;
      const auto name = (*p)["name"].value<std::string>();
      const auto value = (*p)["value"].value<double>();
      if (name && value) out[*name] = *value;
    }
}

}  // namespace

SubjectLengths measure_standing(const Recording& input, bool static_trial, const ScaleOptions& o) {
  Recording r = input;
  const std::size_t n = r.has("C7.x") ? r.channel("C7.x").t.size()
                        : r.has("neck_jc.x") ? r.channel("neck_jc.x").t.size() : 0;
  if (n == 0) throw ScaleError(fmt::format("recording {}: no marker or joint-centre samples", r.name));
  const std::size_t first = 0, last = static_trial ? n : std::min(n, o.standing_samples);
  if (last == 0) throw ScaleError("standing frames: none (standing_samples = 0)");
  const std::vector<double>& t = r.has("C7.x") ? r.channel("C7.x").t : r.channel("neck_jc.x").t;
  if (!static_trial && r.events.count("touchdown") && t[last - 1] >= r.event("touchdown"))
    throw ScaleError(fmt::format("recording {}: the standing samples [0, {}) reach the touchdown at {} s; use a static "
                                 "trial or fewer samples", r.name, last, r.event("touchdown")));
  ensure_joint_centres(r, first, last);
  SubjectLengths L;
  L.standing = fmt::format("{} samples [{}, {}) ({})", r.name.empty() ? "recording" : r.name, first, last,
                           static_trial ? "static trial" : "before touchdown");
  L.heel_toe_m = side_distance(r, "heel", "toe", first, last);
  L.shank_m = side_distance(r, "knee", "ankle", first, last);
  L.thigh_m = side_distance(r, "hip", "knee", first, last);
  L.upper_arm_m = side_distance(r, "shoulder", "elbow", first, last);
  L.forearm_m = side_distance(r, "elbow", "wrist", first, last);
  const auto hip = midpoint_track(r, "hip"), shoulder = midpoint_track(r, "shoulder"), neck = track(r, "neck_jc");
  L.hip_neck_m = mean_distance(hip, neck, first, last, "hip - neck");
  L.hip_shoulder_m = mean_distance(hip, shoulder, first, last, "hip - shoulder");
  const double sole = sole_height(r, first, last, o, L.sole);
  L.ankle_height_m = 0.5 * (mean_vertical(track(r, "ankle_jc_r"), first, last) +
                            mean_vertical(track(r, "ankle_jc_l"), first, last)) - sole;
  return L;
}

std::map<std::string, double> scenario_model_parameters(const simulate::ScenarioFile& base) {
  std::map<std::string, double> p;
  read_model_parameters(simulate::scenario_model(base).file, p, 0);
  if (const simulate::Value* m = base.root().get("model"))
    for (const auto& [k, v] : m->fields)
      if (v.is_number()) p[k] = v.number;
  return p;
}

SubjectScale scale_subject(const simulate::ScenarioFile& base, const std::map<std::string, double>& p,
                           const SubjectLengths& L, const ScaleOptions& o) {
  if (!std::isfinite(o.mass_kg) || o.mass_kg <= 0)
    throw ScaleError(fmt::format("subject mass {} kg: must be finite and positive", o.mass_kg));
  if (!std::isfinite(o.strength_exponent)) throw ScaleError("strength exponent: must be finite");
  check_length(L.heel_toe_m, "heel-toe");
  if (std::isfinite(L.ankle_height_m)) check_length(L.ankle_height_m, "ankle height");
  check_length(L.shank_m, "shank");
  check_length(L.thigh_m, "thigh");
  check_length(L.hip_neck_m, "hip-neck");
  check_length(L.upper_arm_m, "upper arm");
  SubjectScale s;
  // the length ratios against the base subject's lengths
  const double theta = need(p, "thetarfoot");
  auto& lr = s.length_ratios;
  lr["foot"] = L.heel_toe_m / (need(p, "la") + need(p, "lc2"));
  lr["ankle_height"] = std::isfinite(L.ankle_height_m) ? L.ankle_height_m / (need(p, "lc1") * std::sin(theta)) : lr["foot"];
  lr["shank"] = L.shank_m / need(p, "le");
  lr["thigh"] = L.thigh_m / need(p, "lg");
  lr["trunk"] = L.hip_neck_m / (need(p, "li") + need(p, "lj"));
  lr["arm"] = L.upper_arm_m / need(p, "ll");
  // the mass ratio against the base model's total mass
  static const char* masses[] = {"ma", "mc", "me", "mg", "mi", "mj", "mk", "ml", "mr", "mew", "mgw", "mijw"};
  double total = 0;
  for (const char* m : masses) total += need(p, m);
  s.mass_ratio = o.mass_kg / total;
  s.strength_factor = std::pow(s.mass_ratio, o.strength_exponent);
  // lengths, mass-centre and sensor distances: x their segment's ratio
  static const std::pair<const char*, const char*> lengths[] = {
      {"la", "foot"},    {"lao", "foot"},   {"lc2", "foot"},   {"lco2", "foot"},  {"lc1", "ankle_height"},
      {"lco1", "ankle_height"}, {"lacc1", "ankle_height"},     {"le", "shank"},   {"leo", "shank"},
      {"lew", "shank"},  {"lewo", "shank"}, {"lacc2", "shank"}, {"lacc3", "shank"}, {"lg", "thigh"},
      {"lgo", "thigh"},  {"lgw", "thigh"},  {"lgwo", "thigh"}, {"lacc4", "thigh"}, {"li", "trunk"},
      {"lio", "trunk"},  {"lj", "trunk"},   {"ljo", "trunk"},  {"lacc5", "trunk"}, {"lk", "trunk"},
      {"lko", "trunk"},  {"lacc6", "trunk"}, {"shdist0", "trunk"}, {"shdist1", "trunk"},
      {"shdist2", "trunk"}, {"shdist3", "trunk"}, {"ll", "arm"}, {"llo", "arm"}, {"lr", "arm"}, {"lro", "arm"}};
  for (const auto& [name, seg] : lengths) s.model.emplace_back(name, need(p, name) * lr.at(seg));
  for (const char* m : masses) s.model.emplace_back(m, need(p, m) * s.mass_ratio);
  // inertias: x mass ratio x (length ratio)^2; the rear-foot triangle x foot ratio x ankle-height ratio
  static const std::pair<const char*, const char*> inertias[] = {
      {"ia", "foot"}, {"ie", "shank"}, {"iew", "shank"}, {"ig", "thigh"}, {"igw", "thigh"}, {"ii", "trunk"},
      {"ij", "trunk"}, {"iijw", "trunk"}, {"ik", "trunk"}, {"il", "arm"}, {"ir", "arm"}};
  s.model.emplace_back("ic", need(p, "ic") * s.mass_ratio * lr["foot"] * lr["ankle_height"]);
  for (const auto& [name, seg] : inertias) s.model.emplace_back(name, need(p, name) * s.mass_ratio * lr.at(seg) * lr.at(seg));
  // torque generators: T0, Tmax and the SEC stiffness x strength factor
  if (const simulate::Value* a = base.root().get("actuator"); a && a->is_array())
    for (const simulate::Value& e : a->items) {
      const std::string name = e.entry_name();
      if (name.empty()) continue;
      for (const char* key : {"t0", "tmax", "sec_stiffness"})
        if (const simulate::Value* v = e.get(key); v && v->is_number())
          s.actuators.emplace_back(fmt::format("actuator.{}.{}", name, key), v->number * s.strength_factor);
    }
  // the segment table
  std::map<std::string, double> scaled = p;
  for (const auto& [k, v] : s.model) scaled[k] = v;
  const auto row = [&](const char* name, std::vector<const char*> len, std::vector<const char*> mass) {
    SegmentRow r;
    r.name = name;
    for (const char* l : len) r.base_length_m += p.at(l), r.length_m += scaled.at(l);
    for (const char* m : mass) r.base_mass_kg += p.at(m), r.mass_kg += scaled.at(m);
    s.segments.push_back(r);
  };
  row("forefoot", {"la"}, {"ma"});
  row("rear foot", {"lc1"}, {"mc"});
  row("shank", {"le"}, {"me", "mew"});
  row("thigh", {"lg"}, {"mg", "mgw"});
  row("trunk", {"li", "lj"}, {"mi", "mj", "mijw"});
  row("head + neck", {"lk"}, {"mk"});
  row("upper arm", {"ll"}, {"ml"});
  row("forearm + hand", {"lr"}, {"mr"});
  return s;
}

TouchdownState touchdown_state(const Recording& input, const std::map<std::string, double>& q, const ScaleOptions& o) {
  Recording r = input;
  if (!r.events.count("touchdown"))
    throw ScaleError(fmt::format("recording {}: no touchdown event (the grf_events processing step writes it)", r.name));
  const std::size_t n_all = r.has("C7.x") ? r.channel("C7.x").t.size() : 0;
  ensure_joint_centres(r, 0, std::min(o.standing_samples, n_all ? n_all : o.standing_samples));
  TouchdownState td;
  td.t_s = r.event("touchdown");
  const std::vector<double>& t = r.channel("knee_flexion").t;
  std::size_t i = 0;
  while (i < t.size() && t[i] < td.t_s - 1e-9) ++i;
  if (i >= t.size()) throw ScaleError(fmt::format("recording {}: touchdown at {} s is after the last sample", r.name, td.t_s));
  const std::size_t nfit = o.rate_fit_samples;
  if (nfit < 3) throw ScaleError("rate fit: at least 3 samples");
  if (i < nfit)
    throw ScaleError(fmt::format("recording {}: touchdown at sample {}: fewer than {} samples before it for the rates",
                                 r.name, i, nfit));
  const std::size_t first = i - nfit, t0 = i;
  const double tt = t[t0];
  static const std::pair<const char*, const char*> joints[] = {{"hip", "hip_flexion"},           {"knee", "knee_flexion"},
                                                               {"ankle", "ankle_plantar_flexion"}, {"mtp", "mtp_angle"},
                                                               {"shoulder", "shoulder_flexion"}, {"elbow", "elbow_flexion"}};
  constexpr double deg = 180.0 / M_PI;
  for (const auto& [joint, channel] : joints) {
    const auto& c = r.channel(channel);
    if (!std::isfinite(c.v[t0])) throw ScaleError(fmt::format("recording {}: {} missing at touchdown", r.name, channel));
    td.angles_deg[joint] = c.v[t0] * deg;
    td.rates_deg_s[joint] = rate_at(c.t, c.v, first, t0, tt, r.name + ": " + channel) * deg;
  }
  const auto& trunk = r.channel("trunk_orientation");
  td.trunk_rad = trunk.v[t0];
  td.trunk_rate_rad_s = rate_at(trunk.t, trunk.v, first, t0, tt, r.name + ": trunk_orientation");
  // the whole-body CoM of the scaled segment model on the joint centres (sides averaged)
  const auto sag = [&](const std::string& joint) {
    const auto a = data::sagittal_track(r, joint + "_jc_r", kFrame), b = data::sagittal_track(r, joint + "_jc_l", kFrame);
    std::vector<Vector2d> m(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) m[k] = 0.5 * (a[k] + b[k]);
    return m;
  };
  const auto T = sag("toe"), M = sag("mtp"), A = sag("ankle"), K = sag("knee"), H = sag("hip"), S = sag("shoulder"),
             E = sag("elbow"), W = sag("wrist");
  const auto N = data::sagittal_track(r, "neck_jc", kFrame);
  const double theta = need(q, "thetarfoot"), akj = need(q, "AKJ");
  std::vector<double> cx(t.size(), std::nan("")), cy(t.size(), std::nan(""));
  double mtotal = 0;
  for (const char* m : {"ma", "mc", "me", "mg", "mi", "mj", "mk", "ml", "mr", "mew", "mgw", "mijw"}) mtotal += need(q, m);
  for (std::size_t k = first; k <= t0; ++k) {
    const Vector2d ua = unit(M[k], A[k]), trunk_dir = unit(H[k], N[k]), shank = unit(K[k], A[k]), thigh = unit(H[k], K[k]);
    Vector2d c = need(q, "ma") * (M[k] + need(q, "lao") * unit(M[k], T[k]));
    c += need(q, "mc") * (M[k] + 0.5 * ((need(q, "lc1") - need(q, "lco1")) * ua +
                                        (need(q, "lc2") - need(q, "lco2")) * rotated(ua, theta)));
    c += need(q, "me") * (K[k] + need(q, "leo") * shank) + need(q, "mew") * (K[k] + need(q, "lewo") * shank);
    c += need(q, "mg") * (H[k] + need(q, "lgo") * thigh) + need(q, "mgw") * (H[k] + need(q, "lgwo") * thigh);
    const double li = need(q, "li"), lj = need(q, "lj");
    c += need(q, "mi") * (H[k] + need(q, "lio") * trunk_dir) + need(q, "mj") * (H[k] + (li + need(q, "ljo")) * trunk_dir);
    c += need(q, "mijw") * (H[k] + need(q, "lijwopercent") * (li + lj) * trunk_dir);
    c += need(q, "mk") * (N[k] + need(q, "lko") * rotated(trunk_dir, -(M_PI - akj)));
    c += need(q, "ml") * (S[k] + need(q, "llo") * unit(S[k], E[k])) + need(q, "mr") * (E[k] + need(q, "lro") * unit(E[k], W[k]));
    cx[k] = c.x() / mtotal;
    cy[k] = c.y() / mtotal;
  }
  td.com_vx_m_s = rate_at(t, cx, first, t0, tt, r.name + ": segmental CoM");
  td.com_vy_m_s = rate_at(t, cy, first, t0, tt, r.name + ": segmental CoM");
  td.com_source = "the scaled segment model's mass centre placed on the joint centres (left and right averaged; the head "
                  "along the trunk line turned forward by pi - AKJ, there being no head markers)";
  return td;
}

std::string subject_scenario(const simulate::ScenarioFile& base, const std::string& include, const SubjectScale& s,
                             const TouchdownState& td, const SubjectLengths& L, const std::string& comment) {
  std::vector<std::string> assignments;
  for (const auto& [k, v] : s.model) assignments.push_back("model." + k + "=" + number(v));
  std::vector<std::pair<std::string, double>> values = s.actuators;
  std::vector<std::string> skipped;
  const auto put = [&](const std::string& name, double v) {
    if (base.find(name) && base.find(name)->is_number())
      values.emplace_back(name, v);
    else
      skipped.push_back(name);
  };
  put("initial.coordinates.q3", td.trunk_rad);
  put("initial.speeds.u3", td.trunk_rate_rad_s);
  for (const auto& [j, a] : td.angles_deg) put("initial.joint_angles_deg." + j, a);
  for (const auto& [j, w] : td.rates_deg_s) put("initial.joint_rates_deg_s." + j, w);
  put("initial.com_velocity.x", td.com_vx_m_s);
  put("initial.com_velocity.y", td.com_vy_m_s);
  std::string c = comment;
  c += fmt::format("\nstanding frames: {}; sole: {}", L.standing, L.sole);
  c += fmt::format("\nmass ratio {:.6f}, strength factor {:.6f} (T0, Tmax, SEC stiffness)", s.mass_ratio, s.strength_factor);
  c += fmt::format("\nmeasured (m): heel-toe {:.4f}, ankle height {:.4f}, shank {:.4f}, thigh {:.4f}, hip-neck {:.4f}, "
                   "hip-shoulder {:.4f}, upper arm {:.4f}, forearm (elbow-wrist) {:.4f}",
                   L.heel_toe_m, L.ankle_height_m, L.shank_m, L.thigh_m, L.hip_neck_m, L.hip_shoulder_m, L.upper_arm_m,
                   L.forearm_m);
  c += "\nsegment          base length  length   base mass  mass";
  for (const SegmentRow& r : s.segments)
    c += fmt::format("\n{:<16} {:>10.4f} {:>8.4f} {:>10.3f} {:>7.3f}", r.name, r.base_length_m, r.length_m, r.base_mass_kg,
                     r.mass_kg);
  c += fmt::format("\ntouchdown at {} s: CoM velocity from {}", td.t_s, td.com_source);
  if (!skipped.empty()) {
    c += "\nnot set (the base scenario has no such number):";
    for (const auto& n : skipped) c += " " + n;
  }
  return scenario_overlay(base, include, assignments, values, c);
}

std::map<std::string, double> osim_body_masses(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScaleError(fmt::format("{}: cannot read", path));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string x = ss.str();
  std::map<std::string, double> out;
  for (std::size_t at = x.find("<Body name=\""); at != std::string::npos; at = x.find("<Body name=\"", at + 1)) {
    const std::size_t q0 = at + 12, q1 = x.find('"', q0);
    const std::size_t end = x.find("</Body>", at);
    const std::size_t m = x.find("<mass>", at);
    if (q1 == std::string::npos || m == std::string::npos || (end != std::string::npos && m > end)) continue;
    const std::size_t m1 = x.find("</mass>", m);
    if (m1 == std::string::npos) continue;
    try {
      out[x.substr(q0, q1 - q0)] = std::stod(x.substr(m + 6, m1 - m - 6));
    } catch (const std::exception&) {
      throw ScaleError(fmt::format("{}: byte {}: <mass> of body {} is not a number", path, m, x.substr(q0, q1 - q0)));
    }
  }
  if (out.empty()) throw ScaleError(fmt::format("{}: no <Body> with a <mass>", path));
  return out;
}

ScaleRun write_subject_scenario(const std::string& base_path, const std::string& recording_dir,
                                const std::optional<std::string>& static_dir, const ScaleOptions& options_in,
                                const std::string& out) {
  const simulate::ScenarioFile base = simulate::ScenarioFile::load(base_path);
  const Recording trial = data::read_recording(recording_dir);
  ScaleOptions o = options_in;
  if (o.mass_kg == 0 && trial.subject.mass_kg) o.mass_kg = *trial.subject.mass_kg;
  ScaleRun run;
  if (static_dir) {
    const Recording st = data::read_recording(*static_dir);
    run.lengths = measure_standing(st, true, o);
  } else {
    run.lengths = measure_standing(trial, false, o);
  }
  const std::map<std::string, double> p = scenario_model_parameters(base);
  run.scale = scale_subject(base, p, run.lengths, o);
  std::map<std::string, double> scaled = p;
  for (const auto& [k, v] : run.scale.model) scaled[k] = v;
  run.touchdown = touchdown_state(trial, scaled, o);
  const fs::path dir = fs::absolute(fs::path(out)).parent_path().lexically_normal();
  const std::string include = fs::absolute(fs::path(base_path)).lexically_normal().lexically_relative(dir).generic_string();
  const std::string comment = fmt::format(
      "subject-specific drop jump: kanegen scale {} --recording {}{} --mass {} (docs/subject-scaling.md)\n"
      "rules: lengths x measured/base length; masses x mass ratio (shares and rigid/wobbling split kept);\n"
      "inertias x mass ratio x length ratio^2; torque generators' T0, Tmax, SEC stiffness x mass ratio^{:.4g};\n"
      "[initial] from the recording at its touchdown event",
      base_path, recording_dir, static_dir ? " --static " + *static_dir : std::string(), o.mass_kg, o.strength_exponent);
  run.text = subject_scenario(base, include, run.scale, run.touchdown, run.lengths, comment);
  write_file_atomically(out, run.text);
  return run;
}

}  // namespace kanegen::fit
