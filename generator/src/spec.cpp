// model file -> ModelSpec: parse TOML, merge includes/overrides/removals, type every field.
#include "kanegen/gen/spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <list>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

namespace kanegen::gen {

std::string SourceLoc::str() const { return fmt::format("{}:{}:{}", file, line, column); }

ModelError::ModelError(const SourceLoc& where, const std::string& what)
    : std::runtime_error(where.str() + ": " + what), where_(where), what_only_(what) {}

ModelError::ModelError(const SourceLoc& where, const std::string& what, const std::string& message)
    : std::runtime_error(message), where_(where), what_only_(what) {}

namespace {
std::string joined(const std::vector<ModelError>& errors) {
  std::string all;
  for (const auto& e : errors) all += (all.empty() ? "" : "\n") + std::string(e.what());
  return all;
}
}  // namespace

ModelErrors::ModelErrors(std::vector<ModelError> errors)
    : ModelError(errors.at(0).where(), errors.at(0).what_only(), joined(errors)), errors_(std::move(errors)) {}

namespace {

namespace fs = std::filesystem;

// the element kinds a model file holds, in the order they are merged
const std::vector<std::string> kKinds = {"parameter", "constant", "coordinate", "input",  "variable",
                                         "frame",     "body",     "point",      "joint",  "force",
                                         "torque",    "spring",   "torsional_spring", "output", "output_group",
                                         "constraint"};

SourceLoc loc_of(const toml::node& n, const std::string& fallback_file) {
  const auto& s = n.source();
  SourceLoc l;
  l.file = s.path ? *s.path : fallback_file;
  l.line = static_cast<int>(s.begin.line);
  l.column = static_cast<int>(s.begin.column);
  return l;
}

// one named element of some kind, as merged so far: its fields point into the parsed files
// (which Merged keeps alive), so every value keeps its source position
struct Element {
  std::string kind, name;
  std::vector<std::pair<std::string, const toml::node*>> fields;
  SourceLoc loc;

  const toml::node* get(const std::string& key) const {
    for (const auto& [k, n] : fields)
      if (k == key) return n;
    return nullptr;
  }
  void set(const std::string& key, const toml::node* n) {
    for (auto& [k, v] : fields)
      if (k == key) {
        v = n;
        return;
      }
    fields.emplace_back(key, n);
  }
  static std::vector<std::pair<std::string, const toml::node*>> of(const toml::table& t) {
    std::vector<std::pair<std::string, const toml::node*>> f;
    for (auto&& [k, v] : t) f.emplace_back(std::string(k.str()), &v);
    return f;
  }
};

struct Merged {
  std::map<std::string, std::vector<Element>> by_kind;  // kind -> elements in order
  std::map<std::string, const toml::node*> top;         // scalar top-level keys
  std::vector<std::string> files;
  std::list<toml::table> roots;                         // every parsed file, alive to the end
  std::vector<std::pair<std::string, const toml::node*>> fixed;  // [fix] entries, in order
};

// typed field access with "file:line:col: what" errors
class Fields {
 public:
  Fields(const Element& e) : e_(e) {}

  const toml::node* node(const std::string& key) const { return e_.get(key); }
  SourceLoc loc(const std::string& key) const {
    const toml::node* n = node(key);
    return n ? loc_of(*n, e_.loc.file) : e_.loc;
  }
  bool has(const std::string& key) const { return node(key) != nullptr; }

  std::string str(const std::string& key, const std::string& def = "", bool required = false) const {
    const toml::node* n = node(key);
    if (!n) {
      if (required) throw ModelError(e_.loc, fmt::format("{} '{}': missing '{}'", e_.kind, e_.name, key));
      return def;
    }
    if (!n->is_string())
      throw ModelError(loc(key), fmt::format("{} '{}': '{}' must be a string", e_.kind, e_.name, key));
    return std::string(*n->as_string());
  }
  double number(const std::string& key, double def) const {
    const toml::node* n = node(key);
    if (!n) return def;
    if (n->is_integer()) return static_cast<double>(n->as_integer()->get());
    if (n->is_floating_point() && std::isfinite(n->as_floating_point()->get())) return n->as_floating_point()->get();
    throw ModelError(loc(key), fmt::format("{} '{}': '{}' must be a finite number", e_.kind, e_.name, key));
  }
  bool boolean(const std::string& key) const {
    const toml::node* n = node(key);
    if (!n) return false;
    if (!n->is_boolean())
      throw ModelError(loc(key), fmt::format("{} '{}': '{}' must be true or false", e_.kind, e_.name, key));
    return n->as_boolean()->get();
  }
  // a string or a number, as expression text
  ExprText expr_of(const toml::node& n, const std::string& what) const {
    ExprText x;
    x.loc = loc_of(n, e_.loc.file);
    if (n.is_string()) {
      x.text = std::string(*n.as_string());
      if (x.text.find_first_not_of(" \t") == std::string::npos)
        throw ModelError(x.loc, fmt::format("{} '{}': {} is an empty expression", e_.kind, e_.name, what));
    } else if (n.is_integer()) {
      x.text = std::to_string(n.as_integer()->get());
    } else if (n.is_floating_point()) {
      if (!std::isfinite(n.as_floating_point()->get()))
        throw ModelError(x.loc, fmt::format("{} '{}': {} must be finite", e_.kind, e_.name, what));
      x.text = fmt::format("{:.17g}", n.as_floating_point()->get());
    } else {
      throw ModelError(x.loc, fmt::format("{} '{}': {} must be an expression (a string or a number)",
                                          e_.kind, e_.name, what));
    }
    return x;
  }
  ExprText expr(const std::string& key, bool required = false, const std::string& def = "") const {
    const toml::node* n = node(key);
    if (!n) {
      if (required) throw ModelError(e_.loc, fmt::format("{} '{}': missing '{}'", e_.kind, e_.name, key));
      return ExprText{def, e_.loc};
    }
    return expr_of(*n, "'" + key + "'");
  }
  const toml::array& array(const std::string& key) const {
    const toml::node* n = node(key);
    if (!n || !n->is_array())
      throw ModelError(loc(key), fmt::format("{} '{}': '{}' must be an array", e_.kind, e_.name, key));
    return *n->as_array();
  }
  Vec3Text vec3(const std::string& key, bool required = false) const {
    Vec3Text v;
    if (!has(key)) {
      if (required) throw ModelError(e_.loc, fmt::format("{} '{}': missing '{}'", e_.kind, e_.name, key));
      for (auto& c : v) c = ExprText{"0", e_.loc};
      return v;
    }
    const toml::array& a = array(key);
    if (a.size() != 3)
      throw ModelError(loc(key), fmt::format("{} '{}': '{}' must have 3 components, has {}", e_.kind,
                                             e_.name, key, a.size()));
    for (size_t i = 0; i < 3; ++i) v[i] = expr_of(*a.get(i), fmt::format("'{}' component {}", key, i + 1));
    return v;
  }
  std::vector<std::string> strings(const std::string& key) const {
    std::vector<std::string> out;
    if (!has(key)) return out;
    const toml::array& a = array(key);
    for (size_t i = 0; i < a.size(); ++i) {
      if (!a.get(i)->is_string())
        throw ModelError(loc_of(*a.get(i), e_.loc.file),
                         fmt::format("{} '{}': '{}' must hold names (strings)", e_.kind, e_.name, key));
      out.emplace_back(*a.get(i)->as_string());
    }
    return out;
  }
  std::vector<ExprText> exprs(const std::string& key) const {
    std::vector<ExprText> out;
    if (!has(key)) return out;
    const toml::array& a = array(key);
    for (size_t i = 0; i < a.size(); ++i) out.push_back(expr_of(*a.get(i), fmt::format("'{}' entry {}", key, i + 1)));
    return out;
  }
  char axis(const std::string& key, char def) const {
    std::string s = str(key, std::string(1, def));
    if (s.size() != 1 || (s[0] != 'x' && s[0] != 'y' && s[0] != 'z'))
      throw ModelError(loc(key), fmt::format("{} '{}': '{}' must be \"x\", \"y\" or \"z\", not \"{}\"", e_.kind,
                                             e_.name, key, s));
    return s[0];
  }
  std::vector<RotationSpec> rotations(const std::string& key) const {
    std::vector<RotationSpec> out;
    if (!has(key)) return out;
    const toml::array& a = array(key);
    for (size_t i = 0; i < a.size(); ++i) {
      const toml::node* r = a.get(i);
      const toml::array* pair = r->as_array();
      if (!pair || pair->size() != 2 || !pair->get(0)->is_string())
        throw ModelError(loc_of(*r, e_.loc.file),
                         fmt::format("{} '{}': each of '{}' must be [\"axis\", \"angle\"]", e_.kind, e_.name, key));
      std::string ax(*pair->get(0)->as_string());
      if (ax != "x" && ax != "y" && ax != "z")
        throw ModelError(loc_of(*pair->get(0), e_.loc.file),
                         fmt::format("{} '{}': rotation axis must be \"x\", \"y\" or \"z\", not \"{}\"", e_.kind,
                                     e_.name, ax));
      out.push_back(RotationSpec{ax[0], expr_of(*pair->get(1), "rotation angle")});
    }
    return out;
  }
  // reject keys nobody reads (a typo must not pass silently)
  void only(std::initializer_list<const char*> keys) const {
    std::set<std::string> ok(keys.begin(), keys.end());
    ok.insert({"name", "override", "replace", "description"});
    for (const auto& [k, v] : e_.fields) {
      if (!ok.count(k)) throw ModelError(loc_of(*v, e_.loc.file), fmt::format("{} '{}': unknown key '{}'", e_.kind, e_.name, k));
    }
  }

 private:
  const Element& e_;
};

void merge_file(const std::string& path, const std::string* text, Merged& m, std::vector<std::string>& stack,
                const SourceLoc& included_from);

// parse one file (or text), then merge its includes and elements into m
void merge_table(const toml::table& root, const std::string& path, Merged& m, std::vector<std::string>& stack) {
  // includes first, in order
  if (const toml::node* inc = root.get("include")) {
    std::vector<const toml::node*> items;
    if (inc->is_string()) {
      items.push_back(inc);
    } else if (inc->is_array()) {
      for (const auto& n : *inc->as_array()) items.push_back(&n);
    } else {
      throw ModelError(loc_of(*inc, path), "'include' must be a file name or a list of file names");
    }
    for (const toml::node* n : items) {
      if (!n->is_string()) throw ModelError(loc_of(*n, path), "'include' must hold file names (strings)");
      fs::path p = fs::path(path).parent_path() / std::string(*n->as_string());
      merge_file(p.lexically_normal().string(), nullptr, m, stack, loc_of(*n, path));
    }
  }

  // top-level scalars: later files override earlier ones
  static const std::set<std::string> kTop = {"name", "description", "newtonian", "gravity", "include", "remove", "fix"};
  for (auto&& [k, v] : root) {
    std::string key(k.str());
    bool is_kind = std::find(kKinds.begin(), kKinds.end(), key) != kKinds.end();
    if (!is_kind && !kTop.count(key))
      throw ModelError(loc_of(v, path), fmt::format("unknown top-level key '{}' (element kinds are written "
                                                    "[[parameter]], [[body]], ...)", key));
    // the model's name is its own file's (a variant must not take its base's name)
    if (key == "name" && stack.size() > 1) continue;
    if (!is_kind && key != "include" && key != "remove" && key != "fix") m.top[key] = &v;
  }

  // elements: add, override (merge fields) or replace, by kind and name
  for (const std::string& kind : kKinds) {
    const toml::node* n = root.get(kind);
    if (!n) continue;
    const toml::array* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables())
      throw ModelError(loc_of(*n, path), fmt::format("'{}' must be written as [[{}]] tables", kind, kind));
    std::set<std::string> seen_here;
    auto& list = m.by_kind[kind];
    for (const toml::node& item : *arr) {
      const toml::table& t = *item.as_table();
      SourceLoc l = loc_of(item, path);
      const toml::node* nm = t.get("name");
      if (!nm || !nm->is_string()) throw ModelError(l, fmt::format("[[{}]] without a name", kind));
      std::string name(*nm->as_string());
      l = loc_of(*nm, path);
      if (!seen_here.insert(name).second)
        throw ModelError(l, fmt::format("duplicate {} name '{}'", kind, name));
      bool ov = t.get("override") && t.get("override")->value_or(false);
      bool rp = t.get("replace") && t.get("replace")->value_or(false);
      auto it = std::find_if(list.begin(), list.end(), [&](const Element& e) { return e.name == name; });
      if (it == list.end()) {
        if (ov || rp)
          throw ModelError(l, fmt::format("{} '{}' is marked {} but no included file defines it", kind, name,
                                          ov ? "override" : "replace"));
        list.push_back(Element{kind, name, Element::of(t), l});
      } else if (ov) {
        for (auto&& [k, v] : t) {
          std::string key(k.str());
          if (key != "drop") it->set(key, &v);
        }
        // drop = ["key", ...]: fields of the included element that no longer apply
        if (const toml::node* d = t.get("drop")) {
          if (!d->is_array()) throw ModelError(loc_of(*d, path), "'drop' must be a list of keys");
          for (const toml::node& k : *d->as_array()) {
            if (!k.is_string()) throw ModelError(loc_of(k, path), "'drop' must be a list of keys");
            std::string key(*k.as_string());
            auto f = std::find_if(it->fields.begin(), it->fields.end(), [&](const auto& x) { return x.first == key; });
            if (f == it->fields.end())
              throw ModelError(loc_of(k, path), fmt::format("drop: {} '{}' has no key '{}'", kind, name, key));
            it->fields.erase(f);
          }
        }
      } else if (rp) {
        it->fields = Element::of(t);
        it->loc = l;
      } else {
        throw ModelError(l, fmt::format("duplicate {} name '{}' (first defined at {}); write override = true or "
                                        "replace = true to change an included element",
                                        kind, name, it->loc.str()));
      }
    }
  }

  // frozen coordinates
  if (const toml::node* fx = root.get("fix")) {
    if (!fx->is_table()) throw ModelError(loc_of(*fx, path), "'fix' must be a table: [fix] coordinate = value");
    for (auto&& [k, v] : *fx->as_table()) {
      if (!v.is_number() || (v.is_floating_point() && !std::isfinite(v.as_floating_point()->get())))
        throw ModelError(loc_of(v, path), fmt::format("fix: '{}' must be a finite number", std::string(k.str())));
      std::string name(k.str());
      auto it = std::find_if(m.fixed.begin(), m.fixed.end(), [&](const auto& e) { return e.first == name; });
      if (it != m.fixed.end()) {
        it->second = &v;
      } else {
        m.fixed.emplace_back(name, &v);
      }
    }
  }

  // removals
  if (const toml::node* rm = root.get("remove")) {
    if (!rm->is_table()) throw ModelError(loc_of(*rm, path), "'remove' must be a table: [remove] kind = [names]");
    for (auto&& [k, v] : *rm->as_table()) {
      std::string kind(k.str());
      if (kind == "fix") {  // coordinates the included files froze move again
        if (!v.is_array()) throw ModelError(loc_of(v, path), "remove: 'fix' must be a list of coordinate names");
        for (const toml::node& nm : *v.as_array()) {
          if (!nm.is_string()) throw ModelError(loc_of(nm, path), "remove: names must be strings");
          const std::string name(*nm.as_string());
          auto it = std::find_if(m.fixed.begin(), m.fixed.end(), [&](const auto& e) { return e.first == name; });
          if (it == m.fixed.end())
            throw ModelError(loc_of(nm, path), fmt::format("remove: no included file fixes '{}'", name));
          m.fixed.erase(it);
        }
        continue;
      }
      if (std::find(kKinds.begin(), kKinds.end(), kind) == kKinds.end())
        throw ModelError(loc_of(v, path), fmt::format("remove: unknown element kind '{}'", kind));
      if (!v.is_array()) throw ModelError(loc_of(v, path), fmt::format("remove: '{}' must be a list of names", kind));
      auto& list = m.by_kind[kind];
      for (const toml::node& nm : *v.as_array()) {
        if (!nm.is_string()) throw ModelError(loc_of(nm, path), "remove: names must be strings");
        std::string name(*nm.as_string());
        auto it = std::find_if(list.begin(), list.end(), [&](const Element& e) { return e.name == name; });
        if (it == list.end())
          throw ModelError(loc_of(nm, path), fmt::format("remove: there is no {} named '{}'", kind, name));
        list.erase(it);
      }
    }
  }
}

void merge_file(const std::string& path, const std::string* text, Merged& m, std::vector<std::string>& stack,
                const SourceLoc& included_from) {
  if (std::find(stack.begin(), stack.end(), path) != stack.end())
    throw ModelError(included_from, fmt::format("'{}' includes itself (through {})", path, stack.back()));
  // a file included twice (a diamond of includes) is merged once
  if (std::find(m.files.begin(), m.files.end(), path) != m.files.end()) return;
  m.roots.emplace_back();
  toml::table& root = m.roots.back();
  try {
    if (text) {
      root = toml::parse(*text, path);
    } else {
      std::ifstream f(path, std::ios::binary);
      if (!f) {
        if (included_from.file.empty()) throw ModelError(SourceLoc{path, 0, 0}, "cannot open the model file");
        throw ModelError(included_from, fmt::format("cannot open included file '{}'", path));
      }
      std::stringstream ss;
      ss << f.rdbuf();
      root = toml::parse(ss.str(), path);
    }
  } catch (const toml::parse_error& e) {
    SourceLoc l{path, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column)};
    throw ModelError(l, fmt::format("TOML syntax error: {}", e.description()));
  }
  m.files.push_back(path);
  stack.push_back(path);
  merge_table(root, path, m, stack);
  stack.pop_back();
}

JointType joint_type(const Fields& f, const std::string& name) {
  std::string t = f.str("type", "", true);
  if (t == "pin") return JointType::pin;
  if (t == "slider") return JointType::slider;
  if (t == "planar") return JointType::planar;
  if (t == "weld") return JointType::weld;
  if (t == "compliant") return JointType::compliant;
  if (t == "spherical") return JointType::spherical;
  throw ModelError(f.loc("type"), fmt::format("joint '{}': unknown type '{}' (pin, slider, planar, weld, "
                                              "compliant, spherical)", name, t));
}

LocationSpec location(const Fields& f) {
  LocationSpec l;
  l.loc = f.loc("location");
  if (f.has("location") && f.node("location")->is_string()) {
    l.point = f.str("location");
  } else {
    l.vector = f.vec3("location");
  }
  return l;
}

std::vector<char> components(const Fields& f, const std::string& owner) {
  std::vector<char> out;
  for (const std::string& c : f.strings("components")) {
    if (c != "x" && c != "y" && c != "z")
      throw ModelError(f.loc("components"), fmt::format("output '{}': components are \"x\", \"y\", \"z\"", owner));
    out.push_back(c[0]);
  }
  if (out.empty()) out = {'x', 'y', 'z'};
  return out;
}

// run one element's typing; its error is kept so that every element's is reported at once
template <class Step>
void collect(std::vector<ModelError>& errors, Step&& step) {
  try {
    step();
  } catch (const ModelError& e) {
    errors.push_back(e);
  }
}

// the keys each quantity takes beside name, quantity and description; any other is an error
const std::map<std::string, std::set<std::string>>& output_keys() {
  static const std::set<std::string> point = {"point", "frame", "components"};
  static const std::set<std::string> bodies = {"body", "bodies", "subtree", "frame", "components"};
  static const std::set<std::string> scalar_of_bodies = {"body", "bodies", "subtree"};
  static const std::map<std::string, std::set<std::string>> keys = {
      {"position", point},
      {"velocity", point},
      {"acceleration", point},
      {"angular_velocity", {"body", "frame", "components"}},
      {"mass_centre_position", bodies},
      {"mass_centre_velocity", bodies},
      {"mass_centre_acceleration", bodies},
      {"linear_momentum", bodies},
      {"angular_momentum", {"body", "bodies", "subtree", "point", "frame", "components"}},
      {"kinetic_energy", scalar_of_bodies},
      {"gravity_energy", scalar_of_bodies},
      {"elastic_energy", {}}};
  return keys;
}

OutputSpec output_spec(const Element& e, const std::string& newtonian) {
  Fields f(e);
  f.only({"expr", "quantity", "point", "body", "bodies", "subtree", "frame", "components"});
  OutputSpec o;
  o.name = e.name;
  o.loc = e.loc;
  if (f.has("expr") == f.has("quantity"))
    throw ModelError(e.loc, fmt::format("output '{}': give exactly one of 'expr' and 'quantity'", e.name));
  o.expr = f.expr("expr");
  o.quantity = f.str("quantity");
  std::set<std::string> allowed;
  if (o.quantity.empty()) {
    allowed = {"expr"};
  } else {
    auto k = output_keys().find(o.quantity);
    if (k == output_keys().end()) {
      std::string known;
      for (const auto& [name, keys] : output_keys()) known += (known.empty() ? "" : ", ") + name;
      throw ModelError(f.loc("quantity"), fmt::format("output '{}': unknown quantity '{}' ({})", e.name, o.quantity, known));
    }
    allowed = k->second;
    allowed.insert("quantity");
  }
  for (const char* key : {"expr", "quantity", "point", "body", "bodies", "subtree", "frame", "components"})
    if (f.has(key) && !allowed.count(key))
      throw ModelError(f.loc(key), fmt::format("output '{}': '{}' does not apply to {}", e.name, key,
                                               o.quantity.empty() ? "an expression" : "quantity '" + o.quantity + "'"));
  int selections = f.has("bodies") + f.has("subtree") + (f.has("body") && o.quantity != "angular_velocity");
  if (selections > 1)
    throw ModelError(e.loc, fmt::format("output '{}': give at most one of 'body', 'bodies' and 'subtree'", e.name));
  o.point = f.str("point");
  o.body = f.str("body");
  o.bodies = f.strings("bodies");
  if (f.has("bodies") && o.bodies.empty())
    throw ModelError(f.loc("bodies"), fmt::format("output '{}': 'bodies' names no body", e.name));
  o.subtree = f.str("subtree");
  o.frame = f.str("frame", newtonian);
  o.components = components(f, e.name);
  for (const char* key : {"point", "body", "bodies", "subtree", "frame"})
    if (f.has(key)) o.key_loc[key] = f.loc(key);
  return o;
}

// [[constraint]]: the keys of its type only
ConstraintSpec constraint_spec(const Element& e) {
  Fields f(e);
  f.only({"type", "expr", "coordinate", "speeds", "body", "centre", "axis", "radius", "normal", "stabilisation"});
  ConstraintSpec c;
  c.name = e.name;
  c.loc = e.loc;
  c.type = f.str("type", "", true);
  static const std::map<std::string, std::set<std::string>> keys = {
      {"configuration", {"expr", "coordinate", "speeds", "stabilisation"}},
      {"motion", {"expr", "speeds"}},
      {"rolling", {"coordinate", "speeds", "body", "centre", "axis", "radius", "normal", "stabilisation"}}};
  auto k = keys.find(c.type);
  if (k == keys.end())
    throw ModelError(f.loc("type"), fmt::format("constraint '{}': unknown type '{}' (configuration, motion, rolling)",
                                                e.name, c.type));
  for (const char* key : {"expr", "coordinate", "speeds", "body", "centre", "axis", "radius", "normal", "stabilisation"}) {
    if (!f.has(key)) continue;
    if (!k->second.count(key))
      throw ModelError(f.loc(key), fmt::format("constraint '{}': '{}' does not apply to a {} constraint", e.name, key,
                                               c.type));
    c.key_loc[key] = f.loc(key);
  }
  c.expr = f.expr("expr", c.type != "rolling");
  c.coordinate = f.str("coordinate", "", c.type == "configuration");
  c.speeds = f.strings("speeds");
  c.body = f.str("body", "", c.type == "rolling");
  c.centre = f.str("centre");
  c.axis = f.axis("axis", 'y');
  c.radius = f.expr("radius", c.type == "rolling");
  c.normal = f.str("normal", "z");
  c.stabilisation = f.number("stabilisation", 10);
  if (!(c.stabilisation >= 0))
    throw ModelError(f.loc("stabilisation"), fmt::format("constraint '{}': 'stabilisation' is a rate >= 0 (1/s)", e.name));
  static const std::set<std::string> normals = {"x", "y", "z", "-x", "-y", "-z"};
  if (!normals.count(c.normal))
    throw ModelError(f.loc("normal"), fmt::format("constraint '{}': 'normal' is a newtonian axis: x, y, z, -x, -y or -z",
                                                  e.name));
  size_t want_min = c.type == "rolling" ? 2 : (c.type == "configuration" ? 0 : 1);
  size_t want_max = c.type == "rolling" ? 3 : 1;
  if (c.speeds.size() < want_min || c.speeds.size() > want_max)
    throw ModelError(f.has("speeds") ? f.loc("speeds") : e.loc,
                     fmt::format("constraint '{}': a {} constraint names {} dependent speed{} in 'speeds'", e.name, c.type,
                                 c.type == "rolling" ? "2 (in-plane) or 3 (and normal)" : "1",
                                 c.type == "rolling" ? "s" : ""));
  if (c.type == "rolling" && !c.coordinate.empty() && c.speeds.size() != 3)
    throw ModelError(f.loc("coordinate"), fmt::format("constraint '{}': a contact held on the plane by 'coordinate' "
                                                      "needs a third dependent speed (the normal one)", e.name));
  return c;
}

ModelSpec build_spec(Merged& m, const std::string& path) {
  ModelSpec s;
  s.file = path;
  s.files = m.files;
  s.name = fs::path(path).stem().string();
  auto top_string = [&](const char* key, std::string& out) {
    auto it = m.top.find(key);
    if (it == m.top.end()) return;
    if (!it->second->is_string()) throw ModelError(loc_of(*it->second, path), fmt::format("'{}' must be a string", key));
    out = std::string(*it->second->as_string());
  };
  top_string("name", s.name);
  top_string("description", s.description);
  top_string("newtonian", s.newtonian);
  if (auto it = m.top.find("gravity"); it != m.top.end()) {
    Element e{"model", s.name, {{"gravity", it->second}}, loc_of(*it->second, path)};
    s.gravity = Fields(e).vec3("gravity");
  }

  std::vector<ModelError> errors;
  for (const Element& e : m.by_kind["parameter"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"value", "unit"});
      if (!f.has("value")) throw ModelError(e.loc, fmt::format("parameter '{}': missing 'value'", e.name));
      s.parameters.push_back({e.name, f.number("value", 0), f.str("unit"), f.str("description"), e.loc});
    });
  for (const Element& e : m.by_kind["constant"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"value", "unit"});
      s.constants.push_back({e.name, f.expr("value", true), f.str("description"), e.loc});
    });
  for (const Element& e : m.by_kind["coordinate"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"speed", "qdot", "initial", "initial_speed", "unit"});
      CoordinateSpec c;
      c.name = e.name;
      std::string def = (!e.name.empty() && e.name[0] == 'q') ? "u" + e.name.substr(1) : "u_" + e.name;
      c.speed = f.str("speed", def);
      c.qdot = f.expr("qdot");
      c.initial = f.number("initial", 0);
      c.initial_speed = f.number("initial_speed", 0);
      c.unit = f.str("unit");
      c.description = f.str("description");
      c.loc = e.loc;
      s.coordinates.push_back(c);
    });
  for (const auto& [name, node] : m.fixed) {
    double v = node->is_integer() ? static_cast<double>(node->as_integer()->get()) : node->as_floating_point()->get();
    s.fixed.push_back({name, v, loc_of(*node, path)});
  }
  for (const Element& e : m.by_kind["input"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"unit"});
      s.inputs.push_back({e.name, f.str("unit"), f.str("description"), e.loc});
    });
  for (const Element& e : m.by_kind["variable"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"expr", "output", "unit"});
      s.variables.push_back({e.name, f.expr("expr", true), f.boolean("output"), f.str("unit"), f.str("description"), e.loc});
    });
  for (const Element& e : m.by_kind["frame"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"parent", "rotations"});
      s.frames.push_back({e.name, f.str("parent", "", true), f.rotations("rotations"), e.loc});
    });
  for (const Element& e : m.by_kind["body"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"mass", "mass_centre", "inertia", "parent", "rotations", "mass_centre_point"});
      BodySpec b;
      b.name = e.name;
      b.loc = e.loc;
      b.parent = f.str("parent");
      b.rotations = f.rotations("rotations");
      b.mass_centre_point = f.str("mass_centre_point");
      if (f.has("rotations") && b.parent.empty())
        throw ModelError(f.loc("rotations"), fmt::format("body '{}': 'rotations' needs a 'parent'", e.name));
      if (b.mass_centre_point.empty() != b.parent.empty())
        throw ModelError(e.loc, fmt::format("body '{}': a body without a joint gives both 'parent' and "
                                            "'mass_centre_point'", e.name));
      if (!b.mass_centre_point.empty() && f.has("mass_centre"))
        throw ModelError(f.loc("mass_centre"), fmt::format("body '{}': give 'mass_centre' or 'mass_centre_point', "
                                                           "not both", e.name));
      if (!f.has("mass")) throw ModelError(e.loc, fmt::format("body '{}' has no mass", e.name));
      b.mass = f.expr("mass", true);
      b.mass_centre = f.vec3("mass_centre");
      b.description = f.str("description");
      static const char* keys[6] = {"xx", "yy", "zz", "xy", "yz", "zx"};
      for (auto& c : b.inertia) c = ExprText{"0", e.loc};
      if (f.has("inertia")) {
        const toml::node* in = f.node("inertia");
        if (!in->is_table())
          throw ModelError(f.loc("inertia"), fmt::format("body '{}': 'inertia' must be a table {{ xx = ..., ... }}", e.name));
        Element sub{"body", e.name, Element::of(*in->as_table()), f.loc("inertia")};
        Fields fi(sub);
        for (auto&& [k, v] : *in->as_table()) {
          std::string key(k.str());
          auto it = std::find_if(std::begin(keys), std::end(keys), [&](const char* x) { return key == x; });
          if (it == std::end(keys))
            throw ModelError(loc_of(v, e.loc.file),
                             fmt::format("body '{}': unknown inertia component '{}' (xx yy zz xy yz zx)", e.name, key));
        }
        for (int i = 0; i < 6; ++i)
          if (fi.has(keys[i])) b.inertia[i] = fi.expr(keys[i]);
      }
      s.bodies.push_back(b);
    });
  for (const Element& e : m.by_kind["point"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"body", "from", "frame", "position", "velocity", "acceleration"});
      PointSpec p;
      p.name = e.name;
      p.loc = e.loc;
      p.body = f.str("body");
      p.from = f.str("from");
      p.frame = f.str("frame");
      if (p.body.empty() == p.frame.empty())
        throw ModelError(e.loc, fmt::format("point '{}': give 'body' or 'frame' (with optional 'from')", e.name));
      if (!p.body.empty() && f.has("from"))
        throw ModelError(f.loc("from"), fmt::format("point '{}': 'from' goes with 'frame', not 'body'", e.name));
      p.position = f.vec3("position");
      if (f.has("velocity") != f.has("acceleration"))
        throw ModelError(e.loc, fmt::format("point '{}': give both 'velocity' and 'acceleration' or neither", e.name));
      if (f.has("velocity")) {
        p.velocity = f.vec3("velocity");
        p.acceleration = f.vec3("acceleration");
      }
      s.points.push_back(p);
    });
  for (const Element& e : m.by_kind["joint"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"type", "parent", "child", "location", "axis", "coordinate", "angle", "distance", "coordinates",
              "sequence", "translation", "translation_axis", "spring", "rotations"});
      JointSpec j;
      j.name = e.name;
      j.loc = e.loc;
      j.type = joint_type(f, e.name);
      // keys that belong to other joint types are errors (an override drops them with drop = [...])
      static const std::map<JointType, std::set<std::string>> own = {
          {JointType::pin, {"axis", "coordinate", "angle"}},
          {JointType::slider, {"axis", "coordinate", "distance"}},
          {JointType::planar, {"axis", "coordinates"}},
          {JointType::weld, {}},
          {JointType::compliant, {"axis", "coordinate", "angle", "translation", "translation_axis", "spring"}},
          {JointType::spherical, {"coordinates", "sequence"}}};
      for (const char* k : {"axis", "coordinate", "angle", "distance", "coordinates", "sequence", "translation",
                            "translation_axis", "spring"})
        if (f.has(k) && !own.at(j.type).count(k))
          throw ModelError(f.loc(k), fmt::format("joint '{}': '{}' does not apply to a {} joint{}", e.name, k,
                                                 f.str("type"), f.boolean("override") ? " (drop it: drop = [...])" : ""));
      j.parent = f.str("parent", "", true);
      j.child = f.str("child", "", true);
      j.location = location(f);
      j.axis = f.axis("axis", 'z');
      j.rotations = f.rotations("rotations");
      bool needs_motion = j.type == JointType::pin || j.type == JointType::slider || j.type == JointType::compliant;
      if (needs_motion) {
        const char* alt = j.type == JointType::slider ? "distance" : "angle";
        if (f.has("coordinate") && f.has(alt))
          throw ModelError(f.loc(alt), fmt::format("joint '{}': give 'coordinate' or '{}', not both", e.name, alt));
        if (f.has("coordinate")) {
          j.motion = ExprText{f.str("coordinate"), f.loc("coordinate")};
        } else if (f.has(alt)) {
          j.motion = f.expr(alt);
        } else {
          throw ModelError(e.loc, fmt::format("joint '{}': missing 'coordinate' (or '{}')", e.name, alt));
        }
      }
      if (j.type == JointType::planar || j.type == JointType::spherical) {
        j.coordinates = f.strings("coordinates");
        if (j.coordinates.size() != 3)
          throw ModelError(f.has("coordinates") ? f.loc("coordinates") : e.loc,
                           fmt::format("joint '{}': a {} joint needs 'coordinates' with 3 names", e.name,
                                       j.type == JointType::planar ? "planar" : "spherical"));
      }
      if (j.type == JointType::spherical) {
        j.sequence = f.str("sequence", "", true);
        if (j.sequence.size() != 3 || j.sequence.find_first_not_of("xyz") != std::string::npos)
          throw ModelError(f.loc("sequence"), fmt::format("joint '{}': 'sequence' must be three axes such as \"zxy\"", e.name));
      }
      if (j.type == JointType::compliant) {
        j.translation = f.strings("translation");
        if (j.translation.empty() || j.translation.size() > 2)
          throw ModelError(f.has("translation") ? f.loc("translation") : e.loc,
                           fmt::format("joint '{}': a compliant joint needs 'translation' with 1 or 2 coordinates", e.name));
        if (j.translation.size() == 1) j.translation_axis = f.axis("translation_axis", 'x');
        j.spring = f.exprs("spring");
        if (j.spring.size() != j.translation.size())
          throw ModelError(f.has("spring") ? f.loc("spring") : e.loc,
                           fmt::format("joint '{}': 'spring' needs one force expression per translation coordinate ({})",
                                       e.name, j.translation.size()));
      }
      s.joints.push_back(j);
    });
  for (const Element& e : m.by_kind["force"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"point", "vector", "frame", "reaction"});
      s.forces.push_back({e.name, f.str("point", "", true), f.str("frame", s.newtonian), f.str("reaction"),
                          f.vec3("vector", true), e.loc});
    });
  for (const Element& e : m.by_kind["torque"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"body", "vector", "frame", "reaction"});
      s.torques.push_back({e.name, f.str("body", "", true), f.str("frame", s.newtonian), f.str("reaction"),
                           f.vec3("vector", true), e.loc});
    });
  for (const Element& e : m.by_kind["spring"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"points", "stiffness", "damping", "rest_length"});
      SpringSpec sp;
      sp.name = e.name;
      sp.loc = e.loc;
      auto pts = f.strings("points");
      if (pts.size() != 2) throw ModelError(f.loc("points"), fmt::format("spring '{}': 'points' must name 2 points", e.name));
      sp.points = {pts[0], pts[1]};
      sp.stiffness = f.expr("stiffness", true);
      sp.damping = f.expr("damping", false, "0");
      sp.rest_length = f.expr("rest_length");
      s.springs.push_back(sp);
    });
  for (const Element& e : m.by_kind["torsional_spring"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"joint", "stiffness", "elastic_torque", "energy", "damping", "rest_angle"});
      if (f.has("stiffness") == f.has("elastic_torque"))
        throw ModelError(e.loc, fmt::format("torsional_spring '{}': give exactly one of 'stiffness' and 'elastic_torque'",
                                            e.name));
      if (f.has("energy") && !f.has("elastic_torque"))
        throw ModelError(f.loc("energy"), fmt::format("torsional_spring '{}': 'energy' goes with 'elastic_torque' (a "
                                                      "linear spring's energy is k deflection^2 / 2)", e.name));
      s.torsional_springs.push_back({e.name, f.str("joint", "", true), f.expr("stiffness"), f.expr("elastic_torque"),
                                     f.expr("energy"), f.expr("damping", false, "0"), f.expr("rest_angle", false, "0"),
                                     e.loc});
    });
  for (const Element& e : m.by_kind["output"]) collect(errors, [&] { s.outputs.push_back(output_spec(e, s.newtonian)); });
  for (const Element& e : m.by_kind["output_group"])
    collect(errors, [&] {
      Fields f(e);
      f.only({"outputs"});
      OutputGroupSpec g;
      g.name = e.name;
      g.loc = e.loc;
      g.outputs = f.strings("outputs");
      if (g.outputs.empty())
        throw ModelError(e.loc, fmt::format("output_group '{}': 'outputs' must name at least one output", e.name));
      s.output_groups.push_back(g);
    });
  for (const Element& e : m.by_kind["constraint"]) collect(errors, [&] { s.constraints.push_back(constraint_spec(e)); });
  if (errors.size() == 1) throw errors.front();
  if (!errors.empty()) throw ModelErrors(errors);
  return s;
}

}  // namespace

ModelSpec load_model_spec(const std::string& path) {
  Merged m;
  std::vector<std::string> stack;
  merge_file(path, nullptr, m, stack, SourceLoc{});
  return build_spec(m, path);
}

ModelSpec load_model_spec_from_string(const std::string& text, const std::string& virtual_path) {
  Merged m;
  std::vector<std::string> stack;
  merge_file(virtual_path, &text, m, stack, SourceLoc{});
  return build_spec(m, virtual_path);
}

}  // namespace kanegen::gen
