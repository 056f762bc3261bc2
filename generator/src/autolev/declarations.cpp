// Autolev listings: declarations (frames, bodies, points, scalars with their values, MASS,
// INERTIA); see semantics.h.
#include <fmt/format.h>

#include "autolev/semantics.h"

namespace kanegen::gen::autolev {

void StatementReader::declaration(const std::string& head, const Statement& s) {
  Parser p(s, l_.path, 1);
  if (head == "mass") return mass(p);
  if (head == "inertia") return inertia(p);
  if (head == "imaginary") l_.unsupported(l_.here, "IMAGINARY: complex numbers are not supported");
  if (one_of(head, {"constants", "constant", "variables", "variable", "motionvariables", "motionvariable", "specified"}))
    return scalars(head, p);
  frames_and_points(head, p);
}

void StatementReader::frames_and_points(const std::string& head, Parser& p) {
  for (auto& d : p.declared_names(false)) {
    Where w{d.line, d.column};
    if (d.primes) l_.error(w, fmt::format("'{}': a frame, body or point has no derivative", d.name));
    if (head == "newtonian") {
      l_.new_frame(d.name, PlaceKind::newtonian, w);
    } else if (head == "frames" || head == "frame") {
      l_.new_frame(d.name, PlaceKind::frame, w);
    } else if (head == "bodies" || head == "body") {
      int f = l_.new_frame(d.name, PlaceKind::body, w);
      l_.body_index[lower(d.name)] = static_cast<int>(l_.bodies.size());
      BodyInfo b;
      b.name = d.name;
      b.frame = f;
      b.at = w;
      l_.bodies.push_back(b);
    } else {
      if (Place* pl = l_.place(d.name)) l_.error(w, fmt::format("'{}' is declared twice", pl->name));
      int pt = l_.new_point(d.name, w);
      if (head == "particles" || head == "particle") {
        l_.places[lower(d.name)].kind = PlaceKind::particle;
        l_.body_index[lower(d.name)] = static_cast<int>(l_.bodies.size());
        BodyInfo b;
        b.name = d.name;
        b.frame = 0;
        b.point = pt;
        b.particle = true;
        b.at = w;
        l_.bodies.push_back(b);
      }
    }
  }
  p.expect_end();
}

double StatementReader::number(const Expr& e, const std::string& what) {
  ex v = ev_.scalar(e).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    l_.error(at(e), fmt::format("{} must be a number", what));
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// CONSTANTS g = 9.81: a parameter with that default; CONSTANTS a = 2*b: a named quantity
ex StatementReader::constant_value(const DeclaredName& d) {
  Scalar& s = *l_.scalar(d.name);
  ex v = ev_.scalar(*d.value);
  if (GiNaC::is_a<GiNaC::numeric>(v.evalf()) && GiNaC::ex_to<GiNaC::numeric>(v.evalf()).is_real()) {
    s.default_value = GiNaC::ex_to<GiNaC::numeric>(v.evalf()).to_double();
  } else {
    s.kind = ScalarKind::variable;
    s.assigned = true;
    s.value = v;
    s.assigned_at = {d.line, d.column};
  }
  return s.sym;
}

void StatementReader::scalars(const std::string& head, Parser& p) {
  bool motion = head.rfind("motion", 0) == 0;
  if (motion) p.accept("'");
  for (auto& d : p.declared_names(true)) {
    Where w{d.line, d.column};
    ScalarKind k = head == "specified"                ? ScalarKind::specified
                   : (motion || d.primes > 0)         ? ScalarKind::motion
                   : one_of(head, {"constants", "constant"}) ? ScalarKind::constant
                                                      : ScalarKind::variable;
    if (k == ScalarKind::constant && d.primes) l_.error(w, fmt::format("constant '{}' with a derivative", d.name));
    l_.declare_scalar(d.name, k, w, d.primes);
    if (!d.value) continue;
    if (k == ScalarKind::motion) l_.error(w, fmt::format("motion variable '{}' cannot be given a value here (use INPUT)", d.name));
    if (k == ScalarKind::constant) {
      constant_value(d);
      continue;
    }
    Scalar& s = *l_.scalar(d.name);
    s.assigned = true;
    s.value = ev_.scalar(*d.value);
    s.assigned_at = w;
    if (s.value.has(s.sym)) l_.error(w, fmt::format("'{}' is defined in terms of itself", d.name));
  }
  p.expect_end();
}

// MASS A = mA, B = mB = 10
void StatementReader::mass(Parser& p) {
  ev_.declare_unknown = true;
  do {
    Where w{p.peek().line, p.peek().column};
    std::string b = p.name("a body or particle");
    auto it = l_.body_index.find(lower(b));
    if (it == l_.body_index.end()) l_.error(w, fmt::format("MASS: '{}' is not a body or particle", b));
    p.expect("=", "the body in MASS");
    Expr e = p.expression();
    ex m;
    if (p.accept("=")) {
      if (e.kind != Expr::scalar || e.primes) l_.error(at(e), "MASS A = name = value: expected a name");
      if (!l_.scalar(e.text)) l_.declare_scalar(e.text, ScalarKind::constant, at(e));
      DeclaredName d{e.text, 0, p.expression(), e.line, e.column};
      m = constant_value(d);
    } else {
      m = ev_.scalar(e);
    }
    BodyInfo& body = l_.bodies[it->second];
    body.mass = m;
    body.has_mass = true;
    if (body.point < 0) l_.point_of(body.name + "o", w);
  } while (p.accept(","));
  p.expect_end("the masses");
}

// INERTIA B [(P or F)], I11, I22, I33 [, I12, I23, I31]; each value may be name = number
void StatementReader::inertia(Parser& p) {
  ev_.declare_unknown = true;
  Where w{p.peek().line, p.peek().column};
  std::string b = p.name("a body");
  auto it = l_.body_index.find(lower(b));
  if (it == l_.body_index.end() || l_.bodies[it->second].particle) l_.error(w, fmt::format("INERTIA: '{}' is not a body", b));
  BodyInfo& body = l_.bodies[it->second];
  std::string about;
  Where about_at;
  if (p.accept("(")) {
    about_at = {p.peek().line, p.peek().column};
    about = p.name("a point or frame");
    p.expect(")", "the point or frame of INERTIA");
  }
  std::vector<ex> vals;
  while (p.accept(",")) {
    Expr e = p.expression();
    if (p.accept("=")) {
      if (e.kind != Expr::scalar || e.primes) l_.error(at(e), "INERTIA: name = value expected");
      if (!l_.scalar(e.text)) l_.declare_scalar(e.text, ScalarKind::constant, at(e));
      vals.push_back(constant_value(DeclaredName{e.text, 0, p.expression(), e.line, e.column}));
    } else {
      vals.push_back(ev_.scalar(e));
    }
  }
  p.expect_end("the inertia values");
  if (vals.size() != 3 && vals.size() != 6) l_.error(w, "INERTIA: give I11, I22, I33 [, I12, I23, I31]");
  Mat3 I{{{vals[0], 0, 0}, {0, vals[1], 0}, {0, 0, vals[2]}}};
  if (vals.size() == 6) {
    I[0][1] = I[1][0] = vals[3];
    I[1][2] = I[2][1] = vals[4];
    I[2][0] = I[0][2] = vals[5];
  }
  if (!about.empty() && !(l_.is_point_name(about) && l_.point_of(about, about_at) == body.point))
    I = inertia_in_body_frame(body, I, about, about_at);
  body.inertia = {I[0][0], I[1][1], I[2][2], I[0][1], I[1][2], I[2][0]};
}

// INERTIA B(F): components in frame F, I_B = R_BF I_F R_FB. F may turn relative to B only where
// that leaves the components alone (a disc's inertia in its non-spinning frame): they are
// compared at seeded values of the motion variables and taken with the motion variables at 0
Mat3 StatementReader::inertia_in_body_frame(const BodyInfo& body, const Mat3& I, const std::string& about, Where at) {
  Place* f = l_.place(about);
  if (!f || f->frame < 0)
    l_.error(at, fmt::format("INERTIA {}({}): only the mass centre or a frame is supported in the parentheses", body.name, about));
  Mat3 R = l_.frames.dcm(body.frame, f->frame);
  GiNaC::exmap at_rest, seeded[2];
  int n = 0;
  for (auto& [k, s] : l_.scalars)
    if (s.kind == ScalarKind::motion) {
      at_rest[s.sym] = 0;
      seeded[0][s.sym] = 0.37 + 0.11 * n;
      seeded[1][s.sym] = -0.83 + 0.29 * n++;
    }
  Mat3 J;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      ex e = 0;
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) e += R[i][a] * I[a][c] * R[j][c];
      ex d = (e.subs(seeded[0]) - e.subs(seeded[1])).evalf();
      for (auto& [k, s] : l_.scalars)
        if (s.kind != ScalarKind::motion) d = d.subs(s.sym == 1.3 + 0.07 * s.seq).evalf();
      if (!GiNaC::is_a<GiNaC::numeric>(d) || std::abs(GiNaC::ex_to<GiNaC::numeric>(d).to_double()) > 1e-12)
        l_.error(at, fmt::format("INERTIA {}({}): the components in '{}' change as '{}' turns", body.name, about, about, body.name));
      J[i][j] = e.subs(at_rest);
    }
  return J;
}

}  // namespace kanegen::gen::autolev
