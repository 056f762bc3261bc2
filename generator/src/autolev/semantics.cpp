// Autolev listings: the meaning of each statement (see semantics.h).
#include "autolev/semantics.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace kanegen::gen::autolev {
namespace {

bool one_of(const std::string& s, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (s == n) return true;
  return false;
}

// commands that only affect Autolev's session, display or code output
bool no_effect(const std::string& h) {
  return one_of(h, {"autoz", "autorhs", "autoepsilon", "save", "code", "digits", "display", "pause", "overwrite",
                    "beepsound", "printint", "unitsystem", "units_system", "angvel", "kane", "simplify", "record",
                    "run", "list", "write", "new", "cls"});
}

// statements that add constraints: importing without them would be a different system
bool constraint(const std::string& h) {
  return one_of(h, {"dependent", "constrain", "auxiliary", "config", "configuration", "zee_not", "kindiffs"});
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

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

const std::vector<std::string>& known_commands() {
  static const std::vector<std::string> names = {
      "newtonian", "bodies",   "frames",   "points", "particles", "constants", "variables", "motionvariables",
      "specified", "mass",     "inertia",  "simprot", "v2pts",    "a2pts",     "gravity",   "force",
      "torque",    "zero",     "kane",     "input",   "output",   "units",     "unitsystem", "autoz",
      "autorhs",   "save",     "code",     "solve",   "encode",   "angvel",    "exit",      "overwrite",
      "beepsound", "pause",    "digits",   "display", "dependent", "constrain", "auxiliary", "imaginary"};
  return names;
}

bool StatementReader::read(const Statement& s) {
  l_.here = {s.line, s.column};
  try {
    return statement(s);
  } catch (const SkipStatement&) {
    // an assignment left out: what uses its name later is left out too, or an error
    if (s.tokens[0].kind == Token::name && s.tokens.size() > 2) l_.skipped.insert(lower(s.tokens[0].text));
    return true;
  } catch (const AlgebraError& e) {
    l_.error({s.line, s.column}, e.what());  // what cannot be formed, at the statement
  }
}

namespace {

// the first '=' (or := += -= *= /=) outside parentheses, 0 when there is none
size_t assignment_at(const Statement& s) {
  int depth = 0;
  for (size_t i = 0; i < s.tokens.size(); ++i) {
    const Token& t = s.tokens[i];
    if (t.is("(") || t.is("[")) ++depth;
    if (t.is(")") || t.is("]")) --depth;
    if (depth == 0 && (t.is("=") || t.is(":=") || t.is("+=") || t.is("-=") || t.is("*=") || t.is("/="))) return i;
  }
  return 0;
}

bool is_declaration(const std::string& head) {
  return one_of(head, {"newtonian", "bodies", "body", "frames", "frame", "points", "point", "particles", "particle",
                       "constants", "constant", "variables", "variable", "motionvariables", "motionvariable",
                       "specified", "mass", "inertia", "imaginary"});
}

}  // namespace

void StatementReader::refuse_constraint(const Token& t) {
  l_.error(at(t), fmt::format("{}: constraints are not supported yet (without them the listing would import as a "
                              "different system)", t.text));
}

bool StatementReader::statement(const Statement& s) {
  ev_.declare_unknown = false;
  const Token& first = s.tokens[0];
  std::string head = first.kind == Token::name ? lower(first.text) : "";
  if (size_t eq = assignment_at(s)) {
    // CONSTANTS g = 9.81, MASS A = mA, INPUT x = 1, UNITS [x] = m: values in a command, not assignments
    const Token& second = s.tokens[1];
    bool command_with_values = (is_declaration(head) || one_of(head, {"input", "units"})) && eq > 1 &&
                               !second.is(">") && !second.is("'") && (head == "units" || !second.is("["));
    if (constraint(head)) refuse_constraint(first);
    if (!command_with_values) {
      assignment(s, eq);
      return true;
    }
  }
  if (head.empty()) l_.error(at(first), fmt::format("expected a command or an assignment, found {}", describe(first)));
  return command(head, s);
}

bool StatementReader::command(const std::string& head, const Statement& s) {
  Parser p(s, l_.path, 1);
  if (head == "exit" || head == "quit") {
    l_.note(l_.here, "EXIT: the rest of the listing is not read");
    return false;
  }
  if (constraint(head)) refuse_constraint(s.tokens[0]);
  if (no_effect(head)) {
    l_.note(l_.here, fmt::format("'{}' has no effect on the imported model", s.text));
    return true;
  }
  if (is_declaration(head)) {
    declaration(head, s);
    return true;
  }
  if (head == "simprot") simprot(p);
  else if (head == "v2pts" || head == "a2pts") two_points(head, p);
  else if (head == "gravity") gravity(p);
  else if ((head == "force" || head == "torque") && p.at("(")) load(head == "torque", p, s);
  else if (head == "solve") solve(p);
  else if (head == "input") input(p);
  else if (head == "output") output(p);
  else if (head == "units") units(p);
  else if (head == "encode") encode(p);
  else if (!macro(s)) unknown_command(s);
  return true;
}

namespace {

// NAME.a next to the listing, or "" when there is none
std::string macro_file(const std::string& listing, const std::string& name) {
  std::string dir = listing.substr(0, listing.find_last_of('/') + 1);
  for (const std::string& candidate : {dir + name + ".a", dir + lower(name) + ".a", dir + name + ".A"})
    if (std::ifstream(candidate)) return candidate;
  return "";
}

// the macro file's text with #1#, #2#, ... replaced by the arguments
std::string expanded(const std::string& file, const std::vector<std::string>& args) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string body = text.str();
  for (size_t a = 0; a < args.size(); ++a) {
    std::string mark = fmt::format("#{}#", a + 1);
    for (size_t at = body.find(mark); at != std::string::npos; at = body.find(mark, at + args[a].size()))
      body.replace(at, mark.size(), args[a]);
  }
  return body;
}

}  // namespace

// the arguments of NAME(a, b) as written, separated by the commas outside parentheses
std::vector<std::string> StatementReader::macro_arguments(const Statement& s) {
  std::vector<std::string> args{""};
  int depth = 0;
  size_t k = 2;
  for (; k + 1 < s.tokens.size() && !(depth == 0 && s.tokens[k].is(")")); ++k) {
    const Token& t = s.tokens[k];
    if (t.is("(")) ++depth;
    if (t.is(")")) --depth;
    if (depth == 0 && t.is(",")) args.emplace_back();
    else args.back() += t.text;
  }
  if (!s.tokens[k].is(")") || s.tokens[k + 1].kind != Token::end)
    l_.error({s.tokens[k].line, s.tokens[k].column},
             fmt::format("{}(...): expected ')' at the end of the macro call", s.tokens[0].text));
  return args;
}

// NAME(a, b): the macro file NAME.a next to the listing, with #1#, #2# replaced by the arguments.
// Its statements are placed at the call; an error in one names the macro file's line.
bool StatementReader::macro(const Statement& s) {
  if (!s.tokens[1].is("(")) return false;
  const std::string& name = s.tokens[0].text;
  std::string file = macro_file(l_.path, name);
  if (file.empty()) return false;
  if (macro_depth_ > 8) l_.error(l_.here, fmt::format("{}(): macros call each other too deeply", name));
  std::vector<std::string> args = macro_arguments(s);
  Where call = l_.here;
  std::string shown = fmt::format("{}({})", name, fmt::join(args, ", "));
  std::vector<Statement> stmts;
  try {
    stmts = read_statements(expanded(file, args), file);
  } catch (const ModelError& e) {
    l_.error(call, fmt::format("in {}: {}", shown, e.what()));
  }
  ++macro_depth_;
  for (Statement st : stmts) {
    int line = st.line;
    for (Token& t : st.tokens) t.line = call.line, t.column = call.column;
    try {
      read(st);
    } catch (const ModelError& e) {
      l_.error(call, fmt::format("in {}, {}:{}: {}", shown, file, line, e.what_only()));
    }
    l_.here = call;
  }
  --macro_depth_;
  l_.note(call, fmt::format("{} expanded from {}", shown, file));
  return true;
}

void StatementReader::unknown_command(const Statement& s) {
  const Token& t = s.tokens[0];
  std::string k = lower(t.text), best;
  size_t dist = 3;
  for (const auto& c : known_commands()) {
    size_t d = edit_distance(k, c);
    if (d < dist) dist = d, best = c;
  }
  for (char& c : best) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  std::string hint = best.empty() ? "" : fmt::format(" (did you mean {}?)", best);
  if (s.tokens[1].is("(") && best.empty())
    l_.unsupported(at(t), fmt::format("'{}': not a command kanegen knows (a macro or an Autolev function)", t.text));
  else
    l_.unsupported(at(t), fmt::format("unknown command '{}'{}", t.text, hint));
}

// ---- declarations --------------------------------------------------------------------------------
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

// ---- assignments ---------------------------------------------------------------------------------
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
