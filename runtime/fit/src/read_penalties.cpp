// kanegen fit: [[score.penalty]] entries: what is measured (a simulated scalar or channel, mapped
// by scale and offset), the threshold of the kind, and the weight.
#include <cmath>
#include <set>

#include "read_components.h"

namespace kanegen::fit::detail {
namespace {

using simulate::Value;
using simulate::detail::fail;
using simulate::detail::Table;

Penalty::Kind penalty_kind(const Table& t) {
  const std::string k = t.string("kind");
  if (k == "over_limit") return Penalty::Kind::over_limit;
  if (k == "outside_range") return Penalty::Kind::outside_range;
  if (k == "per_unit") return Penalty::Kind::per_unit;
  t.error("kind", "kind '" + k + "' is not one of over_limit, outside_range, per_unit");
}

double finite(const Table& t, const char* key, double d) {
  const double x = t.number_or(key, d);
  if (!std::isfinite(x)) t.error(key, std::string("'") + key + "' must be finite");
  return x;
}

// exactly one of `scalar` and `channel` (per_unit: scalar only)
void read_source(const Table& t, Penalty& p) {
  if (t.has("scalar") == t.has("channel"))
    fail(t.value().at, t.where() + ": give exactly one of 'scalar' and 'channel'");
  if (t.has("scalar")) p.scalar = t.string("scalar");
  else p.channel = t.string("channel");
  if (p.kind == Penalty::Kind::per_unit && !p.channel.empty())
    t.error("channel", "per_unit reads a scalar ('scalar = ...'), not a channel");
}

void read_threshold(const Table& t, Penalty& p) {
  if (p.kind == Penalty::Kind::over_limit) {
    p.limit = t.number("limit");
    if (!std::isfinite(p.limit)) t.error("limit", "'limit' must be finite");
  }
  if (p.kind != Penalty::Kind::outside_range) return;
  const std::vector<double> r = t.numbers("range");
  if (r.size() != 2 || !std::isfinite(r[0]) || !std::isfinite(r[1]) || r[0] > r[1])
    t.error("range", "'range' must be [lo, hi] with lo <= hi");
  p.lo = r[0];
  p.hi = r[1];
}

Penalty read_penalty(const Value& v) {
  const std::string name = Table(v, "score penalty").string("name");
  const Table t(v, "score penalty '" + name + "'");
  Penalty p;
  p.name = name;
  p.at = v.at;
  p.kind = penalty_kind(t);
  switch (p.kind) {
    case Penalty::Kind::over_limit:
      t.only({"name", "kind", "scalar", "channel", "scale", "offset", "absolute", "limit", "weight"});
      break;
    case Penalty::Kind::outside_range:
      t.only({"name", "kind", "scalar", "channel", "scale", "offset", "range", "weight"});
      break;
    case Penalty::Kind::per_unit: t.only({"name", "kind", "scalar", "channel", "scale", "offset", "weight"}); break;
  }
  read_source(t, p);
  p.scale = finite(t, "scale", 1);
  p.offset = finite(t, "offset", 0);
  p.absolute = t.boolean_or("absolute", false);
  read_threshold(t, p);
  p.weight = finite(t, "weight", 1);
  if (p.weight < 0) t.error("weight", "'weight' must be >= 0");
  return p;
}

}  // namespace

std::vector<Penalty> read_penalties(const Table& score) {
  std::vector<Penalty> out;
  const Value* list = score.get("penalty");
  if (!list) return out;
  if (!list->is_array()) fail(list->at, "score: 'penalty' must be an array of tables ([[score.penalty]])");
  std::set<std::string> names;
  for (const Value& v : list->items) {
    out.push_back(read_penalty(v));
    if (!names.insert(out.back().name).second) fail(v.at, "score: a second penalty named '" + out.back().name + "'");
  }
  return out;
}

}  // namespace kanegen::fit::detail
