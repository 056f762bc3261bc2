// Autolev listings: the end of the listing (see resolve.h).
#include "autolev/resolve.h"

#include <algorithm>
#include <random>

#include <fmt/format.h>

namespace kanegen::gen::autolev {
namespace {

std::vector<std::string> motion_in_declaration_order(const Listing& l) {
  std::vector<std::pair<int, std::string>> decl;
  for (auto& [k, s] : l.scalars)
    if (s.kind == ScalarKind::motion) decl.push_back({s.seq, k});
  std::sort(decl.begin(), decl.end());
  std::vector<std::string> out;
  for (auto& d : decl) out.push_back(d.second);
  return out;
}

// the motion variables (by key) whose values appear in e
std::set<std::string> speeds_in(const Listing& l, const ex& e) {
  std::set<ex, GiNaC::ex_is_less> syms;
  Listing::symbols_of(e, syms);
  std::set<std::string> out;
  for (auto& s : syms) {
    auto it = l.by_symbol.find(s);
    if (it != l.by_symbol.end() && l.scalars.at(it->second).kind == ScalarKind::motion &&
        s.is_equal(l.scalars.at(it->second).sym))
      out.insert(it->second);
  }
  return out;
}

// does anything the listing states use the motion variable (its value or derivatives)
bool used(Listing& l, const Scalar& s) {
  auto in = [&](const ex& e) { return e.has(s.sym) || e.has(s.d1) || e.has(s.d2); };
  auto in_vec = [&](const Vec& v) {
    for (auto& [f, c] : v)
      for (auto& x : c)
        if (in(x)) return true;
    return false;
  };
  for (int f = 1; f < l.frames.size(); ++f)
    if (l.frames.oriented(f) && in(l.frames.rotation_from_parent(f).second)) return true;
  for (auto& e : l.pos_edges)
    if (in_vec(e.v)) return true;
  for (auto* defs : {&l.vel, &l.acc})
    for (auto& [p, k] : *defs)
      if (in_vec(k.v)) return true;
  for (auto& ld : l.loads)
    if (in_vec(ld.v)) return true;
  for (auto& [k, x] : l.scalars)
    if (x.assigned && in(x.value)) return true;
  return in_vec(l.gravity);
}

// a coordinate without a kinematic equation (a second-order variable): its own speed u_X
void implicit_coordinate(Listing& l, const std::string& k) {
  Scalar& s = l.scalars.at(k);
  if (s.primes < 2)
    l.warn(s.at, fmt::format("motion variable '{}' has no kinematic equation: imported as a coordinate with q' = u_{}",
                             s.name, s.name));
  realsymbol u("u_" + s.name);
  l.implicit_speed[k] = u;
  l.implicit_dot.emplace(k, realsymbol(u.get_name() + "_dot"));
  l.coordinate[k] = u;
  l.speed_of[k] = u.get_name();
}

// each coordinate with a speed of its own: q' = u exactly first, the rest in declaration order
void pair_speeds(Listing& l, const std::set<std::string>& speeds) {
  std::set<std::string> taken;
  for (auto& k : l.order)
    for (auto& s : speeds)
      if (!l.speed_of.count(k) && l.coordinate[k].is_equal(l.scalars.at(s).sym)) {
        l.speed_of[k] = l.scalars.at(s).name;
        taken.insert(s);
      }
  std::vector<std::string> free_speeds, unpaired;
  for (auto& k : motion_in_declaration_order(l))
    if (speeds.count(k) && !taken.count(k)) free_speeds.push_back(k);
  for (auto& k : l.order)
    if (!l.speed_of.count(k)) unpaired.push_back(k);
  for (size_t i = 0; i < unpaired.size(); ++i) {
    const Scalar& q = l.scalars.at(unpaired[i]);
    Where at = q.at;
    for (auto& kin : l.kinematic)
      if (kin.var == unpaired[i]) at = kin.at;
    bool has_speed = false;
    for (auto& sp : speeds_in(l, l.coordinate[unpaired[i]])) has_speed = has_speed || speeds.count(sp);
    if (!has_speed) l.error(at, fmt::format("the kinematic equation of '{}' has no speed", q.name));
    if (i >= free_speeds.size()) l.error(at, fmt::format("more coordinates than speeds: '{}' has no speed of its own", q.name));
    l.speed_of[unpaired[i]] = l.scalars.at(free_speeds[i]).name;
  }
  if (free_speeds.size() > unpaired.size()) {
    const Scalar& u = l.scalars.at(free_speeds[unpaired.size()]);
    l.error(u.at, fmt::format("more speeds than coordinates: '{}' is in the kinematic equations but no coordinate "
                              "is left for it (constraints are not supported)", u.name));
  }
}

// coordinates: motion variables with a kinematic equation, or second-order ones; speeds: the
// motion variables the kinematic equations use that are not coordinates
void coordinates_and_speeds(Listing& l) {
  for (auto& k : l.kinematic) {
    if (l.coordinate.count(k.var))
      l.warn(k.at, fmt::format("a second kinematic equation for '{}': the last one is used", l.scalars.at(k.var).name));
    l.coordinate[k.var] = k.rhs;
  }
  std::set<std::string> speeds;
  for (auto& k : l.kinematic)
    for (auto& s : speeds_in(l, k.rhs))
      if (!l.coordinate.count(s)) speeds.insert(s);
  for (auto& k : motion_in_declaration_order(l)) {
    if (l.coordinate.count(k)) {
      l.order.push_back(k);
    } else if (!speeds.count(k) && !used(l, l.scalars.at(k))) {
      l.warn(l.scalars.at(k).at, fmt::format("motion variable '{}' is used nowhere: not imported", l.scalars.at(k).name));
    } else if (!speeds.count(k)) {
      implicit_coordinate(l, k);
      l.order.push_back(k);
    }
  }
  pair_speeds(l, speeds);
}

// q' -> G(q, u), q'' -> dG/dt, u' -> <u>_dot
void final_form(Listing& l) {
  for (auto& k : motion_in_declaration_order(l)) {
    if (l.coordinate.count(k)) continue;
    Scalar& s = l.scalars.at(k);
    realsymbol ud(s.name + "_dot");
    l.fin_map[s.d1] = ud;
    l.udot_of[k] = ud;
  }
  for (auto& [k, ud] : l.implicit_dot) l.fin_map[l.scalars.at(k).d2] = ud;
  for (auto& k : l.order) l.fin_map[l.scalars.at(k).d1] = l.coordinate[k];
  for (auto& k : l.order)
    if (!l.implicit_speed.count(k)) l.fin_map[l.scalars.at(k).d2] = l.fin(l.dt(l.coordinate[k]));
}

// every derivative variable X_dt = d/dt X; a never assigned variable is a parameter (X_dt = 0)
void derivative_variables(Listing& l) {
  for (size_t i = 0; i < l.dt_pending.size(); ++i) {
    const std::string k = l.dt_pending[i];
    Scalar& s = l.scalars.at(k);
    Scalar& d = l.scalars.at(lower(s.name + "_dt"));
    if (d.assigned) continue;  // X' = ... as written
    if (!s.assigned) {
      if (s.kind == ScalarKind::specified)
        l.error(s.at, fmt::format("the derivative of the specified input '{}' is used: kanegen inputs have none", s.name));
      d.value = 0;
    } else {
      try {
        d.value = l.dt(s.value);
      } catch (const AlgebraError& e) {
        l.error(s.assigned_at, e.what());
      }
    }
    d.assigned = true;
    d.assigned_at = s.assigned ? s.assigned_at : s.at;
  }
}

}  // namespace

// seeded random values of every free symbol
static GiNaC::exmap free_state(Listing& l, int seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(0.3, 1.2);
  GiNaC::exmap env;
  env[l.t] = d(rng);
  for (auto& [k, s] : l.scalars)
    if (!s.assigned) env[s.sym] = d(rng);
  for (auto* m : {&l.implicit_speed, &l.udot_of, &l.implicit_dot})
    for (auto& [k, u] : *m) env[u] = d(rng);
  return env;
}

// e at the values in env; the named quantities it uses are evaluated (and kept in env)
static double numeric_in(Listing& l, const ex& e, GiNaC::exmap& env) {
  std::function<ex(const ex&)> evaluate = [&](const ex& x) -> ex {
    std::set<ex, GiNaC::ex_is_less> syms;
    Listing::symbols_of(x, syms);
    for (const ex& s : syms) {
      if (env.count(s)) continue;
      auto it = l.by_symbol.find(s);
      if (it == l.by_symbol.end()) continue;
      Scalar& sc = l.scalars.at(it->second);
      if (sc.assigned && s.is_equal(sc.sym)) env[s] = evaluate(sc.value);
    }
    return x.subs(env).evalf();
  };
  ex v = evaluate(e);
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return std::nan("");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

double numeric_value(Listing& l, const ex& e, int seed) {
  auto it = l.numeric_states.find(seed);
  if (it == l.numeric_states.end()) it = l.numeric_states.emplace(seed, free_state(l, seed)).first;
  return numeric_in(l, e, it->second);
}

namespace {

bool same(Listing& l, const Vec& a, const Vec& b) {
  V3 x = l.frames.in_frame(l.fin(a), 0), y = l.frames.in_frame(l.fin(b), 0);
  for (int seed : {11, 12})
    for (int k = 0; k < 3; ++k) {
      double u = numeric_value(l, x[k], seed), w = numeric_value(l, y[k], seed);
      if (!(std::abs(u - w) <= 1e-9 * (1 + std::abs(u) + std::abs(w)))) return false;
    }
  return true;
}

// the relation tree from the root: shortest paths where a one-frame relation costs 1 and a longer
// one 100, so that points hang from their neighbours (p_p1_p3> = la*a1>) rather than from the
// root (p_o_p3> = p_o_p1> + p_p1_p3>)
void relation_tree(Listing& l) {
  size_t n = l.points.size();
  l.tree_parent.assign(n, -2);
  l.tree_vec.assign(n, {});
  std::vector<double> cost(n, 1e300);
  std::vector<bool> done(n, false);
  cost[l.root] = 0;
  l.tree_parent[l.root] = -1;
  for (;;) {
    int x = -1;
    for (size_t k = 0; k < n; ++k)
      if (!done[k] && cost[k] < 1e299 && (x < 0 || cost[k] < cost[x])) x = static_cast<int>(k);
    if (x < 0) break;
    done[x] = true;
    l.tree_order.push_back(x);
    for (const PosEdge& e : l.pos_edges) {
      int y = e.a == x ? e.b : e.b == x ? e.a : -1;
      if (y < 0 || done[y]) continue;
      double c = cost[x] + (e.v.size() <= 1 ? 1 : 100);
      if (c < cost[y]) {
        cost[y] = c;
        l.tree_parent[y] = x;
        l.tree_vec[y] = e.b == y ? e.v : scale(-1, e.v);
      }
    }
  }
}

// the coordinates a squared distance depends on (found by perturbing each one)
std::string dependencies(Listing& l, const ex& len2) {
  std::vector<std::string> deps;
  const GiNaC::exmap base = free_state(l, 21);
  GiNaC::exmap env0 = base;
  double l0 = numeric_in(l, len2, env0);
  for (auto& q : l.order) {
    GiNaC::exmap env = base;
    const realsymbol& qs = l.scalars.at(q).sym;
    env[qs] = env[qs] + 0.1;
    double l1 = numeric_in(l, len2, env);
    if (std::abs(l1 - l0) > 1e-12 * (1 + std::abs(l0))) deps.push_back(l.scalars.at(q).name);
  }
  return deps.empty() ? std::string("time") : fmt::format("{}", fmt::join(deps, ", "));
}

void classify_point(Listing& l, int p, const KinDef& k, const KinDef* acc);

// each point: exact kinematics (kanegen derives them), or as written, with a warning why
void classify_points(Listing& l) {
  if (l.points.empty()) return;
  if (l.root < 0) {
    l.root = 0;
    l.warn(l.points[0].at, fmt::format("no point has velocity 0>: '{}' is taken as fixed in '{}'", l.points[0].name,
                                      l.frame_name(0)));
    l.vel[0] = KinDef{{}, l.points[0].at, "explicit", -1};
  }
  if (!l.acc.count(l.root)) l.acc[l.root] = KinDef{{}, l.vel[l.root].at, "explicit", -1};
  relation_tree(l);
  l.exact.assign(l.points.size(), true);
  for (int p : l.tree_order) {
    if (p == l.root || l.points[p].from_cm) continue;
    auto vi = l.vel.find(p);
    if (vi == l.vel.end()) continue;  // never given: a problem only where the velocity is needed
    auto ai = l.acc.find(p);
    const KinDef& k = vi->second;
    try {
      classify_point(l, p, k, ai == l.acc.end() ? nullptr : &ai->second);
    } catch (const AlgebraError& e) {
      l.error(k.at, e.what());
    }
  }
}

void classify_point(Listing& l, int p, const KinDef& k, const KinDef* acc) {
  {
    Vec v_exact = l.dt(l.position(l.root, p, k.at), 0);
    bool v_ok = same(l, k.v, v_exact);
    bool a_ok = !acc || same(l, acc->v, l.dt(k.v, 0));
    if (v_ok && a_ok) return;
    l.exact[p] = false;
    if (!v_ok && k.how.rfind("v2pts", 0) == 0) {
      Vec rel = l.position(k.from, p, k.at);
      ex len2 = l.fin(l.frames.dot(rel, rel));
      l.warn(k.at, fmt::format("{}: the distance from '{}' to '{}' depends on {}; V2PTS/A2PTS ignore its rate, so the "
                               "velocity is not the derivative of the position: imported as written (explicit "
                               "velocity and acceleration)",
                               k.how, l.points[k.from].name, l.points[p].name, dependencies(l, len2)));
    } else if (!v_ok) {
      l.warn(k.at, fmt::format("the velocity of '{}' ({}) is not the time derivative of its position: imported as "
                               "written (explicit velocity and acceleration)", l.points[p].name, k.how));
    } else {
      l.warn(acc->at, fmt::format("the acceleration of '{}' is not the time derivative of its velocity: "
                                        "imported as written (explicit velocity and acceleration)", l.points[p].name));
    }
  }
}

void check_angular_velocities(Listing& l) {
  for (const auto& w : l.explicit_rates) try {
    Vec derived = w.w ? subtract(l.angular_velocity(w.a), l.angular_velocity(w.b))
                      : subtract(l.angular_acceleration(w.a), l.angular_acceleration(w.b));
    if (!same(l, w.v, derived))
      l.warn(w.at, fmt::format("{}_{}_{}> is not the rate of the SIMPROT angles; kanegen derives angular "
                               "velocities and accelerations from the orientations (this one is not used)",
                               w.w ? "w" : "alf", l.frame_name(w.a), l.frame_name(w.b)));
  } catch (const AlgebraError& e) {
    l.error(w.at, fmt::format("{}; kanegen derives angular velocities from the orientations (SIMPROT), a frame "
                              "known only by its angular velocity is not supported", e.what()));
  }
}

}  // namespace

// a frame with W_A_N> = 0> and no SIMPROT keeps its orientation in N: aligned with N
static void frames_at_rest(Listing& l) {
  for (const auto& w : l.explicit_rates)
    if (w.w && w.b == 0 && is_zero(w.v) && !l.frames.oriented(w.a)) {
      l.frames.rotate(0, w.a, 2, 0);
      l.note(w.at, fmt::format("'{}' does not turn in '{}' and has no SIMPROT: imported aligned with '{}'",
                               l.frame_name(w.a), l.frame_name(0), l.frame_name(0)));
    }
}

void resolve(Listing& l) {
  if (!l.has_newtonian) l.error({1, 1}, "the listing declares no NEWTONIAN frame");
  frames_at_rest(l);
  coordinates_and_speeds(l);
  final_form(l);
  derivative_variables(l);
  for (auto& [k, s] : l.scalars)
    if (s.assigned) s.value = l.fin(s.value);
  l.resolving = true;
  classify_points(l);
  check_angular_velocities(l);
}

}  // namespace kanegen::gen::autolev
