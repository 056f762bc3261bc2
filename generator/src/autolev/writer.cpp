// Autolev listings: the model file (see writer.h).
#include "autolev/writer.h"

#include <algorithm>
#include <functional>
#include <sstream>

#include <fmt/format.h>

namespace kanegen::gen::autolev {
namespace {

std::string quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string to_string(const ex& e) {
  std::ostringstream o;
  o << e;
  return o.str();
}

class ModelWriter {
 public:
  explicit ModelWriter(Listing& l) : l_(l) {}
  WrittenModel write();

 private:
  // text whose lines come from the listing at `at`
  void put(Where at, const std::string& text);
  std::string str(const ex& e) { return quote(to_string(l_.fin(e))); }
  std::string str3(const V3& v) { return fmt::format("[{}, {}, {}]", str(v[0]), str(v[1]), str(v[2])); }
  std::pair<int, V3> single(const Vec& v);
  std::string unit_line(const std::string& key);
  double input_of(const std::string& key, bool& found);

  void parameters();
  void coordinates();
  void inputs();
  void variables();
  void frames_and_bodies();
  void points();
  void loads();
  void outputs();
  void constraints();
  void unused_inputs();

  std::vector<std::string> variable_order();
  bool depends_on_udot(const std::string& key);
  ex inline_udot(ex e, Where at);
  std::vector<std::pair<int, std::string>> scalars_by_line();

  Listing& l_;
  std::string out_;
  std::vector<Where> origin_;
  std::set<std::string> used_inputs_;
  std::vector<std::string> var_order_;
  std::map<std::string, bool> udot_cache_;
  GiNaC::exmap udot_vars_;
};

void ModelWriter::put(Where at, const std::string& text) {
  out_ += text;
  for (char c : text)
    if (c == '\n') origin_.push_back(at);
}

// a vector as (frame, components): its one frame, or the newtonian frame
std::pair<int, V3> ModelWriter::single(const Vec& v) {
  Vec f = l_.fin(v);
  if (f.empty()) return {0, {0, 0, 0}};
  if (f.size() == 1) return {f.begin()->first, f.begin()->second};
  return {0, l_.frames.in_frame(f, 0)};
}

std::string ModelWriter::unit_line(const std::string& key) {
  auto it = l_.units.find(key);
  return it == l_.units.end() ? std::string() : "unit = " + quote(it->second) + "\n";
}

double ModelWriter::input_of(const std::string& key, bool& found) {
  auto it = l_.inputs.find(key);
  found = it != l_.inputs.end() && it->second.primes == 0;
  if (!found) return 0.0;
  used_inputs_.insert(key);
  return it->second.value;
}

std::vector<std::pair<int, std::string>> ModelWriter::scalars_by_line() {
  std::vector<std::pair<int, std::string>> byline;
  for (auto& [k, s] : l_.scalars) byline.push_back({s.at.line, k});
  std::stable_sort(byline.begin(), byline.end());
  return byline;
}

// ---- named quantities ----------------------------------------------------------------------------
// variables in an order where each comes after the variables it uses
std::vector<std::string> ModelWriter::variable_order() {
  if (!var_order_.empty()) return var_order_;
  std::map<std::string, int> state;
  std::function<void(const std::string&)> visit = [&](const std::string& k) {
    if (state[k] == 2) return;
    const Scalar& s = l_.scalars.at(k);
    if (state[k] == 1) l_.error(s.assigned_at, fmt::format("'{}' is defined in terms of itself", s.name));
    state[k] = 1;
    std::set<ex, GiNaC::ex_is_less> syms;
    Listing::symbols_of(s.value, syms);
    for (auto& x : syms) {
      auto it = l_.by_symbol.find(x);
      if (it != l_.by_symbol.end() && l_.scalars.at(it->second).assigned && x.is_equal(l_.scalars.at(it->second).sym))
        visit(it->second);
    }
    state[k] = 2;
    var_order_.push_back(k);
  };
  std::vector<std::pair<std::pair<int, int>, std::string>> byline;
  for (auto& [k, s] : l_.scalars)
    if (s.assigned) byline.push_back({{s.assigned_at.line, s.assigned_at.column}, k});
  std::sort(byline.begin(), byline.end());
  for (auto& [w, k] : byline) visit(k);
  return var_order_;
}

// does a variable (through the variables it uses) depend on u'
bool ModelWriter::depends_on_udot(const std::string& k) {
  if (auto it = udot_cache_.find(k); it != udot_cache_.end()) return it->second;
  const ex& e = l_.scalars.at(k).value;
  bool r = false;
  for (auto* m : {&l_.udot_of, &l_.implicit_dot})
    for (auto& [q, u] : *m) r = r || e.has(u);
  std::set<ex, GiNaC::ex_is_less> syms;
  Listing::symbols_of(e, syms);
  for (auto& s : syms) {
    auto it = l_.by_symbol.find(s);
    if (!r && it != l_.by_symbol.end() && it->second != k && l_.scalars.at(it->second).assigned &&
        s.is_equal(l_.scalars.at(it->second).sym))
      r = depends_on_udot(it->second);
  }
  return udot_cache_[k] = r;
}

// u'-dependent variables are outputs, not variables: write them out where they are used
ex ModelWriter::inline_udot(ex e, Where at) {
  if (udot_vars_.empty())
    for (const std::string& k : variable_order())
      if (depends_on_udot(k)) udot_vars_[l_.scalars.at(k).sym] = l_.scalars.at(k).value;
  for (int i = 0; i < 50; ++i) {
    ex n = e.subs(udot_vars_);
    if (n.is_equal(e)) return e;
    e = n;
  }
  l_.error(at, "named quantities that depend on the accelerations refer to each other in a loop");
}

// ---- the sections --------------------------------------------------------------------------------
// parameters: constants and never assigned variables, with their INPUT (or declared) values
void ModelWriter::parameters() {
  for (auto& [line, k] : scalars_by_line()) {
    Scalar& s = l_.scalars.at(k);
    if (s.assigned || s.kind == ScalarKind::motion || s.kind == ScalarKind::specified) continue;
    bool found = false;
    double v = input_of(k, found);
    if (!found && s.default_value) v = *s.default_value, found = true;
    std::string no_value = found ? "" : " (no INPUT value: default 0)";
    if (s.kind == ScalarKind::variable)
      l_.warn(s.at, fmt::format("variable '{}' is never assigned: imported as a parameter{}", s.name, no_value));
    else if (!found)
      l_.warn(s.at, fmt::format("'{}' has no INPUT value: default 0", s.name));
    put(s.at, fmt::format("\n[[parameter]]\nname = {}\nvalue = {:.17g}\n{}", quote(s.name), v, unit_line(k)));
  }
}

void ModelWriter::coordinates() {
  for (auto& k : l_.order) {
    Scalar& s = l_.scalars.at(k);
    const ex& g = l_.coordinate[k];
    const std::string& speed = l_.speed_of.at(k);
    std::string speed_key = lower(speed);
    bool found = false;
    double q0 = input_of(k, found);
    double u0 = input_of(speed_key, found);
    if (auto it = l_.inputs.find(k + "'"); it != l_.inputs.end()) {
      // INPUT q' = v: the initial speed that gives q' = v (when q' is the speed)
      used_inputs_.insert(k + "'");
      if (g.is_equal(l_.implicit_speed.count(k) ? ex(l_.implicit_speed.at(k)) : ex(l_.scalars.at(speed_key).sym))) u0 = it->second.value;
      else l_.warn(it->second.at, fmt::format("INPUT {}': q' is not a speed here; set the speed '{}' instead", s.name, speed));
    }
    std::string text = fmt::format("\n[[coordinate]]\nname = {}\nspeed = {}\n", quote(s.name), quote(speed));
    ex speed_sym = l_.implicit_speed.count(k) ? ex(l_.implicit_speed.at(k)) : ex(l_.scalars.at(speed_key).sym);
    if (!g.is_equal(speed_sym)) text += "qdot = " + str(g) + "\n";
    if (q0 != 0) text += fmt::format("initial = {:.17g}\n", q0);
    if (u0 != 0) text += fmt::format("initial_speed = {:.17g}\n", u0);
    put(s.at, text + unit_line(k));
  }
}

// inputs: specified and never assigned
void ModelWriter::inputs() {
  for (auto& [line, k] : scalars_by_line()) {
    Scalar& s = l_.scalars.at(k);
    if (s.kind != ScalarKind::specified || s.assigned) continue;
    put(s.at, fmt::format("\n[[input]]\nname = {}\n{}", quote(s.name), unit_line(k)));
  }
}

// variables (u'-free) in dependency order, marked output = true when an OUTPUT list names them
void ModelWriter::variables() {
  std::set<std::string> listed;
  for (auto& out : l_.outputs) listed.insert(lower(out.first));
  for (const std::string& k : variable_order()) {
    Scalar& s = l_.scalars.at(k);
    if (depends_on_udot(k)) continue;
    put(s.assigned_at, fmt::format("\n[[variable]]\nname = {}\nexpr = {}\n{}{}", quote(s.name), str(s.value),
                                   listed.count(k) ? "output = true\n" : "", unit_line(k)));
  }
}

// frames and bodies, oriented along the SIMPROT tree
void ModelWriter::frames_and_bodies() {
  for (int f = 1; f < l_.frames.size(); ++f) {
    Place& pl = *l_.place(l_.frame_name(f));
    Where at = l_.frame_at[f];
    std::pair<int, ex> rot;
    try {
      rot = l_.frames.rotation_from_parent(f);
    } catch (const AlgebraError& e) {
      l_.error(at, e.what());
    }
    std::string rotation = fmt::format("[[\"{}\", {}]]", static_cast<char>('x' + rot.first), str(rot.second));
    std::string parent = quote(l_.frame_name(l_.frames.parent(f)));
    if (pl.kind == PlaceKind::frame) {
      put(at, fmt::format("\n[[frame]]\nname = {}\nparent = {}\nrotations = {}\n", quote(pl.name), parent, rotation));
      continue;
    }
    BodyInfo& b = l_.bodies[l_.body_index.at(lower(pl.name))];
    if (!b.has_mass) l_.error(at, fmt::format("body '{}' has no MASS", b.name));
    if (l_.tree_parent.empty() || l_.tree_parent[b.point] == -2)
      l_.error(at, fmt::format("the mass centre '{}' of body '{}' is never placed", l_.points[b.point].name, b.name));
    std::string text = fmt::format("\n[[body]]\nname = {}\nmass = {}\nparent = {}\nrotations = {}\nmass_centre_point = {}\n",
                                   quote(b.name), str(b.mass), parent, rotation, quote(l_.points[b.point].name));
    static const char* comp[6] = {"xx", "yy", "zz", "xy", "yz", "zx"};
    std::vector<std::string> in;
    for (int k = 0; k < 6; ++k)
      if (!b.inertia[k].is_zero()) in.push_back(fmt::format("{} = {}", comp[k], str(b.inertia[k])));
    if (!in.empty()) text += fmt::format("inertia = {{ {} }}\n", fmt::join(in, ", "));
    put(at, text);
  }
  for (auto& b : l_.bodies) {
    if (!b.particle) continue;
    if (!b.has_mass) l_.error(b.at, fmt::format("particle '{}' has no MASS", b.name));
    if (l_.tree_parent.empty() || l_.tree_parent[b.point] == -2)
      l_.error(b.at, fmt::format("particle '{}' is never placed", b.name));
    put(b.at, fmt::format("\n[[body]]\nname = {}\nmass = {}\nparent = {}\nmass_centre_point = {}\n", quote(b.name),
                          str(b.mass), quote(l_.frame_name(0)), quote(b.name)));
  }
}

// points along the relation tree, each from the nearest exact point on the way to the root
void ModelWriter::points() {
  for (int p : l_.tree_order) {
    const PointInfo& pt = l_.points[p];
    if (pt.from_cm) continue;
    if (p == l_.root) {
      put(pt.at, fmt::format("\n[[point]]\nname = {}\nframe = {}\n", quote(pt.name), quote(l_.frame_name(0))));
      continue;
    }
    int base = l_.tree_parent[p];
    Vec rel = l_.tree_vec[p];
    while (base != l_.root && !l_.exact[base]) {
      rel = add(l_.tree_vec[base], rel);
      base = l_.tree_parent[base];
    }
    auto [frame, comps] = single(rel);
    std::string text = fmt::format("\n[[point]]\nname = {}\nfrom = {}\nframe = {}\nposition = {}\n", quote(pt.name),
                                   quote(l_.points[base].name), quote(l_.frame_name(frame)), str3(comps));
    if (!l_.exact[p]) {
      const KinDef& v = l_.vel.at(p);
      Vec a = l_.acc.count(p) ? l_.acc.at(p).v : l_.dt(v.v, 0);
      V3 ac = l_.frames.in_frame(l_.fin(a), 0);
      for (auto& c : ac) c = inline_udot(c, v.at);
      text += fmt::format("velocity = {}   # as written: {}\nacceleration = {}\n",
                          str3(l_.frames.in_frame(l_.fin(v.v), 0)), v.how, str3(ac));
    }
    put(pt.at, text);
  }
  for (size_t p = 0; p < l_.points.size(); ++p)
    if (l_.tree_parent[p] == -2 && !l_.points[p].from_cm)
      l_.warn(l_.points[p].at, fmt::format("point '{}' is declared but never placed: not imported", l_.points[p].name));
}

void ModelWriter::loads() {
  int n = 0;
  for (const Load& ld : l_.loads) {
    auto [frame, comps] = single(ld.v);
    ++n;
    std::string text;
    if (ld.torque)
      text = fmt::format("\n[[torque]]\nname = {}\nbody = {}", quote(fmt::format("torque{}_line{}", n, ld.at.line)),
                         quote(l_.frame_name(ld.on)));
    else
      text = fmt::format("\n[[force]]\nname = {}\npoint = {}", quote(fmt::format("force{}_line{}", n, ld.at.line)),
                         quote(l_.points[ld.on].name));
    text += fmt::format("\nframe = {}\nvector = {}\n", quote(l_.frame_name(frame)), str3(comps));
    if (ld.reaction >= 0)
      text += "reaction = " + quote(ld.torque ? l_.frame_name(ld.reaction) : l_.points[ld.reaction].name) + "\n";
    put(ld.at, text + "description = " + quote(ld.text) + "\n");
  }
}

// u'-dependent variables are outputs (in dependency order)
void ModelWriter::outputs() {
  std::set<std::string> noted;
  for (auto& [nm, at] : l_.outputs) {
    Scalar* s = l_.scalar(nm);
    if (!s && l_.skipped.count(lower(nm))) continue;  // left out (--permissive)
    if (!s) l_.error(at, fmt::format("OUTPUT '{}' is not a known quantity", nm));
    if (!s->assigned && noted.insert(lower(nm)).second)
      l_.note(at, fmt::format("output '{}' is a coordinate, speed, parameter or input (not an output)", nm));
  }
  for (const std::string& k : variable_order()) {
    if (!depends_on_udot(k)) continue;
    const Scalar& s = l_.scalars.at(k);
    put(s.assigned_at, fmt::format("\n[[output]]\nname = {}\nexpr = {}\n", quote(s.name), str(s.value)));
  }
}

// DEPENDENT[i] = f with CONSTRAIN(DEPENDENT[...]): motion constraints, the i-th row's dependent
// speed the i-th named
void ModelWriter::constraints() {
  if (l_.dependent_rows.empty() && l_.dependent_speeds.empty()) return;
  if (l_.dependent_rows.size() != l_.dependent_speeds.size())
    l_.error(l_.constrain_at.line ? l_.constrain_at : l_.dependent_rows.front().second,
             fmt::format("CONSTRAIN names {} dependent speeds for {} DEPENDENT rows", l_.dependent_speeds.size(),
                         l_.dependent_rows.size()));
  for (size_t i = 0; i < l_.dependent_rows.size(); ++i) {
    const auto& [key, at] = l_.dependent_speeds[i];
    std::string speed;
    std::string base = key.substr(0, key.find('\''));
    if (key != base && l_.speed_of.count(base)) speed = l_.speed_of.at(base);  // q' of a coordinate: its speed
    else if (key == base && l_.scalars.count(key)) speed = l_.scalars.at(key).name;
    else l_.error(at, fmt::format("CONSTRAIN: '{}' is not a speed of the listing", key));
    const Scalar& row = l_.scalars.at(l_.dependent_rows[i].first);
    put(l_.dependent_rows[i].second, fmt::format("\n[[constraint]]\nname = {}\ntype = \"motion\"\nexpr = {}\nspeeds = [{}]\n",
                                                 quote(row.name), quote(row.name), quote(speed)));
  }
}

void ModelWriter::unused_inputs() {
  for (auto& [k, v] : l_.inputs) {
    if (used_inputs_.count(k)) continue;
    Scalar* s = l_.scalar(k.substr(0, k.find('\'')));
    if (s && s->assigned) l_.warn(v.at, fmt::format("INPUT '{}' sets a quantity that is assigned an expression: ignored", s->name));
    else if (s && s->kind == ScalarKind::specified)
      l_.warn(v.at, fmt::format("INPUT '{}': a specified input takes its value when the model runs: ignored", s->name));
    else if (s) l_.warn(v.at, fmt::format("INPUT '{}' is not used", s->name));
    else l_.warn(v.at, fmt::format("INPUT '{}' names nothing the listing declares: ignored", k));
  }
}

WrittenModel ModelWriter::write() {
  std::string stem = l_.path;
  if (auto s = stem.find_last_of('/'); s != std::string::npos) stem = stem.substr(s + 1);
  if (auto d = stem.rfind('.'); d != std::string::npos) stem = stem.substr(0, d);
  std::string name;
  for (char c : stem) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) name = "m_" + name;
  Where top{1, 1};
  put(top, fmt::format("name = {}\ndescription = {}\nnewtonian = {}\n", quote(name),
                       quote("imported from the Autolev listing " + stem + ".al"), quote(l_.frame_name(0))));
  if (l_.has_gravity) put(top, "gravity = " + str3(l_.frames.in_frame(l_.fin(l_.gravity), 0)) + "\n");
  parameters();
  coordinates();
  inputs();
  variables();
  frames_and_bodies();
  points();
  loads();
  outputs();
  constraints();
  unused_inputs();
  // the header: what the import reported, in the listing's order
  std::string head = fmt::format("# generated from {} by kanegen import-autolev: do not edit\n"
                                 "# the listing as written (see docs/autolev-import.md); what the import reported:\n",
                                 l_.path);
  for (auto& w : l_.formatted(l_.warnings)) head += "#   " + w + "\n";
  for (auto& n : l_.formatted(l_.notes)) head += "#   note: " + n + "\n";
  if (!l_.settings.empty()) head += fmt::format("# listing settings (not used): {}\n", fmt::join(l_.settings, ", "));
  WrittenModel m;
  m.toml = head + out_;
  m.origin.assign(static_cast<size_t>(std::count(head.begin(), head.end(), '\n')), top);
  m.origin.insert(m.origin.end(), origin_.begin(), origin_.end());
  return m;
}

}  // namespace

WrittenModel write_model(Listing& l) {
  try {
    return ModelWriter(l).write();
  } catch (const AlgebraError& e) {
    l.error(l.here, e.what());
  }
}

}  // namespace kanegen::gen::autolev
