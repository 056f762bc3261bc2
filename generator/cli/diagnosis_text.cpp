// kanegen diagnose: the words of a diagnosis.json (diagnosis_steps.h)
#include <fmt/format.h>

#include "diagnosis_steps.h"

namespace kanegen::cli::diagnosis {
namespace {


std::string verdict_text(const Json& j) {
  const Json& before = j["before"];
  const Json& after = j["after"];
  std::string s;
  if (j["accepted"].empty()) {
    s = "Nothing is missing: no mechanism of the library passed the rule";
    const Json& r0 = j["rounds"].empty() ? Json() : j["rounds"][0]["candidates"];
    if (!r0.is_null() && !r0.empty()) {
      const Json* best = &r0[0];
      for (const Json& c : r0)
        if (c["fit_improvement"].get<double>() > (*best)["fit_improvement"].get<double>()) best = &c;
      s += fmt::format(" (the best, {}, improved the fit by {:.3f} and the held-out trials by {:.3f}; it needed {:.3f} and {:.3f})",
                       (*best)["mechanism"].get<std::string>(), (*best)["fit_improvement"].get<double>(),
                       (*best)["held_out_improvement"].get<double>(), (*best)["fit_needed"].get<double>(),
                       (*best)["held_out_needed"].get<double>());
    }
    return s + fmt::format(". The base scores {:.3f} % on the fitted trial and {:.3f} % on the held-out trials.\n",
                           before["fit"].get<double>(), before["held_out_mean"].get<double>());
  }
  std::vector<std::string> names;
  for (const Json& a : j["accepted"]) names.push_back(a["mechanism"].get<std::string>());
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) list += (i ? (i + 1 == names.size() ? " and " : ", ") : "") + names[i];
  std::string text = fmt::format("The base model lacks {}. Adding {} lowers the score on the fitted trial from {:.3f} % to {:.3f} % "
                                 "and on the held-out trials from {:.3f} % to {:.3f} %.",
                                 list, names.size() > 1 ? "them" : "it", before["fit"].get<double>(), after["fit"].get<double>(),
                                 before["held_out_mean"].get<double>(), after["held_out_mean"].get<double>());
  for (const Json& r : j["rounds"])
    for (const Json& l : r.value("look_alikes", Json::array()))
      text += fmt::format(" In round {}, {} did as well within the seed spread (held out {:+.3f}): the data do not tell it from {}.",
                          r["round"].get<int>(), l["mechanism"].get<std::string>(), -l["held_out_improvement"].get<double>(),
                          r["accepted"].get<std::string>());
  return text + "\n";
}

// the base's largest score leaf and largest residual cell, in words
std::string where_text(const Json& j) {
  for (const auto& [trial, t] : j["where"]["trials"].items()) {
    if (!t.contains("leaves") || t["leaves"].empty()) continue;
    const Json* leaf = &t["leaves"][0];
    for (const Json& l : t["leaves"])
      if (l["share"].get<double>() > (*leaf)["share"].get<double>()) leaf = &l;
    std::string s = fmt::format("Where: {:.0f} % of the base's squared score on {} is {} ({} of {}). ",
                                100 * (*leaf)["share"].get<double>(), trial, (*leaf)["path"].get<std::string>(),
                                (*leaf)["kind"].get<std::string>(), (*leaf)["channel"].get<std::string>());
    if (!t["cells"].empty()) {
      const Json& c = t["cells"][0];
      s += fmt::format("Of the time series, the largest residual is in {} during {} ({}), {:.0f} % of the squared score. ",
                       c["channel"].get<std::string>(), c["phase"].get<std::string>(), c["band"].get<std::string>(),
                       100 * c["score_share"].get<double>());
    }
    return s;
  }
  return "";
}

}  // namespace

std::string summary_text(const Json& j) {
  return where_text(j) + verdict_text(j);
}


}  // namespace kanegen::cli::diagnosis
