// kanegen fit: a score definition evaluated on a comparison (the tree, then the penalties), and the
// names a definition reads.
#include "kanegen/fit/score.h"

#include "evaluate.h"

namespace kanegen::fit {
namespace {

void add_needs(const Component& k, Needs& n) {
  using K = Component::Kind;
  if (k.kind == K::rms_of)
    for (const Component& child : k.of) add_needs(child, n);
  else if (k.kind == K::scalar) n.scalars.insert(k.channel);
  else n.channels.insert(k.channel);
  if (!k.scale_by_peak_of.empty()) n.channels.insert(k.scale_by_peak_of);
}

}  // namespace

Needs needs(const ScoreDefinition& d) {
  Needs n;
  add_needs(d.root, n);
  for (const Penalty& p : d.penalties) {
    if (!p.scalar.empty()) n.simulated_scalars.insert(p.scalar);
    else n.simulated_channels.insert(p.channel);
  }
  return n;
}

Breakdown evaluate(const ScoreDefinition& d, const Comparison& c) {
  Breakdown b;
  b.root = detail::evaluate_component(d.root, c);
  b.match = b.root.value;
  for (const Penalty& p : d.penalties) {
    b.penalties.push_back(detail::evaluate_penalty(p, c));
    b.penalty += b.penalties.back().value;
  }
  b.total = b.match + b.penalty;
  return b;
}

std::vector<std::vector<double>> least_squares_residuals(const ScoreDefinition& d, const Comparison& c) {
  std::vector<std::vector<double>> out;
  detail::add_residuals(d.root, c, 1.0, out);
  return out;
}

const char* kind_name(Component::Kind k) {
  switch (k) {
    case Component::Kind::rms: return "rms";
    case Component::Kind::peak_value: return "peak_value";
    case Component::Kind::peak_time: return "peak_time";
    case Component::Kind::scalar: return "scalar";
    case Component::Kind::rms_of: return "rms_of";
  }
  return "?";
}

const char* kind_name(Penalty::Kind k) {
  switch (k) {
    case Penalty::Kind::over_limit: return "over_limit";
    case Penalty::Kind::outside_range: return "outside_range";
    case Penalty::Kind::per_unit: return "per_unit";
  }
  return "?";
}

}  // namespace kanegen::fit
