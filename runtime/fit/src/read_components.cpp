// kanegen fit: [[score.component]] entries read one by one, then linked by name into a tree whose
// root is `total`; every component must be used exactly once.
#include <cmath>
#include <map>

#include "read_components.h"

namespace kanegen::fit::detail {
namespace {

using simulate::Value;
using simulate::detail::fail;
using simulate::detail::Table;

// one entry before linking: the component without children, and the names in its `of`
struct Entry {
  Component c;
  std::vector<const Value*> of;  // rms_of: the names, with their locations
  bool used = false;
};

Component::Kind component_kind(const Table& t) {
  const std::string k = t.string("kind");
  if (k == "rms") return Component::Kind::rms;
  if (k == "peak_value") return Component::Kind::peak_value;
  if (k == "peak_time") return Component::Kind::peak_time;
  if (k == "scalar") return Component::Kind::scalar;
  if (k == "rms_of") return Component::Kind::rms_of;
  t.error("kind", "kind '" + k + "' is not one of rms, peak_value, peak_time, scalar, rms_of");
}

// scale (>= 0, finite), default 1
double read_scale(const Table& t) {
  const double s = t.number_or("scale", 1.0);
  if (!(std::isfinite(s) && s >= 0)) t.error("scale", "'scale' must be a finite number >= 0");
  return s;
}

Component::Extreme read_extreme(const Table& t) {
  const std::string p = t.string_or("peak", "max");
  if (p == "max") return Component::Extreme::max;
  if (p == "min") return Component::Extreme::min;
  t.error("peak", "'peak' must be \"max\" or \"min\"");
}

// rms_of: the child names and optional weights (one per child, >= 0, not all 0)
void read_group(const Table& t, Entry& e) {
  const Value& of = t.need("of");
  if (!of.is_array() || of.items.empty()) fail(of.at, t.where() + ": 'of' must be a list of component names");
  for (const Value& n : of.items) {
    if (n.kind != Value::Kind::string) fail(n.at, t.where() + ": 'of' must be a list of component names");
    e.of.push_back(&n);
  }
  if (!t.has("weights")) return;
  e.c.weights = t.numbers("weights");
  double sum = 0;
  for (double w : e.c.weights) {
    if (!(std::isfinite(w) && w >= 0)) t.error("weights", "every weight must be a finite number >= 0");
    sum += w;
  }
  if (e.c.weights.size() != e.of.size())
    t.error("weights", "'weights' must have one weight per name in 'of' (" + std::to_string(e.of.size()) + ")");
  if (sum == 0) t.error("weights", "the weights must not all be 0");
}

Entry read_entry(const Value& v) {
  const std::string name = Table(v, "score component").string("name");
  const Table t(v, "score component '" + name + "'");
  Entry e;
  e.c.name = name;
  e.c.at = v.at;
  e.c.kind = component_kind(t);
  using K = Component::Kind;
  switch (e.c.kind) {
    case K::rms: t.only({"name", "kind", "channel", "scale", "scale_by_peak_of"}); break;
    case K::peak_value: t.only({"name", "kind", "channel", "scale", "scale_by_peak_of", "peak"}); break;
    case K::peak_time: t.only({"name", "kind", "channel", "scale", "peak"}); break;
    case K::scalar: t.only({"name", "kind", "scalar", "scale"}); break;
    case K::rms_of: t.only({"name", "kind", "of", "weights"}); break;
  }
  if (e.c.kind == K::rms_of) {
    read_group(t, e);
    return e;
  }
  e.c.channel = t.string(e.c.kind == K::scalar ? "scalar" : "channel");
  e.c.scale = read_scale(t);
  e.c.scale_by_peak_of = t.string_or("scale_by_peak_of", "");
  if (e.c.kind == K::peak_value || e.c.kind == K::peak_time) e.c.extreme = read_extreme(t);
  return e;
}

std::map<std::string, Entry> read_entries(const Table& score) {
  const Value& list = score.need("component");
  if (!list.is_array()) fail(list.at, "score: 'component' must be an array of tables ([[score.component]])");
  std::map<std::string, Entry> entries;
  for (const Value& v : list.items) {
    Entry e = read_entry(v);
    if (entries.count(e.c.name)) fail(v.at, "score: a second component named '" + e.c.name + "'");
    entries.emplace(e.c.name, std::move(e));
  }
  return entries;
}

// the component `ref` names, with its children linked; `path` the names from the root down
Component link(const Value& ref, std::map<std::string, Entry>& entries, std::vector<std::string>& path) {
  auto it = entries.find(ref.string);
  if (it == entries.end()) fail(ref.at, "score: no component named '" + ref.string + "'");
  for (const std::string& p : path)
    if (p == ref.string) fail(ref.at, "score: component '" + ref.string + "' contains itself");
  Entry& e = it->second;
  if (e.used) fail(ref.at, "score: component '" + ref.string + "' is used a second time (give it a second name)");
  e.used = true;
  Component c = e.c;
  path.push_back(c.name);
  for (const Value* child : e.of) c.of.push_back(link(*child, entries, path));
  path.pop_back();
  return c;
}

}  // namespace

Component read_component_tree(const Table& score) {
  std::map<std::string, Entry> entries = read_entries(score);
  const Value& total = score.need("total");
  if (total.kind != Value::Kind::string) fail(total.at, "score: 'total' must be the name of a component");
  std::vector<std::string> path;
  Component root = link(total, entries, path);
  const Entry* unused = nullptr;  // the first in the file
  for (const auto& [name, e] : entries)
    if (!e.used && (!unused || e.c.at.line < unused->c.at.line)) unused = &e;
  if (unused) fail(unused->c.at, "score: component '" + unused->c.name + "' is not part of the total");
  return root;
}

}  // namespace kanegen::fit::detail
