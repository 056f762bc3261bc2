// kanegen fit: scenario overlays of fitted values (overlay.h)
#include "kanegen/fit/overlay.h"

#include <map>

#include <fmt/format.h>

namespace kanegen::fit {
namespace {

using simulate::Value;

std::string toml_value(const Value& v) {
  switch (v.kind) {
    case Value::Kind::number: {
      // the shortest text that reads back to the same double, always a TOML float or integer
      std::string t = fmt::format("{}", v.number);
      return t;
    }
    case Value::Kind::boolean: return v.boolean ? "true" : "false";
    case Value::Kind::string: {
      std::string s = "\"";
      for (char c : v.string) {
        if (c == '"' || c == '\\') s += '\\';
        s += c;
      }
      return s + "\"";
    }
    case Value::Kind::array: {
      std::string s = "[";
      for (std::size_t i = 0; i < v.items.size(); ++i) s += (i ? ", " : "") + toml_value(v.items[i]);
      return s + "]";
    }
    case Value::Kind::table: break;
  }
  throw simulate::ScenarioError("an overlay cannot hold a whole table here");
}

std::string quoted_key(const std::string& k) {
  for (char c : k)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return "\"" + k + "\"";
  return k;
}

// where a dotted name stands: the block it is written in (a table header, or a named entry of an
// array) and the key line within it
struct Place {
  std::string header;  // "" top level, "[a.b]", or "[[a]]\nname = \"x\""
  std::string key;     // dotted key within the block
  const Value* value;  // what is written: the number, or the whole plain array holding it
};

Place place_of(const simulate::ScenarioFile& f, const std::string& name) {
  std::vector<std::string> seg;
  for (std::size_t start = 0;;) {
    const std::size_t dot = name.find('.', start);
    seg.push_back(name.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  const Value* v = &f.root();
  std::string table, entry_header;
  std::vector<std::string> key;
  for (std::size_t i = 0; i < seg.size(); ++i) {
    if (v->is_table()) {
      const Value* next = v->get(seg[i]);
      if (!next) break;
      if (next->is_array() && !next->items.empty() && !next->items[0].entry_name().empty() && i + 1 < seg.size()) {
        // a named entry of an array of tables: its own block
        const std::string path = table.empty() ? seg[i] : table + "." + seg[i];
        for (const Value& e : next->items)
          if (e.entry_name() == seg[i + 1]) {
            entry_header = fmt::format("[[{}]]\nname = \"{}\"", path, seg[i + 1]);
            table.clear();
            key.clear();
            v = &e;
            ++i;
            break;
          }
        if (entry_header.empty()) break;
        continue;
      }
      if (next->is_array() && i + 1 < seg.size()) {
        // an element of a plain array: the whole array is written
        key.push_back(quoted_key(seg[i]));
        v = next;
        break;
      }
      if (entry_header.empty() && next->is_table() && i + 1 < seg.size()) {
        table = table.empty() ? seg[i] : table + "." + seg[i];
      } else {
        key.push_back(quoted_key(seg[i]));
      }
      v = next;
    }
  }
  Place p;
  p.value = v;
  p.header = !entry_header.empty() ? entry_header : (table.empty() ? "" : "[" + table + "]");
  for (std::size_t i = 0; i < key.size(); ++i) p.key += (i ? "." : "") + key[i];
  return p;
}

}  // namespace

std::string scenario_overlay(const simulate::ScenarioFile& base, const std::string& include,
                             const std::vector<std::string>& assignments,
                             const std::vector<std::pair<std::string, double>>& values, const std::string& comment) {
  simulate::ScenarioFile f = base;
  std::vector<std::string> names;
  for (const std::string& a : assignments) {
    f.set(a);
    names.push_back(a.substr(0, a.find('=')));
  }
  for (const auto& [n, v] : values) {
    f.set_number(n, v);
    names.push_back(n);
  }
  // blocks in first-use order, each key once (the last value wins: it is the tree's)
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> blocks;
  for (const std::string& n : names) {
    const Place p = place_of(f, n);
    if (!blocks.count(p.header)) order.push_back(p.header);
    auto& lines = blocks[p.header];
    const std::string text = toml_value(*p.value);
    bool found = false;
    for (auto& [k, t] : lines)
      if (k == p.key) {
        t = text;
        found = true;
      }
    if (!found) lines.emplace_back(p.key, text);
  }
  std::string out;
  for (std::size_t start = 0; start < comment.size();) {
    const std::size_t nl = comment.find('\n', start);
    out += "# " + comment.substr(start, nl == std::string::npos ? std::string::npos : nl - start) + "\n";
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  out += fmt::format("format = \"{}\"\ninclude = [\"{}\"]\n", simulate::kScenarioFormat, include);
  if (blocks.count("")) {
    for (const auto& [k, t] : blocks[""]) out += k + " = " + t + "\n";
  }
  for (const std::string& h : order) {
    if (h.empty()) continue;
    out += "\n" + h + "\n";
    for (const auto& [k, t] : blocks[h]) out += k + " = " + t + "\n";
  }
  return out;
}

}  // namespace kanegen::fit
