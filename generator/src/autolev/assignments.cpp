// Autolev listings: assignments to scalars, vectors (positions, velocities, rates, loads) and
// matrices; see semantics.h.
#include <algorithm>

#include <fmt/format.h>

#include "autolev/semantics.h"

namespace kanegen::gen::autolev {

void StatementReader::assignment(const Statement& s, size_t eq) {
  const Token& first = s.tokens[0];
  const std::string op = s.tokens[eq].text;
  Parser rhs_p(s, l_.path, eq + 1);
  if (rhs_p.at_end()) rhs_p.fail(fmt::format("expected a value after '{}'", op));
  if (first.kind != Token::name) l_.error(at(first), fmt::format("expected a name before '{}'", op));
  std::string head = lower(first.text);
  const Token& second = s.tokens[1];
  if (second.kind == Token::name && eq > 1) return unknown_command(s);  // CONSTANS g = 9.81
  if (second.is("[")) {
    if (head == "zero" && rhs_p.at_end() == false && lower(s.tokens[eq + 1].text) == "config") {
      l_.note(at(first), "ZERO[i] = CONFIG[j]: the configuration constraint appended to Kane's equations (for "
                         "Autolev's linearisation); kanegen holds it through the DEPENDENT rows, its rate");
      return;
    }
    if (head == "zero")
      l_.error(at(first), "ZERO[i] = ...: equations written by hand (constraints or extra equations) are not supported");
    l_.unsupported(at(first), fmt::format("'{}[...] = ...': matrix elements (such as a linearisation) are not supported", first.text));
  }
  Expr rhs = rhs_p.expression();
  rhs_p.expect_end("the expression");
  if (second.is(">")) {
    if (s.tokens[2].is(">")) l_.error(at(first), fmt::format("'{}>>': dyadics are not supported", first.text));
    if (eq != 2) l_.error(at(s.tokens[2]), fmt::format("unexpected {} before '{}'", describe(s.tokens[2]), op));
    return vector_assignment(first, op, rhs);
  }
  int primes = 0;
  for (size_t k = 1; k < eq; ++k) {
    if (!s.tokens[k].is("'")) l_.error(at(s.tokens[k]), fmt::format("unexpected {} before '{}'", describe(s.tokens[k]), op));
    ++primes;
  }
  if (head == "zero" && primes == 0) return zero_assignment(s, op, rhs);
  if (rhs.kind == Expr::matrix) {
    if (op != "=" && op != ":=") l_.error(at(s.tokens[eq]), fmt::format("'{}' of a matrix", op));
    return matrix_assignment(first, rhs);
  }
  scalar_assignment(first, primes, op, rhs);
}

// X = [a; b; c]: the elements are named quantities X_1, X_2, ... (X_i_j for more than one column)
void StatementReader::matrix_assignment(const Token& name, const Expr& rhs) {
  size_t cols = rhs.args.size() / rhs.rows;
  std::vector<std::string> elements;
  for (size_t k = 0; k < rhs.args.size(); ++k) {
    std::string el = rhs.rows == 1 || cols == 1 ? fmt::format("{}_{}", name.text, k + 1)
                                                : fmt::format("{}_{}_{}", name.text, k / cols + 1, k % cols + 1);
    Token t = name;
    t.text = el;
    scalar_assignment(t, 0, "=", rhs.args[k]);
    elements.push_back(el);
  }
  matrices_[lower(name.text)] = elements;
}

void StatementReader::scalar_assignment(const Token& nt, int primes, const std::string& op, const Expr& rhs) {
  const std::string& name = nt.text;
  Where w = at(nt);
  Value v = ev_.value(rhs);
  if (v.is_vec) l_.error(w, fmt::format("'{}' is a scalar name but gets a vector (write '{}>')", name, name));
  Scalar* s = l_.scalar(name);
  if (primes == 1 && s && (s->kind == ScalarKind::variable || s->kind == ScalarKind::specified) && op == "=") {
    // STRETCH' = ...: the derivative of a named quantity, as written
    ex d = l_.derivative_variable(lower(name));
    Scalar& ds = l_.scalars.at(l_.by_symbol.at(d));
    ds.value = v.s;
    ds.assigned = true;
    ds.assigned_at = w;
    return;
  }
  if (primes >= 1) {
    if (!s || s->kind != ScalarKind::motion) l_.error(w, fmt::format("{}' = ...: '{}' is not a motion variable", name, name));
    if (primes > 1 || op != "=") l_.error(w, fmt::format("only {}' = ... is supported for a kinematic equation", name));
    l_.kinematic.push_back({lower(name), v.s, w});
    return;
  }
  if (s && s->kind == ScalarKind::motion) {
    // OMEGA = THETA': THETA' = OMEGA
    for (auto& [k, sc] : l_.scalars)
      if (sc.kind == ScalarKind::motion && v.s.is_equal(sc.d1) && op == "=") {
        l_.kinematic.push_back({k, s->sym, w});
        return;
      }
    l_.error(w, fmt::format("'{}' is a motion variable: it cannot be assigned an expression", name));
  }
  if (!s) s = &l_.declare_scalar(name, ScalarKind::variable, w);
  if (op != "=" && op != ":=") {
    if (!s->assigned) l_.error(w, fmt::format("'{}' {} ...: '{}' has no value yet", name, op, name));
    ex old = s->value;
    v.s = op == "+=" ? old + v.s : op == "-=" ? old - v.s : op == "*=" ? old * v.s : old / v.s;
  } else if (s->kind == ScalarKind::constant) {
    l_.warn(w, fmt::format("'{}' is declared a constant but assigned an expression: imported as a variable", name));
  } else if (s->assigned) {
    l_.warn(w, fmt::format("'{}' is assigned again (first at line {}); the last value is used", name, s->assigned_at.line));
  }
  if (s->kind != ScalarKind::specified) s->kind = ScalarKind::variable;
  s->assigned = true;
  s->value = v.s;
  s->assigned_at = w;
  if (s->value.has(s->sym)) l_.error(w, fmt::format("'{}' is defined in terms of itself", name));
}

// P_A_B>, V_P_N>, A_P_N>, W_A_B>, ALF_A_B>, FORCE_P>, TORQUE_B>, or a named vector
void StatementReader::vector_assignment(const Token& nt, const std::string& op, const Expr& rhs) {
  const std::string& name = nt.text;
  Where w = at(nt);
  Vec val = ev_.vector(rhs, fmt::format("a vector for '{}>'", name).c_str());
  auto parts = split_name(name);
  std::string kind = lower(parts[0]);
  bool kinematic = parts.size() >= 3 && one_of(kind, {"p", "v", "a", "w", "alf"});
  if (kinematic && op != "=" && op != ":=") l_.error(w, fmt::format("'{}> {} ...' is not supported (only '=')", name, op));
  if (kinematic && kind == "p") return position_assignment(name, w, val, rhs);
  if (kinematic && (kind == "v" || kind == "a")) return motion_assignment(name, kind == "v", w, val);
  if (kinematic) {
    auto [a, b] = ev_.two_frames(name, w);
    l_.explicit_rates.push_back({kind == "w", a, b, val, w});
    return;
  }
  if (parts.size() == 2 && (kind == "force" || kind == "torque")) return load_assignment(parts[1], kind == "torque", op, w, val);
  std::string k = lower(name);
  if (op == "+=" || op == "-=") {
    auto it = l_.named_vectors.find(k);
    if (it == l_.named_vectors.end()) l_.error(w, fmt::format("'{}>' {} ...: '{}>' has no value yet", name, op, name));
    val = op == "+=" ? add(it->second, val) : subtract(it->second, val);
  } else if (op != "=" && op != ":=") {
    l_.error(w, fmt::format("'{}> {} ...' is not supported", name, op));
  }
  l_.named_vectors[k] = val;
}

void StatementReader::position_assignment(const std::string& name, Where w, const Vec& val, const Expr& rhs) {
  auto [a, b] = ev_.two_places(name, true, w);
  if (a == b) l_.error(w, fmt::format("'{}>': the position of a point from itself", name));
  if (rhs.kind == Expr::call && lower(rhs.text) == "cm") l_.points[b].from_cm = true;
  l_.pos_edges.push_back({a, b, val});
}

void StatementReader::motion_assignment(const std::string& name, bool velocity, Where w, const Vec& val) {
  auto [p, f] = ev_.two_places(name, false, w);
  if (f != 0) l_.error(w, fmt::format("'{}>': only velocities in the newtonian frame are supported", name));
  if (velocity && val.empty() && l_.root < 0) l_.root = p;
  auto& defs = velocity ? l_.vel : l_.acc;
  if (defs.count(p) && defs[p].how != "the newtonian origin")
    l_.warn(w, fmt::format("the {} of '{}' is defined again (first at line {}); the last one is used",
                           velocity ? "velocity" : "acceleration", l_.points[p].name, defs[p].at.line));
  defs[p] = KinDef{val, w, "explicit", -1};
}

// FORCE_P> = / += F>, TORQUE_B> = / += T>; '=' replaces what earlier such statements set
void StatementReader::load_assignment(const std::string& on_name, bool torque, const std::string& op, Where w,
                                      const Vec& val) {
  if (op != "=" && op != "+=" && op != ":=")
    l_.error(w, fmt::format("'{}_{}> {} ...' is not supported", torque ? "torque" : "force", on_name, op));
  int on = torque ? l_.frame_of(on_name, w) : l_.point_of(on_name, w);
  if (op != "+=")
    l_.loads.erase(std::remove_if(l_.loads.begin(), l_.loads.end(),
                                  [&](const Load& ld) { return ld.torque == torque && ld.on == on && ld.reaction == -2; }),
                   l_.loads.end());
  l_.loads.push_back({torque, on, -2, val, w, fmt::format("{}_{}> {} ...", torque ? "torque" : "force", on_name, op)});
}

}  // namespace kanegen::gen::autolev
