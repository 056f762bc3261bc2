// Autolev listings: the commands (SIMPROT, V2PTS/A2PTS, GRAVITY, FORCE/TORQUE, SOLVE, ZERO,
// INPUT, OUTPUT, UNITS, ENCODE); see semantics.h.
#include <cmath>

#include <fmt/format.h>

#include "autolev/semantics.h"

namespace kanegen::gen::autolev {
namespace {

// ZERO = FR() + FRSTAR(), in either order, parenthesised or not
bool is_fr_plus_frstar(const Expr& e) {
  if (e.kind != Expr::add) return false;
  auto called = [](const Expr& x, const char* f) { return x.kind == Expr::call && lower(x.text) == f && x.args.empty(); };
  return (called(e.args[0], "fr") && called(e.args[1], "frstar")) ||
         (called(e.args[0], "frstar") && called(e.args[1], "fr"));
}

// every function a ZERO := ... rearrangement uses only rearranges (ARRANGE, FACTOR, EXPAND, ...)
bool only_rearranges(const Expr& e) {
  if (e.kind == Expr::call && !one_of(lower(e.text), {"arrange", "factor", "expand", "explicit", "collect", "simplify"}))
    return false;
  for (const Expr& a : e.args)
    if (!only_rearranges(a)) return false;
  return true;
}

bool mentions(const Expr& e, const std::string& name) {
  if (e.kind == Expr::scalar && lower(e.text) == name) return true;
  for (const Expr& a : e.args)
    if (mentions(a, name)) return true;
  return false;
}

}  // namespace

// ---- kinematics ----------------------------------------------------------------------------------
void StatementReader::simprot(Parser& p) {
  p.expect("(", "SIMPROT");
  Where wa{p.peek().line, p.peek().column};
  int a = l_.frame_of(p.name("a frame"), wa);
  p.expect(",", "the first frame");
  Where wb{p.peek().line, p.peek().column};
  int b = l_.frame_of(p.name("a frame"), wb);
  p.expect(",", "the second frame");
  Expr axis_e = p.expression();
  p.expect(",", "the axis");
  Expr angle_e = p.expression();
  p.expect(")", "the angle");
  p.expect_end("SIMPROT(...)");
  ex axis_v = ev_.scalar(axis_e).evalf();
  int axis = 0;
  if (GiNaC::is_a<GiNaC::numeric>(axis_v)) axis = static_cast<int>(std::lround(GiNaC::ex_to<GiNaC::numeric>(axis_v).to_double()));
  if (axis == 0 || std::abs(axis) > 3) l_.error(at(axis_e), "SIMPROT: the axis must be 1, 2, 3, -1, -2 or -3");
  ex angle = ev_.scalar(angle_e);
  if (axis < 0) angle = -angle;  // about -ai>: the same as minus the angle about ai>
  if (a == b) l_.error(wb, "SIMPROT: a frame rotated from itself");
  if (!l_.frames.rotate(a, b, std::abs(axis) - 1, angle))
    l_.error(wb, fmt::format("SIMPROT: '{}' and '{}' are already oriented relative to each other", l_.frame_name(a),
                             l_.frame_name(b)));
}

void StatementReader::two_points(const std::string& head, Parser& p) {
  p.expect("(", head.c_str());
  std::vector<std::pair<std::string, Where>> args;
  for (int k = 0; k < 4; ++k) {
    if (k) p.expect(",", "an argument");
    Where w{p.peek().line, p.peek().column};
    args.push_back({p.name(k < 2 ? "a frame" : "a point"), w});
  }
  p.expect(")", "the four arguments");
  p.expect_end(fmt::format("{}(...)", head).c_str());
  int n = l_.frame_of(args[0].first, args[0].second);
  int B = l_.frame_of(args[1].first, args[1].second);
  int P = l_.point_of(args[2].first, args[2].second);
  int Q = l_.point_of(args[3].first, args[3].second);
  if (n != 0) l_.error(args[0].second, fmt::format("{}: only the newtonian frame is supported", head));
  Vec r = l_.position(P, Q, l_.here);
  Vec w = l_.angular_velocity(B);
  std::string how = fmt::format("{}({}, {}, {}, {})", head, l_.frame_name(n), l_.frame_name(B), l_.points[P].name,
                                l_.points[Q].name);
  auto set = [&](std::map<int, KinDef>& defs, Vec v, const char* what) {
    if (defs.count(Q))
      l_.warn(l_.here, fmt::format("the {} of '{}' is defined again (first at line {}); the last one is used", what,
                                   l_.points[Q].name, defs[Q].at.line));
    defs[Q] = KinDef{std::move(v), l_.here, how, P};
  };
  if (head == "v2pts") {
    set(l_.vel, add(l_.velocity_of(P, l_.here), l_.frames.cross(w, r)), "velocity");
    return;
  }
  auto it = l_.acc.find(P);
  if (it == l_.acc.end()) l_.error(args[2].second, fmt::format("A2PTS: the acceleration of '{}' is not defined", l_.points[P].name));
  Vec alf = l_.angular_acceleration(B);
  set(l_.acc, add(it->second.v, add(l_.frames.cross(alf, r), l_.frames.cross(w, l_.frames.cross(w, r)))), "acceleration");
}

// ---- loads ---------------------------------------------------------------------------------------
// GRAVITY(g>) on every body; GRAVITY(g>, A, B) on those only
void StatementReader::gravity(Parser& p) {
  p.expect("(", "GRAVITY");
  Expr g = p.expression();
  std::vector<std::pair<std::string, Where>> on;
  while (p.accept(",")) {
    Where w{p.peek().line, p.peek().column};
    on.push_back({p.name("a body or particle"), w});
  }
  p.expect(")", "the gravity vector");
  p.expect_end("GRAVITY(...)");
  Vec gv = ev_.vector(g, "the gravity vector");
  std::set<int> listed;
  for (auto& [n, w] : on) {
    auto it = l_.body_index.find(lower(n));
    if (it == l_.body_index.end()) l_.error(w, fmt::format("GRAVITY: '{}' is not a body or particle", n));
    listed.insert(it->second);
  }
  if (on.empty() || listed.size() == l_.bodies.size()) {
    if (l_.has_gravity) l_.warn(l_.here, "GRAVITY again: the last one is used");
    l_.gravity = gv;
    l_.has_gravity = true;
    return;
  }
  // on some bodies only: their weights as forces at their mass centres
  for (int k : listed) {
    BodyInfo& b = l_.bodies[k];
    if (!b.has_mass) l_.error(on.front().second, fmt::format("GRAVITY: '{}' has no MASS yet", b.name));
    l_.loads.push_back({false, b.point, -1, scale(b.mass, gv), l_.here, fmt::format("gravity on {}", b.name)});
  }
}

// FORCE(P/Q, F>): F> on Q, -F> on P (the force P exerts on Q); the same for TORQUE(A/B, T>)
void StatementReader::load(bool torque, Parser& p, const Statement& s) {
  p.expect("(", torque ? "TORQUE" : "FORCE");
  Where wa{p.peek().line, p.peek().column};
  std::string a = p.name(torque ? "a body or frame" : "a point"), b;
  Where wb = wa;
  if (p.accept("/")) {
    wb = {p.peek().line, p.peek().column};
    b = p.name(torque ? "a body or frame" : "a point");
  }
  p.expect(",", torque ? "the body" : "the point");
  Expr e = p.expression();
  p.expect(")", torque ? "the torque" : "the force");
  p.expect_end();
  Vec v = ev_.vector(e, torque ? "a torque vector" : "a force vector");
  auto ref = [&](const std::string& n, Where w) { return torque ? l_.frame_of(n, w) : l_.point_of(n, w); };
  if (b.empty()) l_.loads.push_back({torque, ref(a, wa), -1, v, l_.here, s.text});
  else l_.loads.push_back({torque, ref(b, wb), ref(a, wa), v, l_.here, s.text});
}

// ---- equations -----------------------------------------------------------------------------------
// SOLVE(ZERO, u1', u2', ...) for every speed: kanegen solves Kane's equations for them itself
void StatementReader::solve(Parser& p) {
  p.expect("(", "SOLVE");
  Where w{p.peek().line, p.peek().column};
  std::string what = lower(p.name("ZERO"));
  std::set<std::string> solved;
  while (p.accept(",")) {
    Expr e = p.expression();
    if (e.kind == Expr::scalar && !e.primes && matrices_.count(lower(e.text))) {
      for (auto& el : matrices_[lower(e.text)]) {
        const Scalar& s = *l_.scalar(el);
        auto it = l_.by_symbol.find(s.value);
        if (it != l_.by_symbol.end() && !s.value.is_equal(l_.scalars.at(it->second).sym)) solved.insert(it->second);
        else solved.insert("?");
      }
      continue;
    }
    Scalar* s = e.kind == Expr::scalar ? l_.scalar(e.text) : nullptr;
    solved.insert(s && s->kind == ScalarKind::motion && e.primes >= 1 ? lower(s->name) : "?");
  }
  p.expect(")", "the unknowns");
  p.expect_end("SOLVE(...)");
  bool all_accelerations = what == "zero" && l_.zero_at.line > 0 && !solved.count("?") && !solved.empty();
  if (all_accelerations) {
    l_.note(l_.here, "SOLVE(ZERO, ...): kanegen solves Kane's equations for the accelerations itself");
    return;
  }
  l_.unsupported(w, "SOLVE: only SOLVE(ZERO, <the speeds' derivatives>) after ZERO = FR() + FRSTAR() is supported");
}

void StatementReader::zero_assignment(const Statement& s, const std::string& op, const Expr& rhs) {
  if (op == "=" && is_fr_plus_frstar(rhs)) {
    l_.zero_at = l_.here;
    return;
  }
  if (op == ":=" && l_.zero_at.line > 0 && mentions(rhs, "zero") && only_rearranges(rhs)) {
    l_.note(l_.here, fmt::format("'{}' rearranges Kane's equations: kanegen forms them itself", s.text));
    return;
  }
  if (op == "=" && rhs.kind == Expr::call && lower(rhs.text) == "fr")
    l_.error(l_.here, "ZERO = FR() without FRSTAR() (a static analysis) is not supported");
  l_.error(l_.here, "ZERO: only ZERO = FR() + FRSTAR() (and rearrangements of it) is supported");
}

// ---- settings ------------------------------------------------------------------------------------
namespace {
// units that need no conversion in kanegen's SI (kg, m, s, rad)
bool si_unit(const std::vector<Token>& unit) {
  for (const Token& t : unit) {
    if (t.kind == Token::number || t.is("*") || t.is("/") || t.is("^") || t.is("(") || t.is(")")) continue;
    if (t.kind != Token::name ||
        !one_of(lower(t.text), {"kg", "m", "meter", "meters", "metre", "metres", "s", "sec", "secs", "second",
                                "seconds", "n", "newton", "newtons", "rad", "rads", "radian", "radians", "j",
                                "joule", "joules", "w", "watt", "watts", "hz", "ut"}))
      return false;
  }
  return true;
}
std::string unit_text(const std::vector<Token>& unit) {
  std::string s;
  for (const Token& t : unit) s += t.text;
  return s;
}
bool degrees(const std::vector<Token>& unit) {
  return unit.size() == 1 && one_of(lower(unit[0].text), {"deg", "degs", "degree", "degrees"});
}
}  // namespace

// INPUT name = value [unit], name' = value, ...
void StatementReader::input(Parser& p) {
  static const std::set<std::string> settings = {"tinitial", "tfinal", "integstp", "integstep", "printint", "abserr", "relerr"};
  do {
    Where w{p.peek().line, p.peek().column};
    std::string name = p.name("a name");
    int primes = 0;
    while (p.accept("'")) ++primes;
    p.expect("=", "the name in INPUT");
    Expr e = p.expression();
    std::vector<Token> unit;
    for (; !p.at_end() && !p.at(","); p.skip()) unit.push_back(p.peek());
    double value = number(e, fmt::format("the INPUT value of '{}'", name));
    if (degrees(unit)) value *= M_PI / 180;
    else if (!unit.empty() && !si_unit(unit))
      l_.warn(w, fmt::format("INPUT {}: unit '{}' is not converted (kanegen uses kg, m, s, rad)", name, unit_text(unit)));
    if (settings.count(lower(name))) l_.settings.push_back(fmt::format("{} = {}", name, value));
    else l_.inputs[lower(name) + std::string(primes, '\'')] = {value, w, primes};
  } while (p.accept(","));
  p.expect_end("the INPUT values");
}

// OUTPUT a [unit], b' [unit], ...
void StatementReader::output(Parser& p) {
  do {
    Where w{p.peek().line, p.peek().column};
    std::string name = p.name("a name");
    int primes = 0;
    while (p.accept("'")) ++primes;
    while (!p.at_end() && !p.at(",")) p.skip();  // its unit
    if (lower(name) == "t") continue;
    if (primes) {
      l_.note(w, fmt::format("OUTPUT {}': derivatives are kanegen's q' and u' (not an output)", name));
      continue;
    }
    l_.outputs.push_back({name, w});
  } while (p.accept(","));
}

void StatementReader::units(Parser& p) {
  std::vector<DeclaredName> names;
  if (p.accept("[")) {
    do {
      auto more = p.declared_name(false);
      names.insert(names.end(), more.begin(), more.end());
    } while (p.accept(","));
    p.expect("]", "the names");
  } else {
    names = p.declared_names(false);
  }
  p.expect("=", "the names in UNITS");
  std::string unit;
  for (; !p.at_end(); p.skip()) unit += p.peek().text;
  for (auto& n : names) l_.units[lower(n.name)] = unit;
}

// ENCODE X, Y: the named quantities (or a matrix's elements) are outputs
void StatementReader::encode(Parser& p) {
  do {
    Where w{p.peek().line, p.peek().column};
    std::string name = p.name("a name");
    if (p.at("'")) {
      while (p.accept("'")) {
      }
      l_.note(w, fmt::format("ENCODE {}': derivatives are kanegen's q' and u' (not an output)", name));
      continue;
    }
    if (auto it = matrices_.find(lower(name)); it != matrices_.end()) {
      for (auto& el : it->second) l_.outputs.push_back({el, w});
    } else if (l_.scalar(name)) {
      l_.outputs.push_back({name, w});
    } else if (l_.skipped.count(lower(name))) {
      continue;  // its statements were not imported (--permissive)
    } else {
      l_.error(w, fmt::format("ENCODE: '{}' is not a named quantity or matrix", name));
    }
  } while (p.accept(","));
  p.expect_end("the names");
}

}  // namespace kanegen::gen::autolev
