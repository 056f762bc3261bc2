// Autolev listings: names, diagnostics and time derivatives (see listing.h).
#include "autolev/listing.h"

#include <fmt/format.h>

#include "autolev/lexer.h"

namespace kanegen::gen::autolev {

Listing::Listing(std::string p, bool perm) : path(std::move(p)), permissive(perm) {
  // frame 0 is the newtonian frame, whenever NEWTONIAN names it
  frames.add_frame("");
  frame_at.push_back({});
}

// ---- diagnostics ---------------------------------------------------------------------------------
void Listing::error(Where at, const std::string& what) const {
  throw ModelError(SourceLoc{path, at.line, at.column}, what);
}
void Listing::warn(Where at, const std::string& what) { warnings.push_back({at, what}); }
void Listing::unsupported(Where at, const std::string& what) {
  if (!permissive) error(at, what + " (--permissive imports the listing without it)");
  warn(at, what + ": not imported (--permissive)");
  throw SkipStatement{};
}
void Listing::note(Where at, const std::string& what) { notes.push_back({at, what}); }

std::vector<std::string> Listing::formatted(const std::vector<Diagnostic>& d) const {
  std::vector<Diagnostic> sorted = d;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.at.line != b.at.line ? a.at.line < b.at.line : a.at.column < b.at.column;
  });
  std::vector<std::string> out;
  for (auto& x : sorted) out.push_back(fmt::format("{}:{}:{}: {}", path, x.at.line, x.at.column, x.what));
  return out;
}

// ---- names ---------------------------------------------------------------------------------------
Place* Listing::place(const std::string& n) {
  auto it = places.find(lower(n));
  return it == places.end() ? nullptr : &it->second;
}

int Listing::frame_of(const std::string& n, Where at) {
  Place* p = place(n);
  if (!p || p->frame < 0) error(at, fmt::format("'{}' is not a frame or body", n));
  return p->frame;
}

// the frame a point name XO belongs to (X a frame or body), or nullptr
static Place* origin_owner(Listing& l, const std::string& n) {
  if (n.size() < 2 || (n.back() != 'o' && n.back() != 'O')) return nullptr;
  Place* f = l.place(n.substr(0, n.size() - 1));
  return f && f->frame >= 0 ? f : nullptr;
}

int Listing::point_of(const std::string& n, Where at) {
  Place* p = place(n);
  if (p && p->point >= 0) return p->point;
  if (Place* f = origin_owner(*this, n)) return f->kind == PlaceKind::body ? body_centre(*f) : frame_origin(*f);
  error(at, fmt::format("'{}' is not a point", n));
}

bool Listing::is_point_name(const std::string& n) {
  Place* p = place(n);
  if (p && p->point >= 0) return true;
  Place* f = origin_owner(*this, n);
  return f && f->kind != PlaceKind::particle;
}

int Listing::body_centre(Place& b) {
  BodyInfo& bi = bodies[body_index.at(lower(b.name))];
  if (bi.point < 0) bi.point = new_point(b.name + "o", here);
  return bi.point;
}

// NO, the origin of the newtonian frame, is fixed in it; AO of a frame A is an ordinary point
int Listing::frame_origin(Place& f) {
  int p = new_point(f.name + "o", here);
  if (f.kind == PlaceKind::newtonian && !vel.count(p)) {
    vel[p] = KinDef{{}, here, "the newtonian origin", -1};
    acc[p] = KinDef{{}, here, "the newtonian origin", -1};
    if (root < 0) root = p;
  }
  return p;
}

int Listing::new_point(const std::string& n, Where at) {
  Place* p = place(n);
  if (p && p->point >= 0) return p->point;
  points.push_back({n, at});
  int idx = static_cast<int>(points.size()) - 1;
  if (!p) places[lower(n)] = Place{n, PlaceKind::point, -1, idx};
  else p->point = idx;
  return idx;
}

int Listing::new_frame(const std::string& n, PlaceKind kind, Where at) {
  if (Place* p = place(n)) error(at, fmt::format("'{}' is declared twice", p->name));
  int idx = 0;
  if (kind == PlaceKind::newtonian) {
    if (has_newtonian) error(at, "a second NEWTONIAN frame");
    has_newtonian = true;
    frames.set_name(0, n);
    frame_at[0] = at;
  } else {
    idx = frames.add_frame(n);
    frame_at.push_back(at);
  }
  places[lower(n)] = Place{n, kind, idx, -1};
  return idx;
}

Scalar* Listing::scalar(const std::string& n) {
  auto it = scalars.find(lower(n));
  return it == scalars.end() ? nullptr : &it->second;
}

Scalar& Listing::declare_scalar(const std::string& n, ScalarKind kind, Where at, int primes) {
  if (Scalar* s = scalar(n)) {
    warn(at, fmt::format("'{}' is declared again (first at line {})", n, s->at.line));
    s->primes = std::max(s->primes, primes);
    return *s;
  }
  Scalar s(n, kind, at, primes);
  s.seq = static_cast<int>(scalars.size());
  by_symbol[s.sym] = lower(n);
  by_symbol[s.d1] = lower(n);
  by_symbol[s.d2] = lower(n);
  return scalars.emplace(lower(n), std::move(s)).first->second;
}

// ---- time derivatives ------------------------------------------------------------------------------
void Listing::symbols_of(const ex& e, std::set<ex, GiNaC::ex_is_less>& out) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    out.insert(e);
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) symbols_of(e.op(i), out);
}

ex Listing::dt(const ex& e) {
  ex out = e.diff(t);
  std::set<ex, GiNaC::ex_is_less> syms;
  symbols_of(e, syms);
  for (const ex& s : syms) {
    if (s.is_equal(t)) continue;
    ex d = e.diff(GiNaC::ex_to<GiNaC::symbol>(s));
    if (d.is_zero()) continue;
    out += d * derivative_of(GiNaC::ex_to<realsymbol>(s));
  }
  return out;
}

ex Listing::derivative_of(const realsymbol& s) {
  auto it = by_symbol.find(s);
  if (it == by_symbol.end()) {
    // <u>_dot and the implicit speeds u_<q> of second-order variables
    for (auto& [k, u] : implicit_speed)
      if (s.is_equal(u)) return implicit_dot.at(k);
    throw AlgebraError(fmt::format("'{}' cannot be differentiated", s.get_name()));
  }
  Scalar& sc = scalars.at(it->second);
  if (s.is_equal(sc.sym)) {
    if (sc.kind == ScalarKind::constant) return 0;
    if (sc.kind == ScalarKind::motion) return sc.d1;
    // a never assigned variable is a parameter: constant in time
    if (resolving && sc.kind == ScalarKind::variable && !sc.assigned) return 0;
    return derivative_variable(it->second);
  }
  if (s.is_equal(sc.d1)) return sc.d2;
  throw AlgebraError(fmt::format("the third derivative of '{}' is not supported", sc.name));
}

ex Listing::derivative_variable(const std::string& k) {
  if (auto it = dt_var.find(k); it != dt_var.end()) return it->second;
  const Scalar& x = scalars.at(k);
  if (resolving && !x.assigned) {
    if (x.kind == ScalarKind::specified)
      throw AlgebraError(fmt::format("the derivative of the specified input '{}' is used: kanegen inputs have none", x.name));
    throw AlgebraError(fmt::format("the derivative of '{}' is used but '{}' is never assigned", x.name, x.name));
  }
  std::string name = x.name + "_dt";
  realsymbol d(name);
  dt_var.emplace(k, d);
  Scalar sc(name, ScalarKind::variable, x.at);
  sc.sym = d;
  by_symbol[d] = lower(name);
  scalars.emplace(lower(name), sc);
  if (!resolving) {
    dt_pending.push_back(k);  // formed once the listing is read
    return d;
  }
  // once the listing is read, a new derivative is formed at once
  ex v = fin(dt(scalars.at(k).value));
  Scalar& ds = scalars.at(lower(name));
  ds.value = v;
  ds.assigned = true;
  ds.assigned_at = scalars.at(k).assigned_at;
  return d;
}

// ---- points --------------------------------------------------------------------------------------
Vec Listing::position(int a, int b, Where at) {
  if (a == b) return {};
  std::vector<int> prev(points.size(), -2), via(points.size(), -1);
  std::vector<int> queue{a};
  prev[a] = -1;
  for (size_t qi = 0; qi < queue.size() && prev[b] == -2; ++qi) {
    int x = queue[qi];
    for (size_t k = 0; k < pos_edges.size(); ++k) {
      const PosEdge& e = pos_edges[k];
      int y = e.a == x ? e.b : e.b == x ? e.a : -1;
      if (y < 0 || prev[y] != -2) continue;
      prev[y] = x;
      via[y] = static_cast<int>(k);
      queue.push_back(y);
    }
  }
  if (prev[b] == -2) error(at, fmt::format("the position of '{}' from '{}' is not known", points[b].name, points[a].name));
  Vec v;
  for (int x = b; x != a; x = prev[x]) {
    const PosEdge& e = pos_edges[via[x]];
    v = add(v, e.b == x ? e.v : scale(-1, e.v));
  }
  return v;
}

Vec Listing::velocity_of(int point, Where at) {
  auto it = vel.find(point);
  if (it == vel.end()) error(at, fmt::format("the velocity of '{}' is used but not defined", points[point].name));
  return it->second.v;
}

Vec Listing::fin(const Vec& v) const {
  Vec o;
  for (auto& [f, c] : v) o[f] = {fin(c[0]), fin(c[1]), fin(c[2])};
  return add(o, {});
}

}  // namespace kanegen::gen::autolev
