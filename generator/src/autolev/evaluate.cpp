// Autolev listings: expression values and functions (see evaluate.h).
#include "autolev/evaluate.h"

#include <functional>

#include <fmt/format.h>

#include "autolev/lexer.h"

namespace kanegen::gen::autolev {

std::vector<std::string> split_name(const std::string& n) {
  std::vector<std::string> out{""};
  for (char c : n) {
    if (c == '_') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

Value Evaluator::value(const Expr& e) {
  try {
    return evaluate(e);
  } catch (const AlgebraError& x) {
    l_.error(at(e), x.what());
  } catch (const GiNaC::pole_error&) {
    l_.error(at(e), "division by zero");
  } catch (const ModelError&) {
    throw;
  } catch (const std::exception&) {
    l_.error(at(e), "this expression cannot be evaluated (an undefined operation)");
  }
}

ex Evaluator::scalar(const Expr& e, const char* what) {
  Value v = value(e);
  if (v.is_vec) l_.error(at(e), fmt::format("expected {}, found a vector", what));
  return v.s;
}

Vec Evaluator::vector(const Expr& e, const char* what) {
  Value v = value(e);
  if (!v.is_vec) {
    if (v.s.is_zero()) return {};
    l_.error(at(e), fmt::format("expected {}, found a scalar", what));
  }
  return v.v;
}

std::string Evaluator::name(const Expr& e, const char* what) {
  if (e.kind != Expr::scalar || e.primes) l_.error(at(e), fmt::format("expected {}", what));
  return e.text;
}

void Evaluator::arity(const Expr& e, size_t lo, size_t hi) {
  if (e.args.size() < lo || e.args.size() > hi) {
    std::string n = lo == hi ? std::to_string(lo) : fmt::format("{} to {}", lo, hi);
    l_.error(at(e), fmt::format("{}() takes {} argument{}, found {}", e.text, n, hi == 1 ? "" : "s", e.args.size()));
  }
}

Value Evaluator::evaluate(const Expr& e) {
  switch (e.kind) {
    case Expr::number:
      return Value{false, decimal(e.text), {}};
    case Expr::scalar:
      return Value{false, scalar_named(e), {}};
    case Expr::vector:
      if (e.arrows > 1) l_.error(at(e), fmt::format("'{}>>': dyadics are not supported", e.text));
      return Value{true, 0, e.text.empty() ? Vec{} : vector_named(e)};
    case Expr::call:
      return call(e);
    case Expr::matrix:
      l_.error(at(e), "a matrix is not supported here (only as the whole right side of an assignment)");
    case Expr::index:
      l_.error(at(e), fmt::format("'{}[...]': matrix elements are not supported", e.text));
    case Expr::equation:
    case Expr::range:
      l_.error(at(e), fmt::format("'{}' is not supported here", e.kind == Expr::equation ? "=" : ":"));
    default:
      return arithmetic(e);
  }
}

Value Evaluator::arithmetic(const Expr& e) {
  if (e.kind == Expr::negate) {
    Value a = evaluate(e.args[0]);
    return a.is_vec ? Value{true, 0, scale(-1, a.v)} : Value{false, -a.s, {}};
  }
  Value a = evaluate(e.args[0]), b = evaluate(e.args[1]);
  switch (e.kind) {
    case Expr::add:
    case Expr::subtract: {
      if (e.kind == Expr::subtract) b = b.is_vec ? Value{true, 0, scale(-1, b.v)} : Value{false, -b.s, {}};
      if (a.is_vec != b.is_vec) {
        // 0 + vector: Autolev writes 0> as 0 sometimes
        if (!a.is_vec && a.s.is_zero()) return b;
        if (!b.is_vec && b.s.is_zero()) return a;
        l_.error(at(e), "adding a scalar and a vector");
      }
      return a.is_vec ? Value{true, 0, add(a.v, b.v)} : Value{false, a.s + b.s, {}};
    }
    case Expr::multiply:
      if (a.is_vec && b.is_vec) l_.error(at(e), "'*' of two vectors (use DOT or CROSS)");
      if (!a.is_vec && !b.is_vec) return Value{false, a.s * b.s, {}};
      return Value{true, 0, a.is_vec ? scale(b.s, a.v) : scale(a.s, b.v)};
    case Expr::divide:
      if (b.is_vec) l_.error(at(e), "division by a vector");
      if (b.s.is_zero()) l_.error(at(e), "division by zero");
      return a.is_vec ? Value{true, 0, scale(1 / b.s, a.v)} : Value{false, a.s / b.s, {}};
    case Expr::power:
      if (a.is_vec || b.is_vec) l_.error(at(e), "'^' of a vector");
      if (a.s.is_zero() && GiNaC::is_a<GiNaC::numeric>(b.s) && !GiNaC::ex_to<GiNaC::numeric>(b.s).is_positive())
        l_.error(at(e), "division by zero");
      // exact powers of numbers are computed exactly: keep them of a sensible size
      if (GiNaC::is_a<GiNaC::numeric>(b.s) && GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(b.s)) > 1000)
        l_.error(at(e), "an exponent larger than 1000");
      return Value{false, GiNaC::pow(a.s, b.s), {}};
    default:
      l_.error(at(e), "unexpected expression");
  }
}

ex Evaluator::scalar_named(const Expr& e) {
  std::string k = lower(e.text);
  if (k == "t") return e.primes == 0 ? ex(l_.t) : e.primes == 1 ? ex(1) : ex(0);
  if (k == "pi" && !l_.scalar(e.text)) {
    if (e.primes) return 0;
    return GiNaC::Pi;
  }
  Scalar* s = l_.scalar(e.text);
  if (!s) {
    if (l_.place(e.text)) l_.error(at(e), fmt::format("'{}' is a frame, body or point, not a scalar", e.text));
    auto parts = split_name(e.text);
    if (parts.size() == 2 && l_.place(parts[0]) && l_.place(parts[1]))
      l_.error(at(e), fmt::format("'{}': direction cosine matrices are not supported", e.text));
    if (l_.skipped.count(k)) l_.unsupported(at(e), fmt::format("'{}' is left out of the import", e.text));
    if (!declare_unknown) l_.error(at(e), fmt::format("'{}' is not declared", e.text));
    s = &l_.declare_scalar(e.text, ScalarKind::constant, at(e));
  }
  if (e.primes == 0) return s->sym;
  if (s->kind == ScalarKind::constant) return 0;
  if (s->kind != ScalarKind::motion) {
    // X' of a named quantity or input: its time derivative X_dt
    ex d = l_.derivative_variable(k);
    return e.primes == 1 ? d : l_.dt(d);
  }
  if (e.primes == 1) return s->d1;
  if (e.primes == 2) return s->d2;
  l_.error(at(e), fmt::format("'{}' with {} primes", e.text, e.primes));
}

// a vector name: named vectors, unit vectors (A1> .. A3>), p_, v_, a_, w_, alf_ vectors
Vec Evaluator::vector_named(const Expr& e) {
  const std::string& name = e.text;
  std::string k = lower(name);
  if (auto it = l_.named_vectors.find(k); it != l_.named_vectors.end()) return it->second;
  if (k.size() > 1 && k.back() >= '1' && k.back() <= '3') {
    Place* p = l_.place(name.substr(0, name.size() - 1));
    if (p && p->frame >= 0) return unit(p->frame, k.back() - '1');
  }
  auto parts = split_name(name);
  if (parts.size() >= 3) {
    std::string kind = lower(parts[0]);
    if (kind == "p") {
      auto [a, b] = two_places(name, true, at(e));
      return l_.position(a, b, at(e));
    }
    if (kind == "v" || kind == "a") {
      auto [p, f] = two_places(name, false, at(e));
      if (f != 0) l_.error(at(e), fmt::format("'{}>': only velocities in the newtonian frame are supported", name));
      auto& defs = kind == "v" ? l_.vel : l_.acc;
      auto it = defs.find(p);
      if (it == defs.end()) l_.error(at(e), fmt::format("'{}>' is used before it is defined", name));
      return it->second.v;
    }
    if (kind == "w" || kind == "alf") {
      auto [a, b] = two_frames(name, at(e));
      for (int f : {a, b})
        if (!l_.frames.oriented(f))
          l_.error(at(e), fmt::format("'{}>': '{}' has no orientation; kanegen derives angular velocities from the "
                                      "orientations (SIMPROT), a frame known only by its angular velocity is not "
                                      "supported", name, l_.frame_name(f)));
      if (kind == "w") return subtract(l_.angular_velocity(a), l_.angular_velocity(b));
      return subtract(l_.angular_acceleration(a), l_.angular_acceleration(b));
    }
  }
  l_.error(at(e), fmt::format("'{}>' is not a known vector", name));
}

namespace {
// the ways to read the names after the kind in p_A_B: (A, B) at each underscore
std::vector<std::pair<std::string, std::string>> name_pairs(const std::string& vector) {
  auto parts = split_name(vector);
  std::vector<std::pair<std::string, std::string>> out;
  for (size_t cut = 2; cut < parts.size(); ++cut) {
    std::string a, b;
    for (size_t k = 1; k < parts.size(); ++k) (k < cut ? a : b) += (k == 1 || k == cut ? "" : "_") + parts[k];
    out.push_back({a, b});
  }
  return out;
}
}  // namespace

std::pair<int, int> Evaluator::two_places(const std::string& vector, bool points, Where w) {
  for (auto& [a, b] : name_pairs(vector)) {
    if (!l_.is_point_name(a)) continue;
    if (points && l_.is_point_name(b)) return {l_.point_of(a, w), l_.point_of(b, w)};
    Place* pb = l_.place(b);
    if (!points && pb && pb->frame >= 0) return {l_.point_of(a, w), pb->frame};
  }
  l_.error(w, fmt::format("'{}>': {} not declared", vector, points ? "its two points are" : "its point and frame are"));
}

std::pair<int, int> Evaluator::two_frames(const std::string& vector, Where w) {
  for (auto& [a, b] : name_pairs(vector)) {
    Place* pa = l_.place(a);
    Place* pb = l_.place(b);
    if (pa && pb && pa->frame >= 0 && pb->frame >= 0) return {pa->frame, pb->frame};
  }
  l_.error(w, fmt::format("'{}>': its two frames are not declared", vector));
}

// ---- functions -----------------------------------------------------------------------------------
Value Evaluator::call(const Expr& e) {
  std::string f = lower(e.text);
  static const std::map<std::string, std::function<ex(const ex&)>> unary = {
      {"sin", [](const ex& x) { return GiNaC::sin(x); }},   {"cos", [](const ex& x) { return GiNaC::cos(x); }},
      {"tan", [](const ex& x) { return GiNaC::tan(x); }},   {"asin", [](const ex& x) { return GiNaC::asin(x); }},
      {"acos", [](const ex& x) { return GiNaC::acos(x); }}, {"atan", [](const ex& x) { return GiNaC::atan(x); }},
      {"sqrt", [](const ex& x) { return GiNaC::sqrt(x); }}, {"exp", [](const ex& x) { return GiNaC::exp(x); }},
      {"log", [](const ex& x) { return GiNaC::log(x); }},   {"abs", [](const ex& x) { return GiNaC::abs(x); }},
      {"sinh", [](const ex& x) { return GiNaC::sinh(x); }}, {"cosh", [](const ex& x) { return GiNaC::cosh(x); }},
      {"tanh", [](const ex& x) { return GiNaC::tanh(x); }}};
  if (auto it = unary.find(f); it != unary.end()) {
    arity(e, 1, 1);
    return Value{false, it->second(scalar(e.args[0])), {}};
  }
  if (f == "atan2") {
    arity(e, 2, 2);
    return Value{false, GiNaC::atan2(scalar(e.args[0]), scalar(e.args[1])), {}};
  }
  if (f == "explicit") {
    arity(e, 1, 1);
    return value(e.args[0]);
  }
  if (f == "fr" || f == "frstar") {
    arity(e, 0, 0);
    return Value{false, 0, {}};  // kanegen forms Fr + Fr* itself (see ZERO)
  }
  if (f == "vector") {
    // VECTOR(A, x, y, z): x A1> + y A2> + z A3>
    arity(e, 4, 4);
    int F = l_.frame_of(name(e.args[0], "a frame"), at(e.args[0]));
    V3 c{scalar(e.args[1]), scalar(e.args[2]), scalar(e.args[3])};
    return Value{true, 0, add(Vec{{F, c}}, {})};
  }
  if (f == "d") {
    // D(E, x): the partial derivative of E with respect to a constant or variable x
    arity(e, 2, 2);
    ex x = scalar(e.args[1]);
    if (!GiNaC::is_a<GiNaC::symbol>(x) || !l_.by_symbol.count(x) ||
        l_.scalars.at(l_.by_symbol.at(x)).kind == ScalarKind::motion)
      l_.unsupported(at(e), "D(E, x) is supported for x a constant or variable (not a motion variable: a linearisation)");
    return Value{false, scalar(e.args[0]).diff(GiNaC::ex_to<GiNaC::symbol>(x)), {}};
  }
  return kinematic_call(f, e);
}

Value Evaluator::kinematic_call(const std::string& f, const Expr& e) {
  if (f == "dot" || f == "cross") {
    arity(e, 2, 2);
    Vec a = vector(e.args[0]), b = vector(e.args[1]);
    if (f == "dot") return Value{false, l_.frames.dot(a, b), {}};
    return Value{true, 0, l_.frames.cross(a, b)};
  }
  if (f == "mag" || f == "unitvec") {
    arity(e, 1, 1);
    Vec a = vector(e.args[0]);
    ex m = GiNaC::sqrt(l_.frames.dot(a, a));
    if (f == "mag") return Value{false, m, {}};
    if (m.is_zero()) l_.error(at(e), "UNITVEC() of the zero vector");
    return Value{true, 0, scale(1 / m, a)};
  }
  if (f == "express") {
    arity(e, 2, 2);
    Vec a = vector(e.args[0]);
    int F = l_.frame_of(name(e.args[1], "a frame"), at(e.args[1]));
    return Value{true, 0, add(Vec{{F, l_.frames.in_frame(a, F)}}, {})};
  }
  if (f == "dt") {
    arity(e, 1, 2);
    Value v = value(e.args[0]);
    int F = e.args.size() == 2 ? l_.frame_of(name(e.args[1], "a frame"), at(e.args[1])) : 0;
    if (!v.is_vec) return Value{false, l_.dt(v.s), {}};
    return Value{true, 0, l_.dt(v.v, F)};
  }
  return mechanics_call(f, e);
}

Vec inertia_times(Listing& l, const BodyInfo& b, const Vec& w) {
  V3 wb = l.frames.in_frame(w, b.frame);
  const auto& I = b.inertia;  // xx yy zz xy yz zx
  V3 h{I[0] * wb[0] + I[3] * wb[1] + I[5] * wb[2], I[3] * wb[0] + I[1] * wb[1] + I[4] * wb[2],
       I[5] * wb[0] + I[4] * wb[1] + I[2] * wb[2]};
  return add(Vec{{b.frame, h}}, {});
}

ex kinetic_energy(Listing& l, const BodyInfo& b, Where at) {
  if (!b.has_mass) return 0;
  Vec v = l.velocity_of(b.point, at);
  ex ke = b.mass * l.frames.dot(v, v) / 2;
  if (!b.particle) {
    Vec w = l.angular_velocity(b.frame);
    ke += l.frames.dot(w, inertia_times(l, b, w)) / 2;
  }
  return ke;
}

Value Evaluator::mechanics_call(const std::string& f, const Expr& e) {
  if (f == "cm") {
    arity(e, 1, 1);
    int o = l_.point_of(name(e.args[0], "a point"), at(e.args[0]));
    Vec sum;
    ex m = 0;
    for (auto& b : l_.bodies) {
      if (!b.has_mass) continue;
      sum = add(sum, scale(b.mass, l_.position(o, b.point, at(e))));
      m += b.mass;
    }
    if (m.is_zero()) l_.error(at(e), "CM(): no body has a mass");
    return Value{true, 0, scale(1 / m, sum)};
  }
  if (f == "ke") {
    std::vector<int> which;
    for (const Expr& a : e.args) {
      std::string b = name(a, "a body or particle");
      auto it = l_.body_index.find(lower(b));
      if (it == l_.body_index.end()) l_.error(at(a), fmt::format("KE(): '{}' is not a body or particle", b));
      which.push_back(it->second);
    }
    if (which.empty())
      for (size_t k = 0; k < l_.bodies.size(); ++k) which.push_back(static_cast<int>(k));
    ex ke = 0;
    for (int k : which) ke += kinetic_energy(l_, l_.bodies[k], at(e));
    return Value{false, ke, {}};
  }
  if (f == "momentum") {
    arity(e, 1, 2);
    std::string kind = lower(name(e.args[0], "LINEAR or ANGULAR"));
    if (kind != "linear" && kind != "angular") l_.error(at(e.args[0]), "MOMENTUM(): LINEAR or ANGULAR");
    if (kind == "angular" && e.args.size() < 2) l_.error(at(e), "MOMENTUM(ANGULAR, P) needs the point P");
    int about = kind == "angular" ? l_.point_of(name(e.args[1], "a point"), at(e.args[1])) : -1;
    Vec out;
    for (auto& b : l_.bodies) {
      if (!b.has_mass) continue;
      Vec mv = scale(b.mass, l_.velocity_of(b.point, at(e)));
      if (kind == "linear") {
        out = add(out, mv);
        continue;
      }
      out = add(out, l_.frames.cross(l_.position(about, b.point, at(e)), mv));
      if (!b.particle) out = add(out, inertia_times(l_, b, l_.angular_velocity(b.frame)));
    }
    return Value{true, 0, out};
  }
  l_.unsupported(at(e), fmt::format("function '{}' is not supported", e.text));
}

}  // namespace kanegen::gen::autolev
