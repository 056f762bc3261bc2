// kanegen simulate: scenario files read with toml++ into a Value tree, includes merged.
#include "kanegen/simulate/scenario_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

namespace kanegen::simulate {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const Location& at, const std::string& what) {
  throw ScenarioError(fmt::format("{}: {}", at.str(), what));
}

Location location_of(const toml::source_region& s, const std::string& file) {
  return Location{file, static_cast<int>(s.begin.line), static_cast<int>(s.begin.column)};
}

// toml++ keeps a table's keys sorted: the tree keeps them in file order
Value convert(const toml::node& n, const std::string& file) {
  Value v;
  v.at = location_of(n.source(), file);
  if (const toml::table* t = n.as_table()) {
    v.kind = Value::Kind::table;
    std::vector<std::pair<const toml::key*, const toml::node*>> entries;
    for (const auto& [k, node] : *t) entries.emplace_back(&k, &node);
    std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
      const auto& sa = a.first->source().begin;
      const auto& sb = b.first->source().begin;
      return sa.line != sb.line ? sa.line < sb.line : sa.column < sb.column;
    });
    for (const auto& [k, node] : entries) {
      Value c = convert(*node, file);
      if (!node->is_table() && !node->is_array()) c.at = location_of(k->source(), file);
      v.fields.emplace_back(std::string(k->str()), std::move(c));
    }
  } else if (const toml::array* a = n.as_array()) {
    v.kind = Value::Kind::array;
    for (const toml::node& item : *a) v.items.push_back(convert(item, file));
  } else if (auto d = n.value<double>(); d && (n.is_floating_point() || n.is_integer())) {
    v.kind = Value::Kind::number;
    v.number = *d;
    v.integer = n.is_integer();
  } else if (auto b = n.value<bool>(); b && n.is_boolean()) {
    v.kind = Value::Kind::boolean;
    v.boolean = *b;
  } else if (auto s = n.value<std::string>()) {
    v.kind = Value::Kind::string;
    v.string = *s;
  } else {
    fail(v.at, "dates and times are not scenario values");
  }
  return v;
}

bool is_named_table_array(const Value& v) {
  if (!v.is_array() || v.items.empty()) return false;
  for (const Value& e : v.items)
    if (!e.is_table() || e.entry_name().empty()) return false;
  return true;
}

// lay `over` on `base` (see scenario_file.h)
void merge(Value& base, Value over) {
  if (base.is_table() && over.is_table()) {
    for (auto& [k, v] : over.fields) {
      Value* b = base.get(k);
      if (b) merge(*b, std::move(v));
      else base.fields.emplace_back(k, std::move(v));
    }
    return;
  }
  if (is_named_table_array(base) && is_named_table_array(over)) {
    for (Value& e : over.items) {
      auto it = std::find_if(base.items.begin(), base.items.end(),
                             [&](const Value& b) { return b.entry_name() == e.entry_name(); });
      const Value* rep = e.get("replace");
      const bool replace = rep && rep->kind == Value::Kind::boolean && rep->boolean;
      if (rep) e.fields.erase(std::find_if(e.fields.begin(), e.fields.end(), [](auto& kv) { return kv.first == "replace"; }));
      if (it == base.items.end()) base.items.push_back(std::move(e));
      else if (replace) *it = std::move(e);
      else merge(*it, std::move(e));
    }
    return;
  }
  base = std::move(over);
}

// within one file a named entry appears once; `replace` (true or false) is the merge's, not data
void check_entries(Value& v) {
  if (v.is_table())
    for (auto& [k, c] : v.fields) check_entries(c);
  if (!is_named_table_array(v)) return;
  for (std::size_t i = 0; i < v.items.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j)
      if (v.items[j].entry_name() == v.items[i].entry_name())
        fail(v.items[i].at, fmt::format("'{}' appears twice in this file", v.items[i].entry_name()));
    if (const Value* r = v.items[i].get("replace"); r && r->kind != Value::Kind::boolean)
      fail(r->at, "'replace' must be true or false");
  }
}

void strip_replace(Value& v) {
  if (v.is_table())
    for (auto& [k, c] : v.fields) strip_replace(c);
  if (!is_named_table_array(v)) return;
  for (Value& e : v.items)
    e.fields.erase(std::remove_if(e.fields.begin(), e.fields.end(), [](auto& kv) { return kv.first == "replace"; }),
                   e.fields.end());
}

// [remove]: per key, the names of included entries to drop: the named entries of an array of
// tables ([[contact]] name = ...), or the keys of a table (a subtable [activation.<name>], a
// value); a table of such lists reaches into the table of that name (remove.initial.clearance)
void apply_remove(Value& root, const Value& remove, const std::string& prefix = "remove") {
  if (!remove.is_table()) fail(remove.at, "[remove] must be a table of name lists");
  for (const auto& [kind, names] : remove.fields) {
    Value* in = root.get(kind);
    const std::string where = prefix + "." + kind;
    if (names.is_table()) {
      if (!in || !in->is_table()) fail(names.at, fmt::format("{}: no included table '{}'", where, kind));
      apply_remove(*in, names, where);
      continue;
    }
    if (!names.is_array()) fail(names.at, fmt::format("{} must be a list of names", where));
    for (const Value& n : names.items) {
      if (n.kind != Value::Kind::string) fail(n.at, "a name to remove must be a string");
      auto entry = [&](const Value& e) { return e.entry_name() == n.string; };
      auto key = [&](const auto& kv) { return kv.first == n.string; };
      if (in && in->is_array() && std::any_of(in->items.begin(), in->items.end(), entry))
        in->items.erase(std::remove_if(in->items.begin(), in->items.end(), entry), in->items.end());
      else if (in && in->is_table() && std::any_of(in->fields.begin(), in->fields.end(), key))
        in->fields.erase(std::remove_if(in->fields.begin(), in->fields.end(), key), in->fields.end());
      else
        fail(n.at, fmt::format("{}: no included entry '{}'", where, n.string));
    }
  }
}

std::string read_text(const std::string& path, const Location& from) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    if (from.file.empty()) throw ScenarioError(fmt::format("{}:0:0: cannot open the file", path));
    fail(from, fmt::format("cannot open '{}'", path));
  }
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// the model file's path is relative to the file that names it
void resolve_paths(Value& root, const fs::path& dir) {
  Value* model = root.get("model");
  if (!model || !model->is_table()) return;
  auto fix = [&](Value& v) {
    if (v.kind == Value::Kind::string && !v.string.empty() && fs::path(v.string).is_relative())
      v.string = (dir / v.string).lexically_normal().string();
  };
  if (Value* f = model->get("file")) fix(*f);
}

Value load_tree(const std::string& text, const std::string& name, std::vector<std::string>& stack,
                const std::string& format);

Value load_file(const std::string& given, const Location& from, std::vector<std::string>& stack,
                const std::string& format) {
  const std::string path = fs::path(given).lexically_normal().string();
  const std::string key = fs::weakly_canonical(path).string();
  if (std::find(stack.begin(), stack.end(), key) != stack.end())
    fail(from, fmt::format("'{}' includes itself", path));
  stack.push_back(key);
  Value v = load_tree(read_text(path, from), path, stack, format);
  stack.pop_back();
  return v;
}

Value load_tree(const std::string& text, const std::string& name, std::vector<std::string>& stack,
                const std::string& format) {
  toml::table t;
  try {
    t = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    fail(location_of(e.source(), name), fmt::format("TOML syntax error: {}", e.description()));
  }
  Value own = convert(t, name);
  own.at = Location{name, 1, 1};
  const Value* declared = own.get("format");
  if (!declared) fail(own.at, fmt::format("missing 'format = \"{}\"'", format));
  if (declared->kind != Value::Kind::string || declared->string != format)
    fail(declared->at, fmt::format("'format' must be \"{}\"", format));
  const fs::path dir = fs::path(name).parent_path();
  resolve_paths(own, dir);
  Value merged;
  merged.at = own.at;
  if (const Value* inc = own.get("include")) {
    if (!inc->is_array()) fail(inc->at, "'include' must be a list of file names");
    for (const Value& f : inc->items) {
      if (f.kind != Value::Kind::string) fail(f.at, "an include must be a file name");
      merge(merged, load_file((dir / f.string).string(), f.at, stack, format));
    }
  }
  Value remove;
  bool has_remove = false;
  own.fields.erase(std::remove_if(own.fields.begin(), own.fields.end(),
                                  [&](auto& kv) {
                                    if (kv.first == "remove") {
                                      remove = kv.second;
                                      has_remove = true;
                                    }
                                    return kv.first == "format" || kv.first == "include" || kv.first == "remove";
                                  }),
                   own.fields.end());
  check_entries(own);
  if (has_remove) apply_remove(merged, remove);
  merge(merged, std::move(own));
  strip_replace(merged);
  return merged;
}

// every number with its dotted name; the unit from its key's suffix, else its table's key (not an
// entry's name)
void flatten(const Value& v, const std::string& prefix, const std::string& unit, std::vector<Parameter>& out) {
  auto join = [&](const std::string& k) { return prefix.empty() ? k : prefix + "." + k; };
  if (v.is_number()) {
    out.push_back(Parameter{prefix, v.number, unit, v.at});
  } else if (v.is_table()) {
    for (const auto& [k, c] : v.fields) {
      const std::string own = unit_from_name(k);
      flatten(c, join(k), own.empty() ? unit : own, out);
    }
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      const std::string n = v.items[i].entry_name();
      flatten(v.items[i], join(n.empty() ? std::to_string(i) : n), n.empty() ? unit : std::string(), out);
    }
  }
}

}  // namespace

std::string Location::str() const {
  if (file.empty()) return "--set";
  return fmt::format("{}:{}:{}", file, line, column);
}

const Value* Value::get(const std::string& key) const {
  for (const auto& [k, v] : fields)
    if (k == key) return &v;
  return nullptr;
}

Value* Value::get(const std::string& key) {
  for (auto& [k, v] : fields)
    if (k == key) return &v;
  return nullptr;
}

std::string Value::entry_name() const {
  if (!is_table()) return {};
  const Value* n = get("name");
  return n && n->kind == Kind::string ? n->string : std::string();
}

ScenarioFile ScenarioFile::load(const std::string& path, const std::string& format) {
  ScenarioFile s;
  s.path_ = path;
  std::vector<std::string> stack;
  s.root_ = load_file(path, Location{}, stack, format);
  return s;
}

ScenarioFile ScenarioFile::parse(const std::string& text, const std::string& name, const std::string& format) {
  ScenarioFile s;
  s.path_ = name;
  std::vector<std::string> stack{name};
  s.root_ = load_tree(text, name, stack, format);
  return s;
}

Value* ScenarioFile::find_mutable(const std::string& name) {
  Value* v = &root_;
  std::size_t start = 0;
  while (v && start <= name.size()) {
    const std::size_t dot = name.find('.', start);
    const std::string key = name.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    Value* next = nullptr;
    if (v->is_table()) {
      next = v->get(key);
    } else if (v->is_array()) {
      for (Value& e : v->items)
        if (e.entry_name() == key) next = &e;
      if (!next && !key.empty() && key.find_first_not_of("0123456789") == std::string::npos &&
          std::stoul(key) < v->items.size())
        next = &v->items[std::stoul(key)];
    }
    v = next;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return v;
}

const Value* ScenarioFile::find(const std::string& name) const {
  return const_cast<ScenarioFile*>(this)->find_mutable(name);
}

void ScenarioFile::set_number(const std::string& name, double value) {
  Value* v = find_mutable(name);
  if (!v || !v->is_number()) throw ScenarioError(fmt::format("--set: the scenario has no number '{}'", name));
  v->number = value;
  v->integer = false;
  v->at = Location{};
}

void ScenarioFile::set(const std::string& a) {
  const auto eq = a.find('=');
  if (eq == std::string::npos || eq == 0) throw ScenarioError(fmt::format("--set '{}': expected name=value", a));
  const std::string name = a.substr(0, eq), text = a.substr(eq + 1);
  Value* v = find_mutable(name);
  // a model parameter the scenario does not set yet (resolution checks the name)
  if (!v && name.rfind("model.", 0) == 0 && name.find('.', 6) == std::string::npos && name.size() > 6) {
    Value* model = root_.get("model");
    if (!model) {
      root_.fields.emplace_back("model", Value{});
      model = &root_.fields.back().second;
    }
    Value n;
    n.kind = Value::Kind::number;
    model->fields.emplace_back(name.substr(6), n);
    v = &model->fields.back().second;
  }
  if (!v || v->is_table() || v->is_array())
    throw ScenarioError(fmt::format("--set '{}': {} has no number, switch or text '{}'", a, path_, name));
  if (v->is_number()) {
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x))
      throw ScenarioError(fmt::format("--set '{}': '{}' is not a finite number", a, text));
    set_number(name, x);
  } else if (v->kind == Value::Kind::boolean) {
    if (text != "true" && text != "false")
      throw ScenarioError(fmt::format("--set '{}': '{}' must be true or false", a, text));
    v->boolean = text == "true";
    v->at = Location{};
  } else {
    v->string = text;
    v->at = Location{};
  }
}

std::vector<Parameter> ScenarioFile::parameters() const {
  std::vector<Parameter> out;
  flatten(root_, "", "", out);
  return out;
}

std::string unit_from_name(const std::string& dotted) {
  static const std::pair<const char*, const char*> suffixes[] = {
      {"_deg_s", "deg/s"}, {"_rad_s", "rad/s"}, {"_m_s", "m/s"}, {"_N_s", "N s"}, {"_Nm", "N m"},
      {"_deg", "deg"},     {"_rad", "rad"},     {"_N", "N"},     {"_m", "m"},     {"_s", "s"}};
  const std::string key = dotted.substr(dotted.rfind('.') + 1);
  for (const auto& [s, u] : suffixes) {
    const std::string suf = s;
    if (key.size() > suf.size() && key.compare(key.size() - suf.size(), suf.size(), suf) == 0) return u;
  }
  return {};
}

}  // namespace kanegen::simulate
