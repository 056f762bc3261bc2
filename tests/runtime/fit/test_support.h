// helpers of the fit tests: series on a uniform time base, score definitions from TOML text, and
// the message of a bad definition
#pragma once

#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "kanegen/fit/score.h"
#include "kanegen/fit/score_file.h"
#include "kanegen/simulate/scenario_file.h"

namespace kanegen::fit::test {

constexpr double kDeg = M_PI / 180.0;

// n samples every dt s from 0, values f(t)
inline Series sampled(int n, double dt, const std::function<double(double)>& f) {
  Series s;
  for (int i = 0; i < n; ++i) {
    s.t.push_back(i * dt);
    s.v.push_back(f(i * dt));
  }
  return s;
}

// the same times, values f(t, v)
inline Series mapped(const Series& s, const std::function<double(double, double)>& f) {
  Series out = s;
  for (std::size_t i = 0; i < s.v.size(); ++i) out.v[i] = f(s.t[i], s.v[i]);
  return out;
}

// a match file holding `body` (its [score] table and entries), read as "match.toml"
inline ScoreDefinition definition(const std::string& body) {
  const auto f = simulate::ScenarioFile::parse("format = \"kanegen.match/1\"\n" + body, "match.toml", "kanegen.match/1");
  return read_score(*f.root().get("score"));
}

// the ScenarioError message of a bad definition, or "" if it was read
inline std::string error_of(const std::string& body) {
  try {
    definition(body);
  } catch (const simulate::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace kanegen::fit::test
