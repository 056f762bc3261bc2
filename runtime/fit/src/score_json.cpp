// kanegen fit: a score breakdown as JSON.
#include "kanegen/fit/score_json.h"

#include <cmath>

namespace kanegen::fit {
namespace {

using json = nlohmann::ordered_json;

json number(double x) { return std::isfinite(x) ? json(x) : json(); }

json component_json(const ComponentValue& v) {
  json j;
  j["kind"] = kind_name(v.kind);
  j["value"] = number(v.value);
  if (v.kind == Component::Kind::rms_of) {
    json of = json::object();
    for (const ComponentValue& c : v.of) of[c.name] = component_json(c);
    j["of"] = of;
  }
  return j;
}

}  // namespace

nlohmann::ordered_json to_json(const Breakdown& b) {
  json j;
  j["total"] = number(b.total);
  j["match"] = number(b.match);
  j["penalty"] = number(b.penalty);
  j["components"] = json::object({{b.root.name, component_json(b.root)}});
  json penalties = json::object();
  for (const PenaltyValue& p : b.penalties) {
    json one = json::object({{"kind", kind_name(p.kind)}, {"measured", number(p.measured)}, {"value", number(p.value)}});
    if (p.kind == Penalty::Kind::over_limit) one["limit"] = number(p.limit);
    if (p.kind == Penalty::Kind::outside_range) one["range"] = json::array({number(p.lo), number(p.hi)});
    penalties[p.name] = one;
  }
  j["penalties"] = penalties;
  return j;
}

}  // namespace kanegen::fit
