// Kane's method over recursive kinematics with intermediate symbols.
#include "kanegen/gen/kane.h"

#include <fmt/format.h>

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

Vec3 zero3() { return {0, 0, 0}; }
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 scale(const ex& k, const Vec3& a) { return {k * a[0], k * a[1], k * a[2]}; }
ex dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 mul(const Mat3& R, const Vec3& v) {  // R v
  Vec3 o;
  for (int i = 0; i < 3; ++i) o[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
  return o;
}
Vec3 mul_t(const Mat3& R, const Vec3& v) {  // R^T v
  Vec3 o;
  for (int i = 0; i < 3; ++i) o[i] = R[0][i] * v[0] + R[1][i] * v[1] + R[2][i] * v[2];
  return o;
}
bool is_zero(const Vec3& v) { return v[0].is_zero() && v[1].is_zero() && v[2].is_zero(); }
Mat3 identity() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

// R_PC of a simple rotation: columns are C's unit vectors in P components
Mat3 simple_rotation(int axis, const ex& angle) {
  ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
  Mat3 R = identity();
  int a = (axis + 1) % 3, b = (axis + 2) % 3;
  R[a][a] = c;
  R[a][b] = -s;
  R[b][a] = s;
  R[b][b] = c;
  return R;
}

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
    equations_of_motion();
    outputs();
    eq_.kinematics = s_.qdot;
    return std::move(eq_);
  }

 private:
  // a named intermediate unless the expression is trivial
  ex define(const ex& e) {
    if (is_trivial(e)) return e;
    symbol z(fmt::format("z{}", eq_.intermediates.size()));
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
      for (size_t k = 0; k < nu_; ++k) {
        ex w = s_.qdot[i].diff(s_.u[k]);
        for (const auto& u : s_.u)
          if (w.has(u))
            throw ModelError(SourceLoc{s_.source, 0, 0},
                             fmt::format("qdot of coordinate '{}' is not linear in the speeds (it has '{}' times '{}')",
                                         s_.q_names[i], s_.u_names[k], u.get_name()));
        W_[i][k] = w;
      }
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
      if (is_zero(p.s)) {
        pk_[i] = b;
        continue;
      }
      PointKin k;
      k.r = define(add(b.r, mul(f.R, p.s)));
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

  // force f (newtonian components) at point p: F_r += f.v_r
  void apply_force(int p, const Vec3& f) {
    for (size_t r = 0; r < nu_; ++r) F_[r] += dot(f, pk_[p].v_r[r]);
  }
  void apply_torque(int frame, const Vec3& T_in_frame) {
    for (size_t r = 0; r < nu_; ++r) F_[r] += dot(T_in_frame, fk_[frame].w_r[r]);
  }
  Vec3 to_newtonian(int frame, const Vec3& v) { return frame == 0 ? v : mul(fk_[frame].R, v); }
  Vec3 to_frame(int frame, const Vec3& vN) { return frame == 0 ? vN : mul_t(fk_[frame].R, vN); }

  void equations_of_motion() {
    M_.assign(nu_ * nu_, 0);
    F_.assign(nu_, 0);
    // generalised inertia forces (and gravity) of each body
    for (const Body& b : s_.bodies) {
      const PointKin& c = pk_[b.mass_centre];
      const FrameKin& f = fk_[b.frame];
      Vec3 Iw = mul(b.inertia, f.w);
      Vec3 torque_star = define(add(mul(b.inertia, f.alpha0), cross(f.w, Iw)));  // I a0 + w x I w
      Vec3 force_star = define(sub(scale(b.mass, c.a0), scale(b.mass, s_.gravity)));  // m a0 - m g
      for (size_t r = 0; r < nu_; ++r) {
        F_[r] -= dot(force_star, c.v_r[r]) + dot(torque_star, f.w_r[r]);
        Vec3 Iwr = mul(b.inertia, f.w_r[r]);
        for (size_t q = 0; q <= r; ++q)
          M_[r * nu_ + q] += b.mass * dot(c.v_r[r], c.v_r[q]) + dot(Iwr, f.w_r[q]);
      }
    }
    // generalised active forces
    for (const Force& f : s_.forces) {
      Vec3 fN = define(to_newtonian(f.frame, f.vector));
      apply_force(f.point, fN);
      if (f.reaction >= 0) apply_force(f.reaction, scale(-1, fN));
    }
    for (const Torque& t : s_.torques) {
      Vec3 tN = to_newtonian(t.frame, t.vector);
      apply_torque(t.frame_on, define(to_frame(t.frame_on, tN)));
      if (t.reaction >= 0) apply_torque(t.reaction, define(scale(-1, to_frame(t.reaction, tN))));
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
      apply_force(sp.a, fa);
      apply_force(sp.b, scale(-1, fa));
    }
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
  ex total_mass() {
    ex m = 0;
    for (const Body& b : s_.bodies) m += b.mass;
    return m;
  }
  Vec3 com(int which) {  // 0 position, 1 velocity, 2 acceleration
    Vec3 sum = zero3();
    for (const Body& b : s_.bodies) {
      Vec3 x = which == 0 ? pk_[b.mass_centre].r : which == 1 ? pk_[b.mass_centre].v : acceleration(b.mass_centre);
      sum = add(sum, scale(b.mass, x));
    }
    return scale(1 / define(total_mass()), sum);
  }
  ex kinetic_energy() {
    ex ke = 0;
    for (const Body& b : s_.bodies) {
      const Vec3& w = fk_[b.frame].w;
      ke += b.mass * dot(pk_[b.mass_centre].v, pk_[b.mass_centre].v) + dot(w, mul(b.inertia, w));
    }
    return ke / 2;
  }
  ex gravity_energy() {
    ex pe = 0;
    for (const Body& b : s_.bodies) pe -= b.mass * dot(s_.gravity, pk_[b.mass_centre].r);
    return pe;
  }

  void outputs() {
    using K = Output::Kind;
    GiNaC::exmap known;
    bool has_ke = false, has_pe = false;
    for (const Output& o : s_.outputs) {
      Vec3 v = zero3();
      ex value;
      switch (o.kind) {
        case K::point_position: v = pk_[o.point].r; break;
        case K::point_velocity: v = pk_[o.point].v; break;
        case K::point_acceleration: v = acceleration(o.point); break;
        case K::angular_velocity: v = to_newtonian(o.frame_of, fk_[o.frame_of].w); break;
        case K::com_position: v = com(0); break;
        case K::com_velocity: v = com(1); break;
        case K::com_acceleration: v = com(2); break;
        case K::linear_momentum:
          for (const Body& b : s_.bodies) v = add(v, scale(b.mass, pk_[b.mass_centre].v));
          break;
        case K::angular_momentum: {
          Vec3 c = define(com(0));
          for (const Body& b : s_.bodies) {
            const PointKin& k = pk_[b.mass_centre];
            const FrameKin& f = fk_[b.frame];
            v = add(v, add(scale(b.mass, cross(sub(k.r, c), k.v)), mul(f.R, mul(b.inertia, f.w))));
          }
          break;
        }
        case K::kinetic_energy: value = kinetic_energy(); break;
        case K::gravity_energy: value = gravity_energy(); break;
        case K::expr: {
          if (o.expr.has(s_.kinetic_energy) && !has_ke) {
            known[s_.kinetic_energy] = define(kinetic_energy());
            has_ke = true;
          }
          if (o.expr.has(s_.gravity_energy) && !has_pe) {
            known[s_.gravity_energy] = define(gravity_energy());
            has_pe = true;
          }
          value = o.expr.subs(known);
          break;
        }
      }
      bool vector_kind = o.kind != K::expr && o.kind != K::kinetic_energy && o.kind != K::gravity_energy;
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
};

}  // namespace

Equations kanes_method(const System& system) { return KanesMethod(system).run(); }

}  // namespace kanegen::gen
