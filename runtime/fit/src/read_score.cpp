// kanegen fit: the `score` table: a preset's name, or a definition of one's own.
#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "kanegen/fit/score_file.h"
#include "read_components.h"

namespace kanegen::fit {

ScoreDefinition read_score(const simulate::Value& score) {
  const simulate::detail::Table t(score, "score");
  if (t.has("preset")) {
    t.only({"preset"});
    const std::string name = t.string("preset");
    const std::vector<std::string> known = preset_names();
    if (std::find(known.begin(), known.end(), name) == known.end())
      t.error("preset", fmt::format("no preset '{}' (known: {})", name, fmt::join(known, ", ")));
    return preset(name);
  }
  t.only({"total", "component", "penalty"});
  ScoreDefinition d;
  d.root = detail::read_component_tree(t);
  d.penalties = detail::read_penalties(t);
  return d;
}

}  // namespace kanegen::fit
