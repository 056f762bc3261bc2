// Autolev listing -> kanegen model file. See autolev.h and docs/autolev-import.md.
//
// Scalars are GiNaC expressions over the listing's own names: parameters, motion variables, their
// derivatives (placeholders until the kinematic equations are known), specified inputs and named
// variables (kept as symbols, so a variable may be used before it is assigned, as TD_v2 does with
// pop16y in LTWM). Vectors are sums over frames of component triples. Everything is resolved when
// the whole listing has been read.
#include "kanegen/gen/autolev.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <ginac/ginac.h>

#include "kanegen/gen/spec.h"
#include "kanegen/gen/system.h"
#include "vec3.h"

namespace kanegen::gen {
namespace {

using GiNaC::ex;
using GiNaC::realsymbol;
using V3 = std::array<ex, 3>;
using Vec = std::map<int, V3>;  // frame -> components in that frame

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// ---- tokens -------------------------------------------------------------------------------------
struct Tok {
  enum Kind { name, number, op, end } kind = end;
  std::string text;
};

std::vector<Tok> tokenize(const std::string& s, const std::function<void(const std::string&)>& fail) {
  std::vector<Tok> out;
  size_t i = 0;
  while (i < s.size()) {
    char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      out.push_back({Tok::name, s.substr(i, j - i)});
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      size_t j = i;
      while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) ++j;
      if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
        size_t k = j + 1;
        if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
        if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
          j = k;
          while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
        }
      }
      out.push_back({Tok::number, s.substr(i, j - i)});
      i = j;
    } else if (std::string("+-*/^(),='>[]{}:;.").find(c) != std::string::npos) {
      out.push_back({Tok::op, std::string(1, c)});
      ++i;
    } else {
      fail(fmt::format("unexpected character '{}'", c));
      ++i;
    }
  }
  out.push_back({Tok::end, ""});
  return out;
}

// an exact rational from a decimal literal ("1.0e-08" -> 1/100000000)
ex decimal(const std::string& text) {
  std::string mant = text, exp;
  auto e = text.find_first_of("eE");
  if (e != std::string::npos) {
    mant = text.substr(0, e);
    exp = text.substr(e + 1);
  }
  auto dot = mant.find('.');
  std::string digits = mant;
  int scale = 0;
  if (dot != std::string::npos) {
    digits = mant.substr(0, dot) + mant.substr(dot + 1);
    scale = static_cast<int>(mant.size() - dot - 1);
  }
  if (digits.empty()) digits = "0";
  GiNaC::numeric v(digits.c_str());
  int e10 = (exp.empty() ? 0 : std::stoi(exp)) - scale;
  return e10 >= 0 ? ex(v * GiNaC::pow(GiNaC::numeric(10), e10)) : ex(v / GiNaC::pow(GiNaC::numeric(10), -e10));
}

using M3 = Mat3;  // rows

struct Value {
  bool is_vec = false;
  ex s = 0;
  Vec v;
};

class Importer {
 public:
  Importer(std::string text, std::string path) : text_(std::move(text)), path_(std::move(path)) {}

  AutolevImport run() {
    statements();
    for (const auto& st : stmts_) {
      line_ = st.line;
      try {
        statement(st.text);
      } catch (const ModelError&) {
        throw;
      } catch (const std::exception& e) {
        error(e.what());
      }
    }
    line_ = 0;
    finish();
    AutolevImport out;
    out.toml = emit();
    out.warnings = warnings_;
    return out;
  }

 private:
  int line_of(const std::string& w) const {
    size_t a = path_.size() + 1;
    return w.size() > a ? std::atoi(w.c_str() + a) : 0;
  }
  // ---- diagnostics ------------------------------------------------------------------------------
  [[noreturn]] void error(const std::string& what) const { throw ModelError(SourceLoc{path_, line_, 1}, what); }
  void warn(const std::string& what, int line = -1) {
    warnings_.push_back(fmt::format("{}:{}: {}", path_, line < 0 ? line_ : line, what));
  }

  // ---- statements: comments stripped, '&' continuations joined -----------------------------------
  struct Stmt {
    int line;
    std::string text;
  };
  void statements() {
    std::istringstream in(text_);
    std::string raw, pending;
    int n = 0, start = 0;
    while (std::getline(in, raw)) {
      ++n;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      auto pc = raw.find('%');
      std::string s = pc == std::string::npos ? raw : raw.substr(0, pc);
      while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
      if (pending.empty()) start = n;
      if (!s.empty() && s.back() == '&') {
        s.pop_back();
        pending += s + " ";
        continue;
      }
      pending += s;
      if (pending.find_first_not_of(" \t") != std::string::npos) stmts_.push_back({start, pending});
      pending.clear();
    }
    if (!pending.empty()) stmts_.push_back({start, pending});
  }

  // ---- names ----------------------------------------------------------------------------------
  enum class PlaceKind { newtonian, body, frame, point, particle };
  struct Place {
    std::string name;
    PlaceKind kind;
    int frame = -1, point = -1;
  };
  enum class ScalarKind { constant, motion, variable, specified, undeclared };
  struct Scalar {
    std::string name;
    ScalarKind kind;
    realsymbol sym, d1, d2;  // value, first and second time derivative
    int line = 0;
    int primes = 0;          // primes in the declaration
    int seq = 0;             // declaration order
    bool assigned = false;
    ex value;                // when assigned
    int assigned_line = 0;
  };
  struct FrameInfo {
    std::string name;
    int line = 0;
  };
  struct Edge {  // SIMPROT(a, b, axis, angle): b rotated from a
    int a, b, axis;
    ex angle;
  };
  struct PointInfo {
    std::string name;
    int line = 0;
    bool from_cm = false;  // placed by CM(): not emitted
  };
  struct PosEdge {
    int a, b;
    Vec v;
  };
  struct KinDef {  // a point's velocity or acceleration as written
    Vec v;
    int line = 0;
    std::string how;  // "v2pts(...)" or "explicit"
    int from = -1;    // v2pts: the point it is written from
  };
  struct BodyInfo {
    std::string name;
    int frame = -1, point = -1;  // point: the mass centre (BO) or the particle itself
    bool particle = false;
    ex mass;
    bool has_mass = false;
    std::array<ex, 6> inertia{0, 0, 0, 0, 0, 0};
    int line = 0;
  };
  struct Load {
    bool torque;
    int on, reaction;  // point or frame index; reaction -1 if none
    Vec v;
    int line;
    std::string text;
  };

  std::string key(const std::string& s) const { return lower(s); }

  Place* place(const std::string& n) {
    auto it = places_.find(key(n));
    return it == places_.end() ? nullptr : &it->second;
  }
  int frame_of(const std::string& n) {
    Place* p = place(n);
    if (!p || p->frame < 0) error(fmt::format("'{}' is not a frame or body", n));
    return p->frame;
  }
  int point_of(const std::string& n) {
    Place* p = place(n);
    if (p && p->point >= 0) return p->point;
    // a body's mass centre: BO
    if (!n.empty() && (n.back() == 'o' || n.back() == 'O')) {
      Place* b = place(n.substr(0, n.size() - 1));
      if (b && b->kind == PlaceKind::body) return body_centre(*b);
    }
    error(fmt::format("'{}' is not a point", n));
  }
  bool is_point_name(const std::string& n) {
    Place* p = place(n);
    if (p && p->point >= 0) return true;
    if (n.size() < 2 || (n.back() != 'o' && n.back() != 'O')) return false;
    Place* b = place(n.substr(0, n.size() - 1));
    return b && b->kind == PlaceKind::body;
  }
  int body_centre(Place& b) {
    if (b.point >= 0) return b.point;
    BodyInfo& bi = bodies_[body_index_[key(b.name)]];
    if (bi.point < 0) bi.point = new_point(b.name + "o", line_);
    return bi.point;
  }
  int new_point(const std::string& n, int line) {
    Place* p = place(n);
    if (p && p->point >= 0) return p->point;
    points_.push_back({n, line});
    int idx = static_cast<int>(points_.size()) - 1;
    if (!p) places_[key(n)] = Place{n, PlaceKind::point, -1, idx};
    else p->point = idx;
    return idx;
  }
  int new_frame(const std::string& n, PlaceKind kind) {
    if (place(n)) error(fmt::format("'{}' is declared twice", n));
    frames_.push_back({n, line_});
    int idx = static_cast<int>(frames_.size()) - 1;
    places_[key(n)] = Place{n, kind, idx, -1};
    return idx;
  }

  Scalar* scalar(const std::string& n) {
    auto it = scalars_.find(key(n));
    return it == scalars_.end() ? nullptr : &it->second;
  }
  Scalar& declare_scalar(const std::string& n, ScalarKind kind, int primes = 0) {
    if (Scalar* s = scalar(n)) {
      if (s->kind == ScalarKind::undeclared) {
        s->kind = kind;
        s->primes = primes;
        return *s;
      }
      warn(fmt::format("'{}' is declared again (first at line {})", n, s->line));
      s->primes = std::max(s->primes, primes);
      return *s;
    }
    Scalar s{n, kind, realsymbol(n), realsymbol(n + "'"), realsymbol(n + "''"), line_, primes};
    s.seq = static_cast<int>(scalars_.size());
    by_symbol_[s.sym] = key(n);
    by_symbol_[s.d1] = key(n);
    by_symbol_[s.d2] = key(n);
    return scalars_.emplace(key(n), std::move(s)).first->second;
  }

  // names with ranges: q{1:27} -> q1..q27, trailing primes counted
  struct DeclName {
    std::string name;
    int primes;
  };
  std::vector<DeclName> name_list(const std::vector<Tok>& t, size_t i) {
    std::vector<DeclName> out;
    while (t[i].kind != Tok::end) {
      if (t[i].kind == Tok::op && t[i].text == ",") {
        ++i;
        continue;
      }
      if (t[i].kind != Tok::name) error(fmt::format("expected a name, found '{}'", t[i].text));
      std::string base = t[i++].text;
      std::vector<std::string> names{base};
      if (t[i].text == "{") {
        int a = std::stoi(t[i + 1].text), b = a;
        i += 2;
        if (t[i].text == ":") {
          b = std::stoi(t[i + 1].text);
          i += 2;
        } else {  // Q{2}: Q1, Q2
          b = a;
          a = 1;
        }
        if (t[i].text != "}") error("expected '}' in a name range");
        ++i;
        names.clear();
        for (int k = a; k <= b; ++k) names.push_back(base + std::to_string(k));
      }
      int primes = 0;
      while (t[i].text == "'") ++primes, ++i;
      for (auto& n : names) out.push_back({n, primes});
    }
    return out;
  }

  // ---- expressions ------------------------------------------------------------------------------
  struct Parser {
    Importer& im;
    const std::vector<Tok>& t;
    size_t i;
    const Tok& peek() const { return t[i]; }
    bool is(const char* op) const { return t[i].kind == Tok::op && t[i].text == op; }
    void expect(const char* op) {
      if (!is(op)) im.error(fmt::format("expected '{}', found '{}'", op, t[i].text.empty() ? "end" : t[i].text));
      ++i;
    }
    Value expr() {
      Value v = term();
      while (is("+") || is("-")) {
        bool minus = t[i++].text == "-";
        Value w = term();
        v = im.add(v, minus ? im.neg(w) : w);
      }
      return v;
    }
    Value term() {
      Value v = unary();
      while (is("*") || is("/")) {
        bool div = t[i++].text == "/";
        Value w = unary();
        v = div ? im.divide(v, w) : im.multiply(v, w);
      }
      return v;
    }
    Value unary() {
      if (is("-")) {
        ++i;
        return im.neg(unary());
      }
      if (is("+")) {
        ++i;
        return unary();
      }
      return power();
    }
    Value power() {
      Value b = primary();
      if (is("^")) {
        ++i;
        Value e = unary();
        if (b.is_vec || e.is_vec) im.error("'^' of a vector");
        b.s = GiNaC::pow(b.s, e.s);
      }
      return b;
    }
    // the text of one argument (names of frames, points, bodies)
    std::string name_arg() {
      if (peek().kind != Tok::name) im.error(fmt::format("expected a name, found '{}'", peek().text));
      return t[i++].text;
    }
    Value primary() {
      const Tok& k = peek();
      if (k.kind == Tok::number) {
        ++i;
        if (is(">")) {  // 0>
          ++i;
          return Value{true, 0, {}};
        }
        return Value{false, decimal(k.text), {}};
      }
      if (is("(")) {
        ++i;
        Value v = expr();
        expect(")");
        return v;
      }
      if (k.kind != Tok::name) im.error(fmt::format("unexpected '{}'", k.text.empty() ? "end of statement" : k.text));
      std::string name = k.text;
      ++i;
      if (is("(")) {
        ++i;
        return im.call(name, *this);
      }
      if (is(">")) {
        ++i;
        return Value{true, 0, im.vector_named(name)};
      }
      int primes = 0;
      while (is("'")) ++primes, ++i;
      return Value{false, im.scalar_named(name, primes), {}};
    }
  };

  Value add(const Value& a, const Value& b) {
    if (a.is_vec != b.is_vec) {
      // 0 + vector is fine (Autolev writes 0> as 0 sometimes)
      if (!a.is_vec && a.s.is_zero()) return b;
      if (!b.is_vec && b.s.is_zero()) return a;
      error("adding a scalar and a vector");
    }
    if (!a.is_vec) return Value{false, a.s + b.s, {}};
    Vec v = a.v;
    for (auto& [f, c] : b.v) {
      auto& d = v.emplace(f, vec3::zero3()).first->second;
      for (int k = 0; k < 3; ++k) d[k] += c[k];
    }
    return Value{true, 0, clean(v)};
  }
  Value neg(const Value& a) { return multiply(Value{false, -1, {}}, a); }
  Value multiply(const Value& a, const Value& b) {
    if (a.is_vec && b.is_vec) error("'*' of two vectors (use DOT or CROSS)");
    if (!a.is_vec && !b.is_vec) return Value{false, a.s * b.s, {}};
    const Value& v = a.is_vec ? a : b;
    const ex& s = a.is_vec ? b.s : a.s;
    return Value{true, 0, scale(s, v.v)};
  }
  Value divide(const Value& a, const Value& b) {
    if (b.is_vec) error("division by a vector");
    if (a.is_vec) return Value{true, 0, scale(1 / b.s, a.v)};
    return Value{false, a.s / b.s, {}};
  }
  static Vec scale(const ex& s, const Vec& v) {
    Vec o;
    for (auto& [f, c] : v) o[f] = {s * c[0], s * c[1], s * c[2]};
    return clean(o);
  }
  static Vec clean(Vec v) {
    for (auto it = v.begin(); it != v.end();) {
      if (it->second[0].is_zero() && it->second[1].is_zero() && it->second[2].is_zero()) it = v.erase(it);
      else ++it;
    }
    return v;
  }

  ex scalar_named(const std::string& name, int primes) {
    std::string k = key(name);
    if (k == "t") {
      if (primes) return primes == 1 ? ex(1) : ex(0);
      return t_;
    }
    if (k == "pi") return GiNaC::Pi;
    Scalar* s = scalar(name);
    if (!s) {
      if (place(name)) error(fmt::format("'{}' is a frame, body or point, not a scalar", name));
      // MASS and INERTIA declare their constants (as Autolev does)
      if (!implicit_constants_) warn(fmt::format("'{}' is not declared: imported as a constant", name));
      s = &declare_scalar(name, ScalarKind::undeclared);
    }
    if (primes == 0) return s->sym;
    if (primes == 1) return s->d1;
    if (primes == 2) return s->d2;
    error(fmt::format("'{}' with {} primes", name, primes));
  }

  // a vector name: unit vectors, kinematic vectors, named vectors
  Vec vector_named(const std::string& name) {
    std::string k = key(name);
    if (auto it = named_vectors_.find(k); it != named_vectors_.end()) return it->second;
    // unit vector: frame name + 1..3
    if (!k.empty() && k.back() >= '1' && k.back() <= '3') {
      Place* p = place(name.substr(0, name.size() - 1));
      if (p && p->frame >= 0) {
        V3 e = vec3::zero3();
        e[k.back() - '1'] = 1;
        return Vec{{p->frame, e}};
      }
    }
    auto parts = split(name);
    if (parts.size() >= 3) {
      std::string kind = key(parts[0]);
      if (kind == "p") {
        auto [a, b] = two_places(parts, true);
        return position(a, b);
      }
      if (kind == "v" || kind == "a") {
        auto [p, f] = two_places(parts, false);
        if (f != 0) error(fmt::format("'{}>': only velocities in the newtonian frame are supported", name));
        auto& defs = kind == "v" ? vel_ : acc_;
        auto it = defs.find(p);
        if (it == defs.end()) error(fmt::format("'{}>' is used before it is defined", name));
        return it->second.v;
      }
      if (kind == "w" || kind == "alf") {
        auto [a, b] = frames_pair(parts);
        Vec w = kind == "w" ? angular_velocity(a) : angular_acceleration(a);
        Vec wb = kind == "w" ? angular_velocity(b) : angular_acceleration(b);
        return add(Value{true, 0, w}, neg(Value{true, 0, wb})).v;
      }
    }
    error(fmt::format("unknown vector '{}>'", name));
  }
  static std::vector<std::string> split(const std::string& n) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : n) {
      if (c == '_') {
        out.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    out.push_back(cur);
    return out;
  }
  // X_Y of p_X_Y (points) or v_X_N (point, frame), trying every split of the underscores
  std::pair<int, int> two_places(const std::vector<std::string>& parts, bool points) {
    for (size_t cut = 2; cut < parts.size(); ++cut) {
      std::string a, b;
      for (size_t k = 1; k < parts.size(); ++k) (k < cut ? a : b) += (k == 1 || k == cut ? "" : "_") + parts[k];
      if (!is_point_name(a)) continue;
      if (points && is_point_name(b)) return {point_of(a), point_of(b)};
      Place* pb = place(b);
      if (!points && pb && pb->frame >= 0) return {point_of(a), pb->frame};
    }
    error(fmt::format("cannot read the names in '{}'", fmt::join(parts, "_")));
  }
  std::pair<int, int> frames_pair(const std::vector<std::string>& parts) {
    for (size_t cut = 2; cut < parts.size(); ++cut) {
      std::string a, b;
      for (size_t k = 1; k < parts.size(); ++k) (k < cut ? a : b) += (k == 1 || k == cut ? "" : "_") + parts[k];
      Place* pa = place(a);
      Place* pb = place(b);
      if (pa && pb && pa->frame >= 0 && pb->frame >= 0) return {pa->frame, pb->frame};
    }
    error(fmt::format("cannot read the frames in '{}'", fmt::join(parts, "_")));
  }

  // ---- frames ----------------------------------------------------------------------------------
  // path from the newtonian frame: (axis, angle, frame after the rotation)
  struct Step {
    int axis;
    ex angle;
    int frame;
  };
  const std::vector<Step>& path(int f) {
    if (paths_.empty()) {
      // breadth-first over the SIMPROT edges from N
      paths_.assign(frames_.size(), {});
      std::vector<bool> seen(frames_.size(), false);
      std::vector<int> queue{0};
      seen[0] = true;
      parent_.assign(frames_.size(), -1);
      for (size_t qi = 0; qi < queue.size(); ++qi) {
        int x = queue[qi];
        for (const Edge& e : edges_) {
          int y = e.a == x ? e.b : e.b == x ? e.a : -1;
          if (y < 0 || seen[y]) continue;
          seen[y] = true;
          paths_[y] = paths_[x];
          paths_[y].push_back({e.axis, e.a == x ? e.angle : -e.angle, y});
          parent_[y] = x;
          queue.push_back(y);
        }
      }
      reached_ = seen;
    }
    if (!reached_[f]) error(fmt::format("frame '{}' has no orientation (no SIMPROT links it to '{}')", frames_[f].name, frames_[0].name));
    return paths_[f];
  }
  // R_FG: G's unit vectors in F components, same-axis rotations combined into angle sums
  M3 dcm(int F, int G) {
    if (F == G) return vec3::identity();
    auto key = std::make_pair(F, G);
    if (auto it = dcm_.find(key); it != dcm_.end()) return it->second;
    const auto& pf = path(F);
    const auto& pg = path(G);
    size_t common = 0;
    while (common < pf.size() && common < pg.size() && pf[common].frame == pg[common].frame) ++common;
    std::vector<std::pair<int, ex>> seq;
    auto push = [&](int axis, const ex& angle) {
      if (!seq.empty() && seq.back().first == axis) seq.back().second += angle;
      else seq.push_back({axis, angle});
    };
    for (size_t k = pf.size(); k-- > common;) push(pf[k].axis, -pf[k].angle);
    for (size_t k = common; k < pg.size(); ++k) push(pg[k].axis, pg[k].angle);
    M3 R = vec3::identity();
    for (auto& [axis, angle] : seq)
      if (!angle.is_zero()) R = vec3::mul(R, vec3::simple_rotation(axis, angle));
    return dcm_[key] = R;
  }
  V3 in_frame(const Vec& v, int F) {
    V3 o = vec3::zero3();
    for (auto& [g, c] : v) {
      V3 x = vec3::mul(dcm(F, g), c);
      for (int k = 0; k < 3; ++k) o[k] += x[k];
    }
    return o;
  }
  Vec angular_velocity(int f) {
    Vec w;
    for (const Step& s : path(f)) {
      V3 e = vec3::zero3();
      e[s.axis] = dt(s.angle);
      w = add(Value{true, 0, w}, Value{true, 0, Vec{{s.frame, e}}}).v;
    }
    return w;
  }
  Vec angular_acceleration(int f) { return dt_vec(angular_velocity(f), 0); }

  // ---- vector algebra ----------------------------------------------------------------------------
  ex dot(const Vec& a, const Vec& b) {
    ex s = 0;
    for (auto& [f, c] : a) {
      V3 x = in_frame(b, f);
      s += c[0] * x[0] + c[1] * x[1] + c[2] * x[2];
    }
    return s;
  }
  Vec cross(const Vec& a, const Vec& b) {
    Vec o;
    for (auto& [f, c] : a) o = add(Value{true, 0, o}, Value{true, 0, Vec{{f, vec3::cross(c, in_frame(b, f))}}}).v;
    return o;
  }
  // d/dt in frame A
  Vec dt_vec(const Vec& v, int A) {
    Vec o;
    Vec wa = angular_velocity(A);
    for (auto& [f, c] : v) {
      V3 d{dt(c[0]), dt(c[1]), dt(c[2])};
      Vec w = add(Value{true, 0, angular_velocity(f)}, neg(Value{true, 0, wa})).v;
      V3 wf = in_frame(w, f);
      V3 x = vec3::cross(wf, c);
      o = add(Value{true, 0, o}, Value{true, 0, Vec{{f, {d[0] + x[0], d[1] + x[1], d[2] + x[2]}}}}).v;
    }
    return o;
  }
  // d/dt of a scalar: chain rule over every symbol; named variables get a derivative variable
  ex dt(const ex& e) {
    ex out = e.diff(t_);
    std::set<ex, GiNaC::ex_is_less> syms;
    collect(e, syms);
    for (const ex& s : syms) {
      if (s.is_equal(t_)) continue;
      ex d = e.diff(GiNaC::ex_to<GiNaC::symbol>(s));
      if (d.is_zero()) continue;
      out += d * derivative_of(GiNaC::ex_to<realsymbol>(s));
    }
    return out;
  }
  static void collect(const ex& e, std::set<ex, GiNaC::ex_is_less>& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      out.insert(e);
      return;
    }
    for (size_t i = 0; i < e.nops(); ++i) collect(e.op(i), out);
  }
  ex derivative_of(const realsymbol& s) {
    auto it = by_symbol_.find(s);
    if (it == by_symbol_.end()) error(fmt::format("cannot differentiate '{}'", s.get_name()));
    Scalar& sc = scalars_.at(it->second);
    if (s.is_equal(sc.sym)) {
      if (sc.kind == ScalarKind::constant || sc.kind == ScalarKind::undeclared) return 0;
      if (sc.kind == ScalarKind::motion) return sc.d1;
      return derivative_variable(it->second);  // a named variable or specified
    }
    if (s.is_equal(sc.d1)) return sc.d2;
    error(fmt::format("third derivative of '{}'", sc.name));
  }
  // X_dt: a variable whose expression d/dt X is formed when X is known (at the end)
  ex derivative_variable(const std::string& k) {
    auto it = dt_var_.find(k);
    if (it != dt_var_.end()) return it->second;
    std::string name = scalars_.at(k).name + "_dt";
    realsymbol d(name);
    dt_var_.emplace(k, d);
    Scalar sc{name, ScalarKind::variable, d, realsymbol(name + "'"), realsymbol(name + "''"), line_, 0};
    dt_pending_.push_back(k);
    by_symbol_[d] = key(name);
    scalars_.emplace(key(name), sc);
    var_order_.clear();
    // once the listing is read, a new derivative is formed at once
    if (resolving_) {
      const Scalar& x = scalars_.at(k);
      if (!x.assigned) error(fmt::format("the derivative of '{}' is used but '{}' is never assigned", x.name, x.name));
      ex v = fin(dt(x.value));
      Scalar& ds = scalars_.at(key(name));
      ds.value = v;
      ds.assigned = true;
      ds.assigned_line = x.assigned_line;
    }
    return d;
  }

  // ---- positions ---------------------------------------------------------------------------------
  // the vector from point a to point b, along the stated relations (breadth first)
  Vec position(int a, int b) {
    if (a == b) return {};
    std::vector<int> prev(points_.size(), -2), via(points_.size(), -1);
    std::vector<int> queue{a};
    prev[a] = -1;
    for (size_t qi = 0; qi < queue.size() && prev[b] == -2; ++qi) {
      int x = queue[qi];
      for (size_t k = 0; k < pos_edges_.size(); ++k) {
        const PosEdge& e = pos_edges_[k];
        int y = e.a == x ? e.b : e.b == x ? e.a : -1;
        if (y < 0 || prev[y] != -2) continue;
        prev[y] = x;
        via[y] = static_cast<int>(k);
        queue.push_back(y);
      }
    }
    if (prev[b] == -2)
      error(fmt::format("the position of '{}' from '{}' is not known", points_[b].name, points_[a].name));
    Vec v;
    for (int x = b; x != a; x = prev[x]) {
      const PosEdge& e = pos_edges_[via[x]];
      Vec step = e.b == x ? e.v : scale(-1, e.v);
      v = add(Value{true, 0, v}, Value{true, 0, step}).v;
    }
    return v;
  }
  std::optional<Vec> from_root(int p) { return position(root_, p); }

  // ---- functions ---------------------------------------------------------------------------------
  Value call(const std::string& name, Parser& p) {
    std::string f = key(name);
    auto args_end = [&]() { p.expect(")"); };
    auto scalar_arg = [&]() {
      Value v = p.expr();
      if (v.is_vec) error(fmt::format("{}(): expected a scalar", name));
      return v.s;
    };
    auto vector_arg = [&]() {
      Value v = p.expr();
      if (!v.is_vec) {
        if (v.s.is_zero()) return Vec{};
        error(fmt::format("{}(): expected a vector", name));
      }
      return v.v;
    };
    static const std::map<std::string, std::function<ex(const ex&)>> unary = {
        {"sin", [](const ex& x) { return GiNaC::sin(x); }},   {"cos", [](const ex& x) { return GiNaC::cos(x); }},
        {"tan", [](const ex& x) { return GiNaC::tan(x); }},   {"asin", [](const ex& x) { return GiNaC::asin(x); }},
        {"acos", [](const ex& x) { return GiNaC::acos(x); }}, {"atan", [](const ex& x) { return GiNaC::atan(x); }},
        {"sqrt", [](const ex& x) { return GiNaC::sqrt(x); }}, {"exp", [](const ex& x) { return GiNaC::exp(x); }},
        {"log", [](const ex& x) { return GiNaC::log(x); }},   {"abs", [](const ex& x) { return GiNaC::abs(x); }},
        {"sinh", [](const ex& x) { return GiNaC::sinh(x); }}, {"cosh", [](const ex& x) { return GiNaC::cosh(x); }},
        {"tanh", [](const ex& x) { return GiNaC::tanh(x); }}};
    if (auto it = unary.find(f); it != unary.end()) {
      ex x = scalar_arg();
      args_end();
      return Value{false, it->second(x), {}};
    }
    if (f == "atan2") {
      ex y = scalar_arg();
      p.expect(",");
      ex x = scalar_arg();
      args_end();
      return Value{false, GiNaC::atan2(y, x), {}};
    }
    if (f == "dot") {
      Vec a = vector_arg();
      p.expect(",");
      Vec b = vector_arg();
      args_end();
      return Value{false, dot(a, b), {}};
    }
    if (f == "cross") {
      Vec a = vector_arg();
      p.expect(",");
      Vec b = vector_arg();
      args_end();
      return Value{true, 0, cross(a, b)};
    }
    if (f == "mag") {
      Vec a = vector_arg();
      args_end();
      return Value{false, GiNaC::sqrt(dot(a, a)), {}};
    }
    if (f == "unitvec") {
      Vec a = vector_arg();
      args_end();
      return Value{true, 0, scale(1 / GiNaC::sqrt(dot(a, a)), a)};
    }
    if (f == "explicit") {
      Value v = p.expr();
      args_end();
      return v;
    }
    if (f == "express") {
      Vec a = vector_arg();
      p.expect(",");
      int F = frame_of(p.name_arg());
      args_end();
      V3 c = in_frame(a, F);
      return Value{true, 0, clean(Vec{{F, c}})};
    }
    if (f == "dt") {
      Value v = p.expr();
      int F = 0;
      if (p.is(",")) {
        ++p.i;
        F = frame_of(p.name_arg());
      }
      args_end();
      if (!v.is_vec) return Value{false, dt(v.s), {}};
      return Value{true, 0, dt_vec(v.v, F)};
    }
    if (f == "cm") {
      used_cm_ = true;
      int o = point_of(p.name_arg());
      args_end();
      Vec sum;
      ex m = 0;
      for (auto& b : bodies_) {
        if (!b.has_mass) continue;
        sum = add(Value{true, 0, sum}, Value{true, 0, scale(b.mass, position(o, b.point))}).v;
        m += b.mass;
      }
      return Value{true, 0, scale(1 / m, sum)};
    }
    if (f == "ke") {
      std::vector<int> which;
      while (!p.is(")")) {
        std::string b = p.name_arg();
        auto it = body_index_.find(key(b));
        if (it == body_index_.end()) error(fmt::format("ke(): '{}' is not a body or particle", b));
        which.push_back(it->second);
        if (p.is(",")) ++p.i;
      }
      args_end();
      if (which.empty())
        for (size_t k = 0; k < bodies_.size(); ++k) which.push_back(static_cast<int>(k));
      ex ke = 0;
      for (int k : which) ke += kinetic_energy(bodies_[k]);
      return Value{false, ke, {}};
    }
    if (f == "momentum") {
      std::string kind = key(p.name_arg());
      int about = -1;
      if (p.is(",")) {
        ++p.i;
        about = point_of(p.name_arg());
      }
      args_end();
      Vec out;
      for (auto& b : bodies_) {
        if (!b.has_mass) continue;
        Vec mv = scale(b.mass, velocity_of(b.point));
        if (kind == "linear") {
          out = add(Value{true, 0, out}, Value{true, 0, mv}).v;
        } else if (kind == "angular") {
          if (about < 0) error("momentum(angular, P) needs the point P");
          Vec h = cross(position(about, b.point), mv);
          if (!b.particle) h = add(Value{true, 0, h}, Value{true, 0, inertia_times(b, angular_velocity(b.frame))}).v;
          out = add(Value{true, 0, out}, Value{true, 0, h}).v;
        } else {
          error("momentum(): 'linear' or 'angular'");
        }
      }
      return Value{true, 0, out};
    }
    if (f == "fr" || f == "frstar") {
      args_end();
      return Value{false, 0, {}};  // kanegen forms Fr + Fr* itself (see ZERO)
    }
    error(fmt::format("function '{}' is not supported", name));
  }

  Vec velocity_of(int point) {
    auto it = vel_.find(point);
    if (it == vel_.end())
      error(fmt::format("the velocity of '{}' is used but not defined", points_[point].name));
    return it->second.v;
  }
  Vec inertia_times(const BodyInfo& b, const Vec& w) {
    V3 wb = in_frame(w, b.frame);
    const auto& I = b.inertia;  // xx yy zz xy yz zx
    V3 h{I[0] * wb[0] + I[3] * wb[1] + I[5] * wb[2], I[3] * wb[0] + I[1] * wb[1] + I[4] * wb[2],
         I[5] * wb[0] + I[4] * wb[1] + I[2] * wb[2]};
    return clean(Vec{{b.frame, h}});
  }
  ex kinetic_energy(const BodyInfo& b) {
    if (!b.has_mass) return 0;
    Vec v = velocity_of(b.point);
    ex ke = b.mass * dot(v, v) / 2;
    if (!b.particle) {
      Vec w = angular_velocity(b.frame);
      ke += dot(w, inertia_times(b, w)) / 2;
    }
    return ke;
  }

  // ---- statements --------------------------------------------------------------------------------
  void statement(const std::string& text) {
    used_cm_ = false;
    implicit_constants_ = false;
    auto toks = tokenize(text, [&](const std::string& m) { error(m); });
    if (toks[0].kind != Tok::name) {
      warn(fmt::format("unsupported statement, ignored: {}", trim(text)));
      return;
    }
    std::string head = key(toks[0].text);
    auto decl = [&](size_t from) { return name_list(toks, from); };
    if (head == "newtonian") {
      if (!frames_.empty()) error("a second NEWTONIAN");
      new_frame(toks[1].text, PlaceKind::newtonian);
      return;
    }
    if (frames_.empty() && (head == "bodies" || head == "frames" || head == "body" || head == "frame"))
      error("declare the NEWTONIAN frame before bodies and frames");
    if (head == "bodies" || head == "body") {
      for (auto& d : decl(1)) {
        int f = new_frame(d.name, PlaceKind::body);
        body_index_[key(d.name)] = static_cast<int>(bodies_.size());
        BodyInfo b;
        b.name = d.name;
        b.frame = f;
        b.line = line_;
        bodies_.push_back(b);
      }
      return;
    }
    if (head == "frames" || head == "frame") {
      for (auto& d : decl(1)) new_frame(d.name, PlaceKind::frame);
      return;
    }
    if (head == "points" || head == "point") {
      for (auto& d : decl(1)) {
        if (place(d.name)) error(fmt::format("'{}' is declared twice", d.name));
        new_point(d.name, line_);
      }
      return;
    }
    if (head == "particles" || head == "particle") {
      for (auto& d : decl(1)) {
        if (place(d.name)) error(fmt::format("'{}' is declared twice", d.name));
        int pt = new_point(d.name, line_);
        places_[key(d.name)].kind = PlaceKind::particle;
        body_index_[key(d.name)] = static_cast<int>(bodies_.size());
        BodyInfo b;
        b.name = d.name;
        b.frame = 0;
        b.point = pt;
        b.particle = true;
        b.line = line_;
        bodies_.push_back(b);
      }
      return;
    }
    if (head == "constants" || head == "constant") {
      for (auto& d : decl(1)) declare_scalar(d.name, ScalarKind::constant);
      return;
    }
    if (head == "variables" || head == "variable" || head == "motionvariables" || head == "motionvariable" ||
        head == "specified") {
      size_t from = 1;
      bool motion = head.rfind("motion", 0) == 0;
      if (motion && toks[1].text == "'") from = 2;
      for (auto& d : decl(from)) {
        ScalarKind k = head == "specified" ? ScalarKind::specified
                       : (motion || d.primes > 0) ? ScalarKind::motion
                                                  : ScalarKind::variable;
        declare_scalar(d.name, k, d.primes);
      }
      return;
    }
    if (head == "mass" || head == "inertia") implicit_constants_ = true;
    if (head == "mass") {
      size_t i = 1;
      while (toks[i].kind != Tok::end) {
        std::string b = toks[i].text;
        auto it = body_index_.find(key(b));
        if (it == body_index_.end()) error(fmt::format("mass: '{}' is not a body or particle", b));
        Parser pr{*this, toks, i + 2};
        if (toks[i + 1].text != "=") error("mass: expected 'body = mass'");
        Value v = pr.expr();
        bodies_[it->second].mass = v.s;
        bodies_[it->second].has_mass = true;
        if (bodies_[it->second].point < 0) body_centre(places_[key(b)]);
        i = pr.i;
        if (toks[i].text == ",") ++i;
      }
      return;
    }
    if (head == "inertia") {
      std::string b = toks[1].text;
      auto it = body_index_.find(key(b));
      if (it == body_index_.end() || bodies_[it->second].particle) error(fmt::format("inertia: '{}' is not a body", b));
      Parser pr{*this, toks, 2};
      std::vector<ex> vals;
      while (pr.is(",")) {
        ++pr.i;
        vals.push_back(pr.expr().s);
      }
      if (vals.size() != 3 && vals.size() != 6) error("inertia: give I11, I22, I33 [, I12, I23, I31]");
      for (size_t k = 0; k < vals.size(); ++k) bodies_[it->second].inertia[k] = vals[k];
      return;
    }
    if (head == "simprot") {
      Parser pr{*this, toks, 1};
      pr.expect("(");
      int a = frame_of(pr.name_arg());
      pr.expect(",");
      int b = frame_of(pr.name_arg());
      pr.expect(",");
      Value ax = pr.expr();
      pr.expect(",");
      Value angle = pr.expr();
      pr.expect(")");
      int axis = 0;
      GiNaC::ex an = ax.s.evalf();
      if (GiNaC::is_a<GiNaC::numeric>(an)) axis = static_cast<int>(GiNaC::ex_to<GiNaC::numeric>(an).to_double()) - 1;
      if (axis < 0 || axis > 2) error("simprot: the axis must be 1, 2 or 3 (negative axes are not supported)");
      // the edges must stay a tree: a and b not yet linked
      std::vector<int> seen{a};
      for (size_t qi = 0; qi < seen.size(); ++qi)
        for (const Edge& e : edges_) {
          int y = e.a == seen[qi] ? e.b : e.b == seen[qi] ? e.a : -1;
          if (y >= 0 && std::find(seen.begin(), seen.end(), y) == seen.end()) seen.push_back(y);
        }
      if (std::find(seen.begin(), seen.end(), b) != seen.end())
        error(fmt::format("simprot: '{}' and '{}' are already oriented relative to each other", frames_[a].name,
                          frames_[b].name));
      edges_.push_back({a, b, axis, angle.s});
      paths_.clear();
      dcm_.clear();
      return;
    }
    if (head == "v2pts" || head == "a2pts") {
      Parser pr{*this, toks, 1};
      pr.expect("(");
      int n = frame_of(pr.name_arg());
      pr.expect(",");
      int B = frame_of(pr.name_arg());
      pr.expect(",");
      int P = point_of(pr.name_arg());
      pr.expect(",");
      int Q = point_of(pr.name_arg());
      pr.expect(")");
      if (n != 0) error(fmt::format("{}: only the newtonian frame is supported", head));
      Vec r = position(P, Q);
      Vec w = angular_velocity(B);
      std::string how = fmt::format("{}({}, {}, {}, {})", head, frames_[n].name, frames_[B].name, points_[P].name,
                                    points_[Q].name);
      if (head == "v2pts") {
        Vec v = add(Value{true, 0, velocity_of(P)}, Value{true, 0, cross(w, r)}).v;
        set_kin(vel_, Q, KinDef{v, line_, how, P});
      } else {
        auto it = acc_.find(P);
        if (it == acc_.end()) error(fmt::format("a2pts: the acceleration of '{}' is not defined", points_[P].name));
        Vec alf = angular_acceleration(B);
        Vec a = add(Value{true, 0, it->second.v},
                    add(Value{true, 0, cross(alf, r)}, Value{true, 0, cross(w, cross(w, r))})).v;
        set_kin(acc_, Q, KinDef{a, line_, how, P});
      }
      return;
    }
    if (head == "gravity") {
      Parser pr{*this, toks, 1};
      pr.expect("(");
      Value g = pr.expr();
      if (pr.is(",")) warn("gravity(g>, bodies): the body list is ignored; gravity acts on every body");
      if (!g.is_vec) error("gravity(): expected a vector");
      gravity_ = g.v;
      has_gravity_ = true;
      return;
    }
    if (head == "force" || head == "torque") {
      if (toks[1].text == "(") {
        load_statement(head == "torque", toks, text);
        return;
      }
    }
    if (head == "zero") {
      if (toks[1].text == "=") {
        Parser pr{*this, toks, 2};
        Value v = pr.expr();
        bool frfrstar = false;
        for (auto& tk : toks)
          if (key(tk.text) == "fr" || key(tk.text) == "frstar") frfrstar = true;
        if (!frfrstar || !v.s.is_zero())
          warn(fmt::format("unsupported statement, ignored: {}", trim(text)));
        zero_line_ = line_;
        return;
      }
      warn(fmt::format("unsupported statement, ignored: {} (constraint equations are not imported)", trim(text)));
      return;
    }
    if (head == "kane") {
      if (zero_line_ == 0) warn("kane() without ZERO = FR() + FRSTAR(): kanegen forms Kane's equations anyway");
      return;
    }
    if (head == "input") {
      input_statement(toks);
      return;
    }
    if (head == "output") {
      for (auto& d : decl(1))
        if (key(d.name) != "t") outputs_.push_back({d.name, line_});
      return;
    }
    if (head == "units") {
      units_statement(toks, text);
      return;
    }
    if (head == "autoz" || head == "save" || head == "code" || head == "autoepsilon" || head == "autorhs" ||
        head == "digits" || head == "display" || head == "pause" || head == "encode" || head == "units_system" ||
        head == "overwrite" || head == "printint") {
      notes_.push_back(fmt::format("line {}: '{}' has no effect on the imported model", line_, trim(text)));
      return;
    }
    if (head == "dependent" || head == "constrain" || head == "config" || head == "auxiliary" ||
        head == "v1pt" || head == "a1pt" || head == "solve" || head == "evaluate" || head == "kindiffs" ||
        head == "imaginary") {
      warn(fmt::format("unsupported statement, ignored: {}", trim(text)));
      return;
    }
    // assignments
    size_t eq = 0;
    for (size_t i = 0; i < toks.size(); ++i)
      if (toks[i].text == "=" && toks[i].kind == Tok::op) {
        eq = i;
        break;
      }
    if (eq == 0) {
      warn(fmt::format("unsupported statement, ignored: {}", trim(text)));
      return;
    }
    assignment(toks, eq, text);
  }

  static std::string trim(const std::string& s) {
    size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
  }

  void set_kin(std::map<int, KinDef>& defs, int p, KinDef d) {
    if (defs.count(p))
      warn(fmt::format("the {} of '{}' is defined again (first at line {}); the last one is used",
                       &defs == &vel_ ? "velocity" : "acceleration", points_[p].name, defs[p].line));
    defs[p] = std::move(d);
  }

  void load_statement(bool torque, const std::vector<Tok>& toks, const std::string& text) {
    Parser pr{*this, toks, 2};
    std::string a = pr.name_arg(), b;
    if (pr.is("/")) {
      ++pr.i;
      b = pr.name_arg();
    }
    pr.expect(",");
    Value v = pr.expr();
    pr.expect(")");
    if (!v.is_vec) error(fmt::format("{}(): expected a vector", torque ? "torque" : "force"));
    // FORCE(P/Q, F>): F> on Q, -F> on P (the force P exerts on Q); the same for TORQUE(A/B, T>)
    auto ref = [&](const std::string& n) { return torque ? frame_of(n) : point_of(n); };
    if (b.empty()) loads_.push_back({torque, ref(a), -1, v.v, line_, trim(text)});
    else loads_.push_back({torque, ref(b), ref(a), v.v, line_, trim(text)});
  }

  void input_statement(const std::vector<Tok>& toks) {
    size_t i = 1;
    while (toks[i].kind != Tok::end) {
      if (toks[i].text == ",") {
        ++i;
        continue;
      }
      std::string name = toks[i].text;
      if (toks[i].kind != Tok::name || toks[i + 1].text != "=") error("input: expected 'name = value'");
      Parser pr{*this, toks, i + 2};
      Value v = pr.unary();
      while (pr.is("*") || pr.is("/") || pr.is("+") || (pr.is("-"))) {
        // simple arithmetic in values
        bool mul = pr.is("*"), div = pr.is("/"), plus = pr.is("+");
        ++pr.i;
        Value w = pr.unary();
        v.s = mul ? v.s * w.s : div ? v.s / w.s : plus ? v.s + w.s : v.s - w.s;
      }
      i = pr.i;
      double value = GiNaC::ex_to<GiNaC::numeric>(v.s.evalf()).to_double();
      std::string unit;
      if (toks[i].kind == Tok::name) {
        unit = key(toks[i].text);
        ++i;
        if (unit == "deg") value *= M_PI / 180;
        else if (unit != "rad") warn(fmt::format("input {}: unit '{}' is not converted", name, toks[i - 1].text));
      }
      static const std::set<std::string> settings = {"tinitial", "tfinal", "integstp", "printint", "abserr", "relerr"};
      if (settings.count(key(name))) {
        settings_.push_back(fmt::format("{} = {}", name, value));
      } else {
        inputs_[key(name)] = {value, line_};
      }
    }
  }

  void units_statement(const std::vector<Tok>& toks, const std::string& text) {
    size_t i = 1;
    std::vector<DeclName> names;
    if (toks[i].text == "[") {
      size_t j = i + 1;
      std::vector<Tok> inner;
      while (toks[j].kind != Tok::end && toks[j].text != "]") inner.push_back(toks[j++]);
      inner.push_back({Tok::end, ""});
      names = name_list(inner, 0);
      i = j + 1;
    } else {
      names.push_back({toks[i].text, 0});
      ++i;
    }
    if (toks[i].text != "=") {
      warn(fmt::format("unsupported statement, ignored: {}", trim(text)));
      return;
    }
    auto eq = text.find('=', text.find(']') == std::string::npos ? 0 : text.find(']'));
    std::string unit = trim(text.substr(eq + 1));
    for (auto& n : names) units_[key(n.name)] = unit;
  }

  void assignment(const std::vector<Tok>& toks, size_t eq, const std::string& text) {
    std::vector<Tok> lhs(toks.begin(), toks.begin() + eq);
    Parser pr{*this, toks, eq + 1};
    // X = Y' with X a motion variable: the kinematic equation Y' = X
    Value v = pr.expr();
    if (pr.peek().kind != Tok::end) error(fmt::format("unexpected '{}' after the expression", pr.peek().text));
    if (lhs.size() >= 2 && lhs[1].text == ">") {
      vector_assignment(lhs[0].text, v);
      return;
    }
    if (lhs.size() >= 2 && lhs[1].text == "[") {
      warn(fmt::format("unsupported statement, ignored: {}", trim(text)));
      return;
    }
    if (lhs[0].kind != Tok::name) error("expected a name before '='");
    int primes = 0;
    for (size_t k = 1; k < lhs.size(); ++k)
      if (lhs[k].text == "'") ++primes;
    if (v.is_vec) error(fmt::format("'{}' is a scalar name but gets a vector (write '{}>')", lhs[0].text, lhs[0].text));
    std::string name = lhs[0].text;
    Scalar* s = scalar(name);
    if (primes == 1) {
      if (!s || s->kind != ScalarKind::motion) error(fmt::format("'{}'' = ...: '{}' is not a motion variable", name, name));
      kinematic_.push_back({key(name), v.s, line_});
      return;
    }
    if (primes > 1) error(fmt::format("'{}' with {} primes on the left of '='", name, primes));
    if (s && s->kind == ScalarKind::motion) {
      // OMEGA = THETA': THETA' = OMEGA
      for (auto& [k, sc] : scalars_)
        if (sc.kind == ScalarKind::motion && v.s.is_equal(sc.d1)) {
          kinematic_.push_back({k, s->sym, line_});
          return;
        }
      error(fmt::format("'{}' is a motion variable: it cannot be assigned an expression", name));
    }
    if (!s) s = &declare_scalar(name, ScalarKind::variable);
    if (s->kind == ScalarKind::constant || s->kind == ScalarKind::undeclared) {
      warn(fmt::format("'{}' is declared a constant but assigned an expression: imported as a variable", name));
    }
    if (s->assigned)
      warn(fmt::format("'{}' is assigned again (first at line {}); the last value is used", name, s->assigned_line));
    s->kind = s->kind == ScalarKind::specified ? ScalarKind::specified : ScalarKind::variable;
    s->assigned = true;
    s->value = v.s;
    s->assigned_line = line_;
    if (s->value.has(s->sym)) error(fmt::format("'{}' is defined in terms of itself", name));
  }

  void vector_assignment(const std::string& name, const Value& v) {
    Vec val = v.is_vec ? v.v : (v.s.is_zero() ? Vec{} : (error("a vector name gets a scalar"), Vec{}));
    auto parts = split(name);
    std::string kind = key(parts[0]);
    if (parts.size() >= 3 && kind == "p") {
      auto [a, b] = two_places(parts, true);
      if (used_cm_) points_[b].from_cm = true;
      pos_edges_.push_back({a, b, val});
      return;
    }
    if (parts.size() >= 3 && (kind == "v" || kind == "a")) {
      auto [p, f] = two_places(parts, false);
      if (f != 0) error(fmt::format("'{}>': only velocities in the newtonian frame are supported", name));
      if (kind == "v" && val.empty() && root_ < 0) root_ = p;
      set_kin(kind == "v" ? vel_ : acc_, p, KinDef{val, line_, "explicit", -1});
      return;
    }
    if (parts.size() >= 3 && (kind == "w" || kind == "alf")) {
      auto [a, b] = frames_pair(parts);
      explicit_w_.push_back({kind == "w", a, b, val, line_});
      return;
    }
    if (parts.size() == 2 && (kind == "force" || kind == "torque")) {
      bool torque = kind == "torque";
      int on = torque ? frame_of(parts[1]) : point_of(parts[1]);
      loads_.push_back({torque, on, -1, val, line_, name + "> = ..."});
      return;
    }
    named_vectors_[key(name)] = val;
  }

  // ---- the end: kinematic equations, derivative variables, kinematics classified -----------------
  struct Kinematic {
    std::string var;
    ex rhs;
    int line;
  };
  struct ExplicitW {
    bool w;
    int a, b;
    Vec v;
    int line;
  };

  void finish() {
    if (frames_.empty()) error("no NEWTONIAN frame");
    // coordinates: motion variables with a kinematic equation, or second-order ones
    std::set<std::string> speed_names;
    for (auto& k : kinematic_) {
      Scalar& q = scalars_.at(k.var);
      if (coordinate_.count(k.var)) warn(fmt::format("a second kinematic equation for '{}'", q.name), k.line);
      coordinate_[k.var] = k.rhs;
      order_.push_back(k.var);
      std::set<ex, GiNaC::ex_is_less> syms;
      collect(k.rhs, syms);
      for (auto& s : syms) {
        auto it = by_symbol_.find(GiNaC::ex_to<realsymbol>(s));
        if (it != by_symbol_.end() && scalars_.at(it->second).kind == ScalarKind::motion && s.is_equal(scalars_.at(it->second).sym))
          speed_names.insert(it->second);
      }
    }
    // motion variables in declaration order
    std::vector<std::string> motion;
    std::vector<std::pair<int, std::string>> decl;
    for (auto& [k, s] : scalars_)
      if (s.kind == ScalarKind::motion) decl.push_back({s.seq, k});
    std::sort(decl.begin(), decl.end());
    for (auto& [o, k] : decl) motion.push_back(k);
    order_.clear();
    for (auto& k : motion) {
      Scalar& s = scalars_.at(k);
      if (coordinate_.count(k)) {
        order_.push_back(k);
        continue;
      }
      if (speed_names.count(k)) continue;
      if (s.primes >= 2) {
        // second-order variable: its own speed u_X
        realsymbol u("u_" + s.name);
        implicit_speed_[k] = u;
        coordinate_[k] = u;
        order_.push_back(k);
        continue;
      }
      warn(fmt::format("motion variable '{}' has no kinematic equation: imported as a coordinate with q' = u_{}",
                       s.name, s.name), s.line);
      realsymbol u("u_" + s.name);
      implicit_speed_[k] = u;
      coordinate_[k] = u;
      order_.push_back(k);
    }
    // placeholders: q' -> G(q, u), q'' -> dG/dt, u' -> u_dot
    for (auto& k : motion) {
      Scalar& s = scalars_.at(k);
      if (coordinate_.count(k)) continue;
      realsymbol ud(s.name + "_dot");
      fin_[s.d1] = ud;
      udot_of_[k] = ud;
    }
    for (auto& [k, u] : implicit_speed_) {
      realsymbol ud(u.get_name() + "_dot");
      implicit_dot_.emplace(k, ud);
      fin_[scalars_.at(k).d2] = ud;
    }
    for (auto& k : order_) fin_[scalars_.at(k).d1] = coordinate_[k];
    for (auto& k : order_) {
      Scalar& s = scalars_.at(k);
      if (implicit_speed_.count(k)) continue;
      // q'' = d/dt G
      fin_[s.d2] = fin(dt(coordinate_[k]));
    }
    // every derivative variable X_dt = d/dt X
    for (size_t i = 0; i < dt_pending_.size(); ++i) {
      const std::string k = dt_pending_[i];
      Scalar& s = scalars_.at(k);
      if (!s.assigned) {
        if (s.kind == ScalarKind::specified)
          error(fmt::format("the derivative of the specified input '{}' is used: kanegen inputs have none", s.name));
        error(fmt::format("the derivative of '{}' is used but '{}' is never assigned", s.name, s.name));
      }
      Scalar& d = scalars_.at(key(s.name + "_dt"));
      d.value = dt(s.value);
      d.assigned = true;
      d.assigned_line = s.assigned_line;
    }
    // every assigned scalar, the _dt ones included, in final form
    for (auto& [k, s] : scalars_)
      if (s.assigned) s.value = fin(s.value);
    resolving_ = true;
    classify_points();
    check_angular_velocities();
  }
  ex fin(const ex& e) { return e.subs(fin_); }
  Vec fin(const Vec& v) {
    Vec o;
    for (auto& [f, c] : v) o[f] = {fin(c[0]), fin(c[1]), fin(c[2])};
    return clean(o);
  }

  // numeric values of every symbol (seeded); variables are evaluated when first needed
  void numeric_state(int seed) {
    cur_seed_ = seed;
    if (num_cache_.count(seed)) return;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(0.3, 1.2);
    GiNaC::exmap env;
    env[t_] = d(rng);
    for (auto& [k, s] : scalars_) {
      if (s.assigned) continue;
      env[s.sym] = d(rng);
    }
    for (auto& [k, u] : implicit_speed_) env[u] = d(rng);
    for (auto& [k, u] : udot_of_) env[u] = d(rng);
    for (auto& [k, u] : implicit_dot_) env[u] = d(rng);
    num_cache_[seed] = env;
  }
  double numeric(const ex& e) { return numeric_in(e, num_cache_.at(cur_seed_)); }
  double numeric_in(const ex& e, GiNaC::exmap& env) {
    ex v = evaluate(e, env);
    if (!GiNaC::is_a<GiNaC::numeric>(v)) error(fmt::format("cannot evaluate an expression numerically (has {})", to_string(v)));
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  }
  ex evaluate(const ex& e, GiNaC::exmap& env) {
    std::set<ex, GiNaC::ex_is_less> syms;
    collect(e, syms);
    for (const ex& s : syms) {
      if (env.count(s)) continue;
      auto it = by_symbol_.find(s);
      if (it == by_symbol_.end()) continue;
      Scalar& sc = scalars_.at(it->second);
      if (sc.assigned && s.is_equal(sc.sym)) env[s] = evaluate(sc.value, env);
    }
    return e.subs(env).evalf();
  }
  static std::string to_string(const ex& e) {
    std::ostringstream o;
    o << e;
    return o.str();
  }
  // variables in an order where each comes after the variables it uses
  std::vector<std::string> variable_order() {
    if (!var_order_.empty()) return var_order_;
    std::map<std::string, int> state;
    std::function<void(const std::string&)> visit = [&](const std::string& k) {
      if (state[k] == 2) return;
      if (state[k] == 1) error(fmt::format("'{}' is defined in terms of itself", scalars_.at(k).name));
      state[k] = 1;
      std::set<ex, GiNaC::ex_is_less> syms;
      collect(scalars_.at(k).value, syms);
      for (auto& s : syms) {
        auto it = by_symbol_.find(GiNaC::ex_to<realsymbol>(s));
        if (it != by_symbol_.end() && scalars_.at(it->second).assigned && s.is_equal(scalars_.at(it->second).sym))
          visit(it->second);
      }
      state[k] = 2;
      var_order_.push_back(k);
    };
    std::vector<std::pair<int, std::string>> byline;
    for (auto& [k, s] : scalars_)
      if (s.assigned) byline.push_back({s.assigned_line, k});
    std::sort(byline.begin(), byline.end());
    for (auto& [l, k] : byline) visit(k);
    return var_order_;
  }

  bool same(const Vec& a, const Vec& b) {
    V3 x = in_frame(fin(a), 0), y = in_frame(fin(b), 0);
    for (int seed : {11, 12}) {
      numeric_state(seed);
      for (int k = 0; k < 3; ++k) {
        double u = numeric(x[k]), w = numeric(y[k]);
        if (std::abs(u - w) > 1e-9 * (1 + std::abs(u) + std::abs(w))) return false;
      }
    }
    return true;
  }

  // each point: position from its parent in the relation tree; exact kinematics, or as written
  void classify_points() {
    if (root_ < 0) {
      // no point with v = 0: the first declared point is the origin
      if (points_.empty()) return;
      root_ = 0;
      warn(fmt::format("no point has velocity 0>: '{}' is taken as fixed in '{}'", points_[0].name, frames_[0].name));
      vel_[0] = KinDef{{}, 0, "explicit", -1};
    }
    if (!acc_.count(root_)) acc_[root_] = KinDef{{}, 0, "explicit", -1};
    // the relation tree from the root: shortest paths where a one-frame relation costs 1 and a
    // longer one 100, so that points hang from their neighbours (p_p1_p3> = la*a1>) rather than
    // from the root (p_o_p3> = p_o_p1> + p_p1_p3>)
    tree_parent_.assign(points_.size(), -2);
    tree_vec_.assign(points_.size(), {});
    std::vector<double> cost(points_.size(), 1e300);
    std::vector<bool> done(points_.size(), false);
    cost[root_] = 0;
    tree_parent_[root_] = -1;
    std::vector<int> queue;
    for (;;) {
      int x = -1;
      for (size_t k = 0; k < points_.size(); ++k)
        if (!done[k] && cost[k] < 1e299 && (x < 0 || cost[k] < cost[x])) x = static_cast<int>(k);
      if (x < 0) break;
      done[x] = true;
      queue.push_back(x);
      for (const PosEdge& e : pos_edges_) {
        int y = e.a == x ? e.b : e.b == x ? e.a : -1;
        if (y < 0 || done[y]) continue;
        double c = cost[x] + (e.v.size() <= 1 ? 1 : 100);
        if (c < cost[y]) {
          cost[y] = c;
          tree_parent_[y] = x;
          tree_vec_[y] = e.b == y ? e.v : scale(-1, e.v);
        }
      }
    }
    tree_order_ = queue;
    exact_.assign(points_.size(), true);
    for (int p : queue) {
      if (p == root_) continue;
      if (points_[p].from_cm) continue;
      Vec r = *from_root(p);
      Vec v_exact = dt_vec(r, 0);
      auto vi = vel_.find(p);
      auto ai = acc_.find(p);
      if (vi == vel_.end()) {
        // never given: only a problem where the velocity is needed (the listing would not run)
        continue;
      }
      bool v_ok = same(vi->second.v, v_exact);
      bool a_ok = true;
      if (ai != acc_.end()) a_ok = same(ai->second.v, dt_vec(vi->second.v, 0));
      if (v_ok && a_ok) continue;
      exact_[p] = false;
      const KinDef& k = vi->second;
      if (!v_ok && k.how.rfind("v2pts", 0) == 0) {
        // which coordinates the distance depends on
        Vec rel = position(k.from, p);
        ex len2 = fin(dot(rel, rel));
        std::set<std::string> deps;
        numeric_state(21);
        GiNaC::exmap base;
        for (auto& [sym, val] : num_cache_.at(21)) {
          auto it = by_symbol_.find(sym);
          if (it == by_symbol_.end() || !scalars_.at(it->second).assigned) base[sym] = val;
        }
        GiNaC::exmap env0 = base;
        double l0 = numeric_in(len2, env0);
        for (auto& q : order_) {
          GiNaC::exmap env = base;
          const realsymbol& qs = scalars_.at(q).sym;
          env[qs] = GiNaC::ex_to<GiNaC::numeric>(base[qs]) + 0.1;
          double l1 = numeric_in(len2, env);
          if (std::abs(l1 - l0) > 1e-12 * (1 + std::abs(l0))) deps.insert(scalars_.at(q).name);
        }
        warn(fmt::format("{}: the distance from '{}' to '{}' depends on {}; V2PTS/A2PTS ignore its rate, so the "
                         "velocity is not the derivative of the position: imported as written (explicit "
                         "velocity and acceleration)",
                         k.how, points_[k.from].name, points_[p].name,
                         deps.empty() ? std::string("time") : fmt::format("{}", fmt::join(deps, ", "))),
             k.line);
      } else if (!v_ok) {
        warn(fmt::format("the velocity of '{}' ({}) is not the time derivative of its position: imported as "
                         "written (explicit velocity and acceleration)", points_[p].name, k.how), k.line);
      } else {
        warn(fmt::format("the acceleration of '{}' is not the time derivative of its velocity: imported as "
                         "written (explicit velocity and acceleration)", points_[p].name),
             ai->second.line);
      }
    }
  }

  void check_angular_velocities() {
    for (const auto& w : explicit_w_) {
      Vec derived = w.w ? add(Value{true, 0, angular_velocity(w.a)}, neg(Value{true, 0, angular_velocity(w.b)})).v
                        : add(Value{true, 0, angular_acceleration(w.a)}, neg(Value{true, 0, angular_acceleration(w.b)})).v;
      if (!same(w.v, derived))
        warn(fmt::format("{}_{}_{}> is not the rate of the SIMPROT angles; kanegen derives angular "
                         "velocities and accelerations from the orientations (this one is not used)",
                         w.w ? "w" : "alf", frames_[w.a].name, frames_[w.b].name),
             w.line);
    }
  }

  // ---- TOML ------------------------------------------------------------------------------------
  static std::string quote(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') o += '\\';
      o += c;
    }
    return o + "\"";
  }
  std::string str(const ex& e) { return quote(to_string(fin(e))); }
  std::string str3(const V3& v) { return fmt::format("[{}, {}, {}]", str(v[0]), str(v[1]), str(v[2])); }
  // a vector as (frame, components): its one frame, or the newtonian frame
  std::pair<int, V3> single(const Vec& v) {
    Vec f = fin(v);
    if (f.empty()) return {0, vec3::zero3()};
    if (f.size() == 1) return {f.begin()->first, f.begin()->second};
    return {0, in_frame(f, 0)};
  }

  bool is_parameter(const Scalar& s) const {
    return !s.assigned && (s.kind == ScalarKind::constant || s.kind == ScalarKind::undeclared ||
                           s.kind == ScalarKind::variable);
  }
  bool depends_on_udot(const ex& e) {
    for (auto& [k, u] : udot_of_)
      if (e.has(u)) return true;
    for (auto& [k, u] : implicit_dot_)
      if (e.has(u)) return true;
    return false;
  }
  // does a variable (transitively) depend on u'
  bool var_udot(const std::string& k) {
    if (auto it = udot_cache_.find(k); it != udot_cache_.end()) return it->second;
    bool r = false;
    const ex& e = scalars_.at(k).value;
    r = depends_on_udot(e);
    std::set<ex, GiNaC::ex_is_less> syms;
    collect(e, syms);
    for (auto& s : syms) {
      auto it = by_symbol_.find(GiNaC::ex_to<realsymbol>(s));
      if (!r && it != by_symbol_.end() && it->second != k && scalars_.at(it->second).assigned) r = var_udot(it->second);
    }
    return udot_cache_[k] = r;
  }

  // u'-dependent variables are outputs, not variables: write them out where they are used
  ex inline_udot(ex e) {
    if (udot_vars_.empty())
      for (const std::string& k : variable_order())
        if (var_udot(k)) udot_vars_[scalars_.at(k).sym] = scalars_.at(k).value;
    for (int i = 0; i < 50; ++i) {
      ex n = e.subs(udot_vars_);
      if (n.is_equal(e)) return e;
      e = n;
    }
    error("u'-dependent variables refer to each other in a loop");
  }

  std::string emit() {
    std::ostringstream o, top;
    std::string stem = path_;
    if (auto s = stem.find_last_of('/'); s != std::string::npos) stem = stem.substr(s + 1);
    if (auto d = stem.rfind('.'); d != std::string::npos) stem = stem.substr(0, d);
    std::string name;
    for (char c : stem) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) name = "m_" + name;
    o << "name = " << quote(name) << "\n";
    o << "description = " << quote("imported from the Autolev listing " + stem + ".al") << "\n";
    o << "newtonian = " << quote(frames_[0].name) << "\n";
    if (has_gravity_) o << "gravity = " << str3(in_frame(fin(gravity_), 0)) << "\n";

    auto unit_of = [&](const std::string& k) {
      auto it = units_.find(k);
      return it == units_.end() ? std::string() : it->second;
    };
    auto input_of = [&](const std::string& k, bool& found) {
      auto it = inputs_.find(k);
      found = it != inputs_.end();
      if (found) used_inputs_.insert(k);
      return found ? it->second.first : 0.0;
    };
    // parameters: constants and unassigned plain variables
    std::vector<std::pair<int, std::string>> byline;
    for (auto& [k, s] : scalars_) byline.push_back({s.line, k});
    std::stable_sort(byline.begin(), byline.end());
    for (auto& [l, k] : byline) {
      Scalar& s = scalars_.at(k);
      if (!is_parameter(s)) continue;
      bool found = false;
      double v = input_of(k, found);
      if (!found) warn(fmt::format("'{}' has no INPUT value: default 0", s.name), s.line);
      if (s.kind == ScalarKind::variable)
        warn(fmt::format("variable '{}' is never assigned: imported as a parameter", s.name), s.line);
      o << "\n[[parameter]]\nname = " << quote(s.name) << "\nvalue = " << fmt::format("{:.17g}", v) << "\n";
      if (auto u = unit_of(k); !u.empty()) o << "unit = " << quote(u) << "\n";
    }
    // coordinates
    std::map<std::string, std::string> speed_of;
    for (auto& k : order_) {
      Scalar& s = scalars_.at(k);
      const ex& g = coordinate_[k];
      std::string speed;
      if (implicit_speed_.count(k)) {
        speed = implicit_speed_[k].get_name();
      } else {
        for (auto& [sk, sc] : scalars_)
          if (sc.kind == ScalarKind::motion && g.is_equal(sc.sym)) speed = sc.name;
      }
      std::string speed_key;
      if (speed.empty()) {
        // q' = G(q, u) with more than one speed: the speed is the first one in G, named explicitly
        for (auto& [sk, sc] : scalars_)
          if (sc.kind == ScalarKind::motion && !coordinate_.count(sk) && g.has(sc.sym)) {
            speed = sc.name;
            speed_key = sk;
            break;
          }
        if (speed.empty()) error(fmt::format("the kinematic equation of '{}' has no speed", s.name));
      } else {
        speed_key = key(speed);
      }
      bool found = false;
      double q0 = input_of(k, found);
      double u0 = input_of(speed_key, found);
      o << "\n[[coordinate]]\nname = " << quote(s.name) << "\nspeed = " << quote(speed) << "\n";
      if (!g.is_equal(scalars_.count(speed_key) ? ex(scalars_.at(speed_key).sym) : ex(implicit_speed_[k])))
        o << "qdot = " << str(g) << "\n";
      if (q0 != 0) o << "initial = " << fmt::format("{:.17g}", q0) << "\n";
      if (u0 != 0) o << "initial_speed = " << fmt::format("{:.17g}", u0) << "\n";
      if (auto u = unit_of(k); !u.empty()) o << "unit = " << quote(u) << "\n";
    }
    // inputs: specified and never assigned
    for (auto& [l, k] : byline) {
      Scalar& s = scalars_.at(k);
      if (s.kind != ScalarKind::specified || s.assigned) continue;
      o << "\n[[input]]\nname = " << quote(s.name) << "\n";
      if (auto u = unit_of(k); !u.empty()) o << "unit = " << quote(u) << "\n";
    }
    // variables (u'-free) in dependency order; u'-dependent ones become outputs
    std::set<std::string> listed;
    for (auto& out : outputs_) listed.insert(key(out.first));
    for (const std::string& k : variable_order()) {
      Scalar& s = scalars_.at(k);
      if (var_udot(k)) continue;
      o << "\n[[variable]]\nname = " << quote(s.name) << "\nexpr = " << str(s.value) << "\n";
      if (listed.count(k)) o << "output = true\n";
      if (auto u = unit_of(k); !u.empty()) o << "unit = " << quote(u) << "\n";
    }
    // frames and bodies, oriented along the SIMPROT tree
    path(0);
    for (size_t f = 1; f < frames_.size(); ++f) {
      Place& pl = *place(frames_[f].name);
      path(static_cast<int>(f));
      const Step& st = paths_[f].back();
      std::string rot = fmt::format("[[\"{}\", {}]]", static_cast<char>('x' + st.axis), str(st.angle));
      if (pl.kind == PlaceKind::frame) {
        o << "\n[[frame]]\nname = " << quote(frames_[f].name) << "\nparent = " << quote(frames_[parent_[f]].name)
          << "\nrotations = " << rot << "\n";
        continue;
      }
      BodyInfo& b = bodies_[body_index_.at(key(frames_[f].name))];
      if (!b.has_mass) error(fmt::format("body '{}' has no MASS", b.name));
      if (tree_parent_[b.point] == -2) error(fmt::format("the mass centre '{}' of body '{}' is never placed", points_[b.point].name, b.name));
      o << "\n[[body]]\nname = " << quote(b.name) << "\nmass = " << str(b.mass) << "\nparent = "
        << quote(frames_[parent_[f]].name) << "\nrotations = " << rot
        << "\nmass_centre_point = " << quote(points_[b.point].name) << "\n";
      static const char* comp[6] = {"xx", "yy", "zz", "xy", "yz", "zx"};
      std::vector<std::string> in;
      for (int k = 0; k < 6; ++k)
        if (!b.inertia[k].is_zero()) in.push_back(fmt::format("{} = {}", comp[k], str(b.inertia[k])));
      if (!in.empty()) o << "inertia = { " << fmt::format("{}", fmt::join(in, ", ")) << " }\n";
    }
    for (auto& b : bodies_) {
      if (!b.particle) continue;
      if (!b.has_mass) error(fmt::format("particle '{}' has no MASS", b.name));
      o << "\n[[body]]\nname = " << quote(b.name) << "\nmass = " << str(b.mass) << "\nparent = "
        << quote(frames_[0].name) << "\nmass_centre_point = " << quote(b.name) << "\n";
    }
    // points along the relation tree
    for (int p : tree_order_) {
      if (points_[p].from_cm) continue;
      o << "\n[[point]]\nname = " << quote(points_[p].name) << "\n";
      if (p == root_) {
        o << "frame = " << quote(frames_[0].name) << "\n";
        continue;
      }
      // from the nearest exact point on the way to the root
      int base = tree_parent_[p];
      Vec rel = tree_vec_[p];
      while (base != root_ && !exact_[base]) {
        rel = add(Value{true, 0, tree_vec_[base]}, Value{true, 0, rel}).v;
        base = tree_parent_[base];
      }
      auto [frame, comps] = single(rel);
      o << "from = " << quote(points_[base].name) << "\nframe = " << quote(frames_[frame].name)
        << "\nposition = " << str3(comps) << "\n";
      if (!exact_[p]) {
        const KinDef& v = vel_.at(p);
        Vec a = acc_.count(p) ? acc_.at(p).v : dt_vec(v.v, 0);
        o << "velocity = " << str3(in_frame(fin(v.v), 0)) << "   # as written: " << v.how << "\n";
        V3 ac = in_frame(fin(a), 0);
        for (auto& c : ac) c = inline_udot(c);
        o << "acceleration = " << str3(ac) << "\n";
      }
    }
    for (size_t p = 0; p < points_.size(); ++p)
      if (tree_parent_[p] == -2 && !points_[p].from_cm)
        warn(fmt::format("point '{}' is declared but never placed: not imported", points_[p].name), points_[p].line);
    // loads
    int n = 0;
    for (const Load& l : loads_) {
      auto [frame, comps] = single(l.v);
      ++n;
      if (l.torque) {
        o << "\n[[torque]]\nname = " << quote(fmt::format("torque{}_line{}", n, l.line)) << "\nbody = "
          << quote(frames_[l.on].name);
      } else {
        o << "\n[[force]]\nname = " << quote(fmt::format("force{}_line{}", n, l.line)) << "\npoint = "
          << quote(points_[l.on].name);
      }
      o << "\nframe = " << quote(frames_[frame].name) << "\nvector = " << str3(comps) << "\n";
      if (l.reaction >= 0)
        o << "reaction = " << quote(l.torque ? frames_[l.reaction].name : points_[l.reaction].name) << "\n";
      o << "description = " << quote(l.text) << "\n";
    }
    // u'-dependent variables are outputs (in dependency order); the others are variables, marked
    // output = true when an OUTPUT list names them
    for (auto& [nm, line] : outputs_) {
      Scalar* s = scalar(nm);
      if (!s) {
        warn(fmt::format("output '{}' is not a known quantity: not imported", nm), line);
      } else if (!s->assigned && !emitted_notes_.count(key(nm))) {
        emitted_notes_.insert(key(nm));
        notes_.push_back(fmt::format("line {}: output '{}' is a coordinate, speed, parameter or input (not an output)",
                                     line, nm));
      }
    }
    for (const std::string& k : variable_order()) {
      if (!var_udot(k)) continue;
      o << "\n[[output]]\nname = " << quote(scalars_.at(k).name) << "\nexpr = " << str(scalars_.at(k).value) << "\n";
    }
    for (auto& [k, v] : inputs_)
      if (!used_inputs_.count(k) && !(scalar(k) && scalar(k)->assigned))
        warn(fmt::format("INPUT '{}' names nothing the model has: ignored", k), v.second);
      else if (scalar(k) && scalar(k)->assigned)
        warn(fmt::format("INPUT '{}' sets a quantity that is assigned an expression: ignored", scalar(k)->name), v.second);
    top << "# generated from " << path_ << " by kanegen import-autolev: do not edit\n";
    top << "# the listing as written (see docs/autolev-import.md); what the import reported:\n";
    // in the listing's order
    std::stable_sort(warnings_.begin(), warnings_.end(),
                     [&](const std::string& a, const std::string& b) { return line_of(a) < line_of(b); });
    for (auto& w : warnings_) top << "#   " << w << "\n";
    for (auto& n : notes_) top << "#   note: " << n << "\n";
    if (!settings_.empty()) top << "# listing settings (not used): " << fmt::format("{}", fmt::join(settings_, ", ")) << "\n";
    return top.str() + o.str();
  }

  std::string text_, path_;
  int line_ = 0;
  std::vector<Stmt> stmts_;
  std::vector<std::string> warnings_, notes_, settings_;
  realsymbol t_{"t"};
  std::map<std::string, Place> places_;
  std::map<std::string, Scalar> scalars_;
  std::map<ex, std::string, GiNaC::ex_is_less> by_symbol_;
  std::map<std::string, realsymbol> dt_var_;
  std::vector<std::string> dt_pending_;
  std::vector<FrameInfo> frames_;
  std::vector<Edge> edges_;
  std::vector<std::vector<Step>> paths_;
  std::vector<int> parent_;
  std::vector<bool> reached_;
  std::map<std::pair<int, int>, M3> dcm_;
  std::vector<PointInfo> points_;
  std::vector<PosEdge> pos_edges_;
  std::map<int, KinDef> vel_, acc_;
  std::vector<BodyInfo> bodies_;
  std::map<std::string, int> body_index_;
  std::map<std::string, Vec> named_vectors_;
  std::vector<Load> loads_;
  std::vector<ExplicitW> explicit_w_;
  Vec gravity_;
  bool has_gravity_ = false;
  int root_ = -1, zero_line_ = 0;
  bool used_cm_ = false, implicit_constants_ = false, resolving_ = false;
  std::map<std::string, realsymbol> implicit_dot_;
  std::map<int, GiNaC::exmap> num_cache_;
  int cur_seed_ = 0;
  std::vector<Kinematic> kinematic_;
  std::map<std::string, ex> coordinate_;  // coordinate -> q'
  std::vector<std::string> order_;
  std::map<std::string, realsymbol> implicit_speed_, udot_of_;
  GiNaC::exmap fin_, udot_vars_;
  std::vector<std::string> var_order_;
  std::map<std::string, bool> udot_cache_;
  std::map<std::string, std::pair<double, int>> inputs_;
  std::set<std::string> used_inputs_, emitted_notes_;
  std::map<std::string, std::string> units_;
  std::vector<std::pair<std::string, int>> outputs_;
  std::vector<int> tree_parent_, tree_order_;
  std::vector<Vec> tree_vec_;
  std::vector<bool> exact_;
};

}  // namespace

bool is_autolev_file(const std::string& path) {
  return path.size() > 3 && lower(path.substr(path.size() - 3)) == ".al";
}

AutolevImport import_autolev_from_string(const std::string& text, const std::string& virtual_path) {
  return Importer(text, virtual_path).run();
}

AutolevImport import_autolev(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(SourceLoc{path, 0, 0}, "cannot open the Autolev listing");
  std::stringstream ss;
  ss << in.rdbuf();
  return import_autolev_from_string(ss.str(), path);
}

}  // namespace kanegen::gen
