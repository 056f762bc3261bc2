// Kane's method over recursive kinematics with intermediate symbols.
#include "kanegen/gen/kane.h"

#include <map>

#include <fmt/format.h>

#include "kanegen/gen/constraints.h"
#include "vec3.h"

namespace kanegen::gen {
namespace {

using GiNaC::ex;
using GiNaC::symbol;

bool is_trivial(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e)) return true;
  // c*x with a numeric c
  if (GiNaC::is_a<GiNaC::mul>(e) && e.nops() == 2)
    return (GiNaC::is_a<GiNaC::numeric>(e.op(0)) && GiNaC::is_a<GiNaC::symbol>(e.op(1))) ||
           (GiNaC::is_a<GiNaC::numeric>(e.op(1)) && GiNaC::is_a<GiNaC::symbol>(e.op(0)));
  return false;
}

using namespace vec3;  // zero3, add, sub, scale, dot, cross, mul, mul_t, is_zero, identity, simple_rotation

// kinematic state of a frame, vectors in its own components
struct FrameKin {
  Mat3 R;                 // R_NF
  std::vector<Vec3> w_r;  // partial angular velocities (nu)
  Vec3 w_t;               // rheonomic part
  Vec3 w;                 // angular velocity (level 1)
  Vec3 alpha0;            // velocity-only angular acceleration (level 2)
};

// kinematic state of a point, newtonian components
struct PointKin {
  Vec3 r;
  std::vector<Vec3> v_r;  // partial velocities (nu)
  Vec3 v_t, v, a0;
};

class KanesMethod {
 public:
  explicit KanesMethod(const System& s) : s_(s), nq_(s.q.size()), nu_(s.u.size()) {}

  Equations run() {
    split_kinematic_equations();
    frame_kinematics();
    point_kinematics();
    constraint_rows();
    equations_of_motion();
    outputs();
    eq_.kinematics = s_.qdot;
    return std::move(eq_);
  }

 private:
  // a named intermediate unless the expression is trivial
  ex define(const ex& e) {
    if (is_trivial(e)) return e;
    GiNaC::realsymbol z(fmt::format("z{}", eq_.intermediates.size()));
    eq_.intermediates.push_back({z, e});
    return z;
  }
  Vec3 define(const Vec3& v) { return {define(v[0]), define(v[1]), define(v[2])}; }

  // q' = W u + g, W and g of (q, t, p)
  void split_kinematic_equations() {
    W_.assign(nq_, std::vector<ex>(nu_, 0));
    g_.assign(nq_, 0);
    GiNaC::exmap zero_u;
    for (const auto& u : s_.u) zero_u[u] = 0;
    for (size_t i = 0; i < nq_; ++i) {
      // linearity in u was checked with the model's locations (build_system)
      for (size_t k = 0; k < nu_; ++k) W_[i][k] = s_.qdot[i].diff(s_.u[k]);
      g_[i] = s_.qdot[i].subs(zero_u);
    }
  }

  // d/dt of an expression of (q, t, p) without intermediates: sum_k r_k u_k + t
  struct Rate {
    std::vector<ex> r;
    ex t;
  };
  Rate rate(const ex& e) const {
    Rate out{std::vector<ex>(nu_, 0), e.diff(s_.t)};
    for (size_t i = 0; i < nq_; ++i) {
      if (!e.has(s_.q[i])) continue;
      ex d = e.diff(s_.q[i]);
      for (size_t k = 0; k < nu_; ++k)
        if (!W_[i][k].is_zero()) out.r[k] += d * W_[i][k];
      out.t += d * g_[i];
    }
    return out;
  }
  ex full(const Rate& x) const {
    ex e = x.t;
    for (size_t k = 0; k < nu_; ++k) e += x.r[k] * s_.u[k];
    return e;
  }
  // velocity-only part of the second derivative
  ex accel0(const Rate& x) const {
    ex e = full(rate(x.t));
    for (size_t k = 0; k < nu_; ++k)
      if (!x.r[k].is_zero()) e += full(rate(x.r[k])) * s_.u[k];
    return e;
  }
  bool is_static(const ex& e) const {
    if (e.has(s_.t)) return false;
    for (const auto& q : s_.q)
      if (e.has(q)) return false;
    return true;
  }

  void frame_kinematics() {
    fk_.resize(s_.frames.size());
    FrameKin& n = fk_[0];
    n.R = identity();
    n.w_r.assign(nu_, zero3());
    n.w_t = n.w = n.alpha0 = zero3();
    for (size_t f = 1; f < s_.frames.size(); ++f) {
      FrameKin cur = fk_[s_.frames[f].parent];
      for (const auto& rot : s_.frames[f].rotations) {
        if (rot.angle.is_zero()) continue;
        Mat3 Rpc = simple_rotation(rot.axis, rot.angle);
        Vec3 e = zero3();
        e[rot.axis] = 1;
        FrameKin next;
        // orientation in N
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            next.R[i][j] = define(cur.R[i][0] * Rpc[0][j] + cur.R[i][1] * Rpc[1][j] + cur.R[i][2] * Rpc[2][j]);
        // angular velocity: w_C = R_PC^T w_P + theta' e
        bool moving = !is_static(rot.angle);
        Rate th = moving ? rate(rot.angle) : Rate{std::vector<ex>(nu_, 0), 0};
        next.w_r.resize(nu_);
        for (size_t k = 0; k < nu_; ++k) next.w_r[k] = define(add(mul_t(Rpc, cur.w_r[k]), scale(th.r[k], e)));
        next.w_t = define(add(mul_t(Rpc, cur.w_t), scale(th.t, e)));
        Vec3 wp = mul_t(Rpc, cur.w);
        ex thdot = moving ? full(th) : ex(0);
        next.w = define(add(wp, scale(thdot, e)));
        // angular acceleration: a_C = R_PC^T a_P + theta''0 e + w_P x theta' e
        ex thdd = moving ? accel0(th) : ex(0);
        next.alpha0 = define(add(add(mul_t(Rpc, cur.alpha0), scale(thdd, e)), cross(wp, scale(thdot, e))));
        cur = std::move(next);
      }
      fk_[f] = std::move(cur);
    }
  }

  void point_kinematics() {
    pk_.resize(s_.points.size());
    PointKin& o = pk_[0];
    o.r = o.v_t = o.v = o.a0 = zero3();
    o.v_r.assign(nu_, zero3());
    for (size_t i = 1; i < s_.points.size(); ++i) {
      const Point& p = s_.points[i];
      const PointKin& b = pk_[p.base < 0 ? 0 : p.base];
      const FrameKin& f = fk_[p.frame];
      if (is_zero(p.s) && !p.explicit_kinematics) {
        pk_[i] = b;
        continue;
      }
      PointKin k;
      k.r = define(add(b.r, mul(f.R, p.s)));
      if (p.explicit_kinematics) {
        // as written: v_r = dv/du_r, v_t = v at u = 0, a0 = a at u' = 0
        GiNaC::exmap zero_u, zero_ud;
        for (const auto& u : s_.u) zero_u[u] = 0;
        for (const auto& ud : s_.udot) zero_ud[ud] = 0;
        k.v_r.resize(nu_);
        for (size_t r = 0; r < nu_; ++r)
          k.v_r[r] = define(Vec3{p.velocity[0].diff(s_.u[r]), p.velocity[1].diff(s_.u[r]), p.velocity[2].diff(s_.u[r])});
        k.v_t = define(Vec3{p.velocity[0].subs(zero_u), p.velocity[1].subs(zero_u), p.velocity[2].subs(zero_u)});
        k.v = define(p.velocity);
        k.a0 = define(Vec3{p.acceleration[0].subs(zero_ud), p.acceleration[1].subs(zero_ud),
                           p.acceleration[2].subs(zero_ud)});
        pk_[i] = std::move(k);
        continue;
      }
      // rates of the local components s(q, t)
      std::array<Rate, 3> sr;
      Vec3 sdot, sdd0;
      for (int c = 0; c < 3; ++c) {
        bool moving = !is_static(p.s[c]);
        sr[c] = moving ? rate(p.s[c]) : Rate{std::vector<ex>(nu_, 0), 0};
        sdot[c] = moving ? full(sr[c]) : ex(0);
        sdd0[c] = moving ? accel0(sr[c]) : ex(0);
      }
      // v = v_base + R (w x s + s')
      k.v_r.resize(nu_);
      for (size_t r = 0; r < nu_; ++r) {
        Vec3 local = add(cross(f.w_r[r], p.s), Vec3{sr[0].r[r], sr[1].r[r], sr[2].r[r]});
        k.v_r[r] = is_zero(local) ? b.v_r[r] : define(add(b.v_r[r], mul(f.R, local)));
      }
      k.v_t = define(add(b.v_t, mul(f.R, add(cross(f.w_t, p.s), Vec3{sr[0].t, sr[1].t, sr[2].t}))));
      k.v = define(add(b.v, mul(f.R, add(cross(f.w, p.s), sdot))));
      // a0 = a0_base + R (a0_w x s + w x (w x s) + 2 w x s' + s''0)
      Vec3 acc = add(add(cross(f.alpha0, p.s), cross(f.w, cross(f.w, p.s))), add(scale(2, cross(f.w, sdot)), sdd0));
      k.a0 = define(add(b.a0, mul(f.R, acc)));
      pk_[i] = std::move(k);
    }
  }

  // each constraint's rows (constraints.h): configuration ones with their rates, motion ones as
  // written, a rolling disc's contact point on the plane and its material velocity. A
  // configuration constraint's velocity row is f' + k f (k its stabilisation), so that a drift of
  // f in integration decays as f' = -k f; where f = 0 it is f' itself.
  static ex stabilisation(const Constraint& c) {
    return c.stabilisation == 0 ? ex(0) : ex(GiNaC::numeric(c.stabilisation));
  }
  void constraint_rows() {
    for (const Constraint& c : s_.constraints) {
      if (c.kind == Constraint::Kind::rolling) {
        const Body& b = s_.bodies[c.body];
        RollingContact k = rolling_contact(c, fk_[b.frame].R, fk_[b.frame].w, pk_[c.centre].r, pk_[c.centre].v);
        Vec3 v = define(k.velocity);
        int in_plane = 0;
        for (int axis = 0; axis < 3; ++axis)
          if (axis != c.normal_axis && in_plane < 2) eq_.velocity_constraints.push_back(v[axis]), ++in_plane;
        ex height = define(k.position[c.normal_axis]);
        if (c.speeds.size() == 3)
          eq_.velocity_constraints.push_back(v[c.normal_axis] + (c.coordinate >= 0 ? stabilisation(c) * height : ex(0)));
        if (c.coordinate >= 0) {
          eq_.configuration_constraints.push_back(height);
          eq_.dependent_coordinates.push_back(c.coordinate);
        }
      } else if (c.kind == Constraint::Kind::configuration) {
        eq_.configuration_constraints.push_back(c.expr);
        eq_.dependent_coordinates.push_back(c.coordinate);
        eq_.velocity_constraints.push_back(full(rate(c.expr)) + stabilisation(c) * c.expr);
      } else {
        eq_.velocity_constraints.push_back(c.expr);
      }
      for (int u : c.speeds) eq_.dependent_speeds.push_back(u);
    }
  }

  Vec3 to_newtonian(int frame, const Vec3& v) { return frame == 0 ? v : mul(fk_[frame].R, v); }
  Vec3 to_frame(int frame, const Vec3& vN) { return frame == 0 ? vN : mul_t(fk_[frame].R, vN); }

  // ---- mass matrix --------------------------------------------------------------------------
  // M_rs = sum_B m v_r.v_s + w_r.I.w_s. Where u_r and u_s do not enter the kinematics anywhere
  // in the subtree below a body frame F (the usual case for joint coordinates), every body in it
  // moves with F's partial twists, so its share is one product with F's composite inertia
  // (m, first moment h and inertia J about F's origin, newtonian components) -- the composite
  // rigid body idea, found from the kinematics rather than assumed, and exact in all cases:
  // elsewhere the bodies are summed one by one.
  struct Composite {
    bool done = false;
    ex m;
    Vec3 h;
    Mat3 J;
  };

  void classify_tree() {
    const size_t nf = s_.frames.size();
    body_of_frame_.assign(nf, -1);
    for (size_t b = 0; b < s_.bodies.size(); ++b) body_of_frame_[s_.bodies[b].frame] = static_cast<int>(b);
    children_.assign(nf, {});
    for (size_t f = 1; f < nf; ++f)
      if (body_of_frame_[f] >= 0) children_[s_.frames[f].parent].push_back(static_cast<int>(f));
    entry_.assign(nf, std::vector<bool>(nu_, false));
    regular_.assign(nf, true);
    auto enters = [&](const ex& e, std::vector<bool>& out) {
      if (is_static(e)) return;
      Rate x = rate(e);
      for (size_t r = 0; r < nu_; ++r)
        if (!x.r[r].is_zero()) out[r] = true;
    };
    for (size_t f = 1; f < nf; ++f) {
      if (body_of_frame_[f] < 0) continue;
      const Frame& fr = s_.frames[f];
      for (const auto& rot : fr.rotations) enters(rot.angle, entry_[f]);
      const Point& o = s_.points[fr.origin];
      for (const auto& c : o.s) enters(c, entry_[f]);
      // the joint point must be fixed in the parent frame
      const int parent_origin = s_.frames[fr.parent].origin;
      bool fixed_base = o.base == parent_origin || (o.base < 0 && fr.parent == 0);
      if (!fixed_base && o.base >= 0) {
        const Point& b = s_.points[o.base];
        fixed_base = b.frame == fr.parent && b.base == parent_origin && is_static(b.s[0]) && is_static(b.s[1]) &&
                     is_static(b.s[2]);
      }
      const Point& cm = s_.points[s_.bodies[body_of_frame_[f]].mass_centre];
      bool fixed_cm = cm.frame == static_cast<int>(f) && (cm.base == fr.origin || is_zero(cm.s)) &&
                      is_static(cm.s[0]) && is_static(cm.s[1]) && is_static(cm.s[2]);
      regular_[f] = o.frame == fr.parent && fixed_base && fixed_cm && !s_.bodies[body_of_frame_[f]].jointless &&
                    !cm.explicit_kinematics;
    }
    // body frames the composite passes reach (a body under a plain [[frame]] is summed on its own)
    reached_.assign(nf, false);
    std::vector<int> stack(children_[0].begin(), children_[0].end());
    while (!stack.empty()) {
      int f = stack.back();
      stack.pop_back();
      reached_[f] = true;
      for (int c : children_[f]) stack.push_back(c);
    }
    // below_[f][r]: u_r enters somewhere strictly below f; rigid_[f]: the whole subtree is regular
    below_.assign(nf, std::vector<bool>(nu_, false));
    rigid_.assign(nf, true);
    for (size_t f = nf; f-- > 1;) {
      if (body_of_frame_[f] < 0) continue;
      rigid_[f] = rigid_[f] && regular_[f];
      for (int c : children_[f]) {
        for (size_t r = 0; r < nu_; ++r) below_[f][r] = below_[f][r] || below_[c][r] || entry_[c][r];
        rigid_[f] = rigid_[f] && rigid_[c];
      }
    }
    composites_.assign(nf, Composite{});
    point_loads_.assign(nf, {});
    frame_loads_.assign(nf, {});
  }

  // composite inertia of the subtree of body frame f about its origin, newtonian components
  const Composite& composite(int f) {
    Composite& c = composites_[f];
    if (c.done) return c;
    const Body& b = s_.bodies[body_of_frame_[f]];
    const FrameKin& k = fk_[f];
    Vec3 d = define(mul(k.R, s_.points[b.mass_centre].s));  // mass centre from the origin
    ex m = b.mass;
    Vec3 h = scale(m, d);
    // own inertia: R I R^T + m (|d|^2 E - d d^T)
    Mat3 RI;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) RI[i][j] = k.R[i][0] * b.inertia[0][j] + k.R[i][1] * b.inertia[1][j] + k.R[i][2] * b.inertia[2][j];
    Mat3 J;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        J[i][j] = RI[i][0] * k.R[j][0] + RI[i][1] * k.R[j][1] + RI[i][2] * k.R[j][2] - m * d[i] * d[j];
        if (i == j) J[i][j] += m * dot(d, d);
      }
    // children, shifted from their origins to this one
    for (int ch : children_[f]) {
      const Composite& cc = composite(ch);
      Vec3 e = define(sub(pk_[s_.frames[ch].origin].r, pk_[s_.frames[f].origin].r));
      ex eh = dot(e, cc.h), ee = dot(e, e);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          J[i][j] += cc.J[i][j] - cc.m * e[i] * e[j] - e[i] * cc.h[j] - cc.h[i] * e[j];
          if (i == j) J[i][j] += cc.m * ee + 2 * eh;
        }
      h = add(h, add(cc.h, scale(cc.m, e)));
      m += cc.m;
    }
    c.m = define(m);
    c.h = define(h);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j) c.J[i][j] = c.J[j][i] = define(J[i][j]);
    c.done = true;
    return c;
  }

  // partial angular velocity of frame f, newtonian components (memoised)
  const Vec3& w_newtonian(int f, size_t r) {
    auto key = std::make_pair(f, r);
    auto it = w_n_.find(key);
    if (it != w_n_.end()) return it->second;
    return w_n_.emplace(key, define(to_newtonian(f, fk_[f].w_r[r]))).first->second;
  }

  // the composite inertia of f applied to its partial twist along u_q (memoised)
  const std::pair<Vec3, Vec3>& composite_times_twist(int f, size_t q) {
    auto key = std::make_pair(f, q);
    auto it = inertia_twist_.find(key);
    if (it != inertia_twist_.end()) return it->second;
    const Composite& c = composite(f);
    const Vec3& v = pk_[s_.frames[f].origin].v_r[q];
    const Vec3& w = w_newtonian(f, q);
    Vec3 kf = add(scale(c.m, v), cross(w, c.h));
    Vec3 kn = add(cross(c.h, v), mul(c.J, w));
    return inertia_twist_.emplace(key, std::make_pair(define(kf), define(kn))).first->second;
  }

  // sum over the bodies in the subtree of f of m v_r.v_s + w_r.I.w_s
  ex subtree_mass_product(int f, size_t r, size_t q) {
    const PointKin& o = pk_[s_.frames[f].origin];
    if (rigid_[f] && !below_[f][r] && !below_[f][q]) {
      const Vec3& vr = o.v_r[r];
      const Vec3& vq = o.v_r[q];
      const Vec3& wr0 = fk_[f].w_r[r];
      const Vec3& wq0 = fk_[f].w_r[q];
      if ((is_zero(vr) && is_zero(wr0)) || (is_zero(vq) && is_zero(wq0))) return 0;
      // t_r . I t_q, with I t_q = (m v_q + w_q x h, h x v_q + J w_q) formed once per (f, q)
      const auto& [kf, kn] = composite_times_twist(f, q);
      return dot(vr, kf) + dot(w_newtonian(f, r), kn);
    }
    const Body& b = s_.bodies[body_of_frame_[f]];
    const PointKin& cm = pk_[b.mass_centre];
    const FrameKin& k = fk_[f];
    ex sum = b.mass * dot(cm.v_r[r], cm.v_r[q]) + dot(mul(b.inertia, k.w_r[r]), k.w_r[q]);
    for (int ch : children_[f]) sum += subtree_mass_product(ch, r, q);
    return sum;
  }

  void mass_matrix_by_composites() {
    for (size_t r = 0; r < nu_; ++r)
      for (size_t q = 0; q <= r; ++q) {
        ex m = 0;
        for (int f : children_[0]) m += subtree_mass_product(f, r, q);
        for (const Body& b : s_.bodies)
          if (!reached_[b.frame]) {
            const FrameKin& k = fk_[b.frame];
            const PointKin& cm = pk_[b.mass_centre];
            m += b.mass * dot(cm.v_r[r], cm.v_r[q]) + dot(mul(b.inertia, k.w_r[r]), k.w_r[q]);
          }
        M_[r * nu_ + q] = m;
      }
  }

  // ---- forcing ------------------------------------------------------------------------------
  // F_r = sum over loads of f.v_r (forces) and T.w_r (torques). Loads at points fixed in a body
  // frame belong to that body; where u_r does not enter below a body frame F, the loads of its
  // whole subtree act through F's partial twist, as one wrench about F's origin (the backward pass
  // of recursive Newton-Euler). Other loads are applied one by one.
  struct PointLoad {
    int point;
    Vec3 f;  // newtonian components
  };
  struct FrameLoad {
    int frame;
    Vec3 t;  // frame components
  };

  // the body frame a point is fixed in, or -1
  int owner_frame(int p) const {
    for (size_t f = 1; f < s_.frames.size(); ++f)
      if (body_of_frame_[f] >= 0 && reached_[f] && s_.frames[f].origin == p) return static_cast<int>(f);
    const Point& P = s_.points[p];
    if (p == 0 || P.explicit_kinematics) return -1;
    if (is_zero(P.s)) return P.base >= 0 ? owner_frame(P.base) : -1;
    bool fixed = is_static(P.s[0]) && is_static(P.s[1]) && is_static(P.s[2]);
    if (fixed && body_of_frame_[P.frame] >= 0 && reached_[P.frame] && P.base == s_.frames[P.frame].origin)
      return P.frame;
    return -1;
  }
  void add_force(int p, const Vec3& f) {
    int owner = owner_frame(p);
    if (owner < 0) {
      for (size_t r = 0; r < nu_; ++r) F_[r] += dot(f, pk_[p].v_r[r]);  // not fixed in a body
    } else {
      point_loads_[owner].push_back({p, f});
    }
  }
  void add_torque(int frame, const Vec3& t) {
    if (frame > 0 && body_of_frame_[frame] >= 0 && reached_[frame]) {
      frame_loads_[frame].push_back({frame, t});
    } else {
      for (size_t r = 0; r < nu_; ++r) F_[r] += dot(t, fk_[frame].w_r[r]);
    }
  }

  // the loads of the subtree of body frame f as a wrench about its origin (newtonian components)
  const std::pair<Vec3, Vec3>& subtree_wrench(int f) {
    auto it = wrenches_.find(f);
    if (it != wrenches_.end()) return it->second;
    const Vec3& o = pk_[s_.frames[f].origin].r;
    Vec3 force = zero3(), moment = zero3();
    for (const PointLoad& l : point_loads_[f]) {
      force = add(force, l.f);
      moment = add(moment, cross(sub(pk_[l.point].r, o), l.f));
    }
    for (const FrameLoad& l : frame_loads_[f]) moment = add(moment, to_newtonian(l.frame, l.t));
    for (int ch : children_[f]) {
      const auto& [cf, cn] = subtree_wrench(ch);
      force = add(force, cf);
      moment = add(moment, add(cn, cross(sub(pk_[s_.frames[ch].origin].r, o), cf)));
    }
    return wrenches_.emplace(f, std::make_pair(define(force), define(moment))).first->second;
  }

  // generalised force of the loads in the subtree of f along u_r
  ex subtree_generalised_force(int f, size_t r) {
    const PointKin& o = pk_[s_.frames[f].origin];
    if (rigid_[f] && !below_[f][r]) {
      if (is_zero(o.v_r[r]) && is_zero(fk_[f].w_r[r])) return 0;
      const auto& [force, moment] = subtree_wrench(f);
      return dot(force, o.v_r[r]) + dot(moment, w_newtonian(f, r));
    }
    ex sum = 0;
    for (const PointLoad& l : point_loads_[f]) sum += dot(l.f, pk_[l.point].v_r[r]);
    for (const FrameLoad& l : frame_loads_[f]) sum += dot(l.t, fk_[l.frame].w_r[r]);
    for (int ch : children_[f]) sum += subtree_generalised_force(ch, r);
    return sum;
  }

  void forcing_by_composites() {
    for (size_t r = 0; r < nu_; ++r)
      for (int f : children_[0]) F_[r] += subtree_generalised_force(f, r);
  }

  void equations_of_motion() {
    M_.assign(nu_ * nu_, 0);
    F_.assign(nu_, 0);
    classify_tree();
    mass_matrix_by_composites();
    // loads: inertia forces (and gravity) of the bodies, then the active forces and torques
    for (const Body& b : s_.bodies) {
      const PointKin& c = pk_[b.mass_centre];
      const FrameKin& f = fk_[b.frame];
      Vec3 Iw = mul(b.inertia, f.w);
      Vec3 torque_star = define(add(mul(b.inertia, f.alpha0), cross(f.w, Iw)));  // I a0 + w x I w
      Vec3 force_star = define(sub(scale(b.mass, c.a0), scale(b.mass, s_.gravity)));  // m a0 - m g
      add_force(b.mass_centre, scale(-1, force_star));
      add_torque(b.frame, scale(-1, torque_star));
    }
    for (const Force& f : s_.forces) {
      Vec3 fN = define(to_newtonian(f.frame, f.vector));
      add_force(f.point, fN);
      if (f.reaction >= 0) add_force(f.reaction, scale(-1, fN));
    }
    for (const Torque& t : s_.torques) {
      Vec3 tN = to_newtonian(t.frame, t.vector);
      add_torque(t.frame_on, define(to_frame(t.frame_on, tN)));
      if (t.reaction >= 0) add_torque(t.reaction, define(scale(-1, to_frame(t.reaction, tN))));
    }
    for (const Spring& sp : s_.springs) {
      Vec3 d = sub(pk_[sp.a].r, pk_[sp.b].r), dd = sub(pk_[sp.a].v, pk_[sp.b].v);
      Vec3 fa;
      if (!sp.has_rest_length) {
        fa = sub(scale(-sp.stiffness, d), scale(sp.damping, dd));
      } else {
        ex L = define(GiNaC::sqrt(dot(d, d)));
        Vec3 e = define(scale(1 / L, d));
        ex tension = define(sp.stiffness * (L - sp.rest_length) + sp.damping * dot(e, dd));
        fa = scale(-tension, e);
      }
      fa = define(fa);
      add_force(sp.a, fa);
      add_force(sp.b, scale(-1, fa));
    }
    forcing_by_composites();
    // symmetric mass matrix from its lower triangle
    eq_.mass_matrix.assign(nu_ * nu_, 0);
    for (size_t r = 0; r < nu_; ++r)
      for (size_t q = 0; q <= r; ++q) {
        ex m = define(M_[r * nu_ + q]);
        eq_.mass_matrix[r * nu_ + q] = m;
        eq_.mass_matrix[q * nu_ + r] = m;
      }
    eq_.forcing.resize(nu_);
    for (size_t r = 0; r < nu_; ++r) eq_.forcing[r] = F_[r];
  }

  // ---- outputs -----------------------------------------------------------------------------
  Vec3 acceleration(int p) {
    Vec3 a = pk_[p].a0;
    for (size_t r = 0; r < nu_; ++r) a = add(a, scale(s_.udot[r], pk_[p].v_r[r]));
    return a;
  }
  // the bodies an output sums over
  std::vector<const Body*> bodies_of(const Output& o) const {
    if (o.bodies.empty()) return all_bodies();
    std::vector<const Body*> out;
    for (int b : o.bodies) out.push_back(&s_.bodies[b]);
    return out;
  }
  std::vector<const Body*> all_bodies() const {
    std::vector<const Body*> out;
    for (const Body& b : s_.bodies) out.push_back(&b);
    return out;
  }
  Vec3 com(const std::vector<const Body*>& bodies, int which) {  // 0 position, 1 velocity, 2 acceleration
    Vec3 sum = zero3();
    ex mass = 0;
    for (const Body* b : bodies) {
      int c = b->mass_centre;
      Vec3 x = which == 0 ? pk_[c].r : which == 1 ? pk_[c].v : acceleration(c);
      sum = add(sum, scale(b->mass, x));
      mass += b->mass;
    }
    return scale(1 / define(mass), sum);
  }
  ex kinetic_energy(const std::vector<const Body*>& bodies) {
    ex ke = 0;
    for (const Body* b : bodies) {
      const Vec3& w = fk_[b->frame].w;
      const Vec3& v = pk_[b->mass_centre].v;
      ke += b->mass * dot(v, v) + dot(w, mul(b->inertia, w));
    }
    return ke / 2;
  }
  ex gravity_energy(const std::vector<const Body*>& bodies) {
    ex pe = 0;
    for (const Body* b : bodies) pe -= b->mass * dot(s_.gravity, pk_[b->mass_centre].r);
    return pe;
  }
  // every [[spring]]: k (L - l0)^2 / 2, or k |r_a - r_b|^2 / 2 without a rest length; every
  // torsional spring's V
  ex elastic_energy() {
    ex v = 0;
    for (const Spring& sp : s_.springs) {
      Vec3 d = sub(pk_[sp.a].r, pk_[sp.b].r);
      ex stretch2 = sp.has_rest_length ? GiNaC::pow(GiNaC::sqrt(dot(d, d)) - sp.rest_length, 2) : dot(d, d);
      v += sp.stiffness * stretch2 / 2;
    }
    for (const TorsionalSpring& ts : s_.torsional_springs) v += ts.energy;
    return v;
  }
  ex kinetic_energy() { return kinetic_energy(all_bodies()); }
  ex gravity_energy() { return gravity_energy(all_bodies()); }
  // H about point `about` (-1: the bodies' mass centre): sum of m (r - r_about) x v + R I w
  Vec3 angular_momentum(const std::vector<const Body*>& bodies, int about) {
    Vec3 c = about >= 0 ? pk_[about].r : define(com(bodies, 0));
    Vec3 h = zero3();
    for (const Body* b : bodies) {
      const PointKin& k = pk_[b->mass_centre];
      const FrameKin& f = fk_[b->frame];
      h = add(h, add(scale(b->mass, cross(sub(k.r, c), k.v)), mul(f.R, mul(b->inertia, f.w))));
    }
    return h;
  }

  void outputs() {
    using K = Output::Kind;
    GiNaC::exmap known;
    bool has_ke = false, has_pe = false, has_ee = false;
    for (const Output& o : s_.outputs) {
      Vec3 v = zero3();
      ex value;
      switch (o.kind) {
        case K::point_position: v = pk_[o.point].r; break;
        case K::point_velocity: v = pk_[o.point].v; break;
        case K::point_acceleration: v = acceleration(o.point); break;
        case K::angular_velocity: v = to_newtonian(o.frame_of, fk_[o.frame_of].w); break;
        case K::com_position: v = com(bodies_of(o), 0); break;
        case K::com_velocity: v = com(bodies_of(o), 1); break;
        case K::com_acceleration: v = com(bodies_of(o), 2); break;
        case K::linear_momentum:
          for (const Body* b : bodies_of(o)) v = add(v, scale(b->mass, pk_[b->mass_centre].v));
          break;
        case K::angular_momentum: v = angular_momentum(bodies_of(o), o.about); break;
        case K::kinetic_energy: value = kinetic_energy(bodies_of(o)); break;
        case K::gravity_energy: value = gravity_energy(bodies_of(o)); break;
        case K::elastic_energy: value = elastic_energy(); break;
        case K::expr: {
          if (o.expr.has(s_.kinetic_energy) && !has_ke) {
            known[s_.kinetic_energy] = define(kinetic_energy());
            has_ke = true;
          }
          if (o.expr.has(s_.gravity_energy) && !has_pe) {
            known[s_.gravity_energy] = define(gravity_energy());
            has_pe = true;
          }
          if (o.expr.has(s_.elastic_energy) && !has_ee) {
            known[s_.elastic_energy] = define(elastic_energy());
            has_ee = true;
          }
          value = o.expr.subs(known);
          break;
        }
      }
      bool vector_kind = o.kind != K::expr && o.kind != K::kinetic_energy && o.kind != K::gravity_energy &&
                         o.kind != K::elastic_energy;
      if (vector_kind) value = to_frame(o.frame, v)[o.component];
      value = define(value);
      known[o.sym] = value;
      eq_.outputs.push_back(value);
    }
  }

  const System& s_;
  size_t nq_, nu_;
  std::vector<std::vector<ex>> W_;
  std::vector<ex> g_;
  std::vector<FrameKin> fk_;
  std::vector<PointKin> pk_;
  std::vector<ex> M_, F_;
  Equations eq_;
  std::vector<int> body_of_frame_;
  std::vector<std::vector<int>> children_;
  std::vector<std::vector<bool>> entry_, below_;
  std::vector<bool> regular_, rigid_, reached_;
  std::vector<Composite> composites_;
  std::map<std::pair<int, size_t>, Vec3> w_n_;
  std::map<std::pair<int, size_t>, std::pair<Vec3, Vec3>> inertia_twist_;
  std::vector<std::vector<PointLoad>> point_loads_;
  std::vector<std::vector<FrameLoad>> frame_loads_;
  std::map<int, std::pair<Vec3, Vec3>> wrenches_;
};

}  // namespace

Equations kanes_method(const System& system) { return KanesMethod(system).run(); }

}  // namespace kanegen::gen
