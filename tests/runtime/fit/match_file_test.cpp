// the match file reader (runtime/fit/match_file.h) on small files over the hopper scenario: the
// parameter patterns and bound forms expand against the scenario's numbers; includes drop trials and
// parameters by name; mistakes are reported at their file:line:col
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "kanegen/fit/match_file.h"
#include "kanegen/fit/objective.h"

namespace kanegen::fit {
namespace {

namespace fs = std::filesystem;
const std::string kHopper = KANEGEN_SOURCE_DIR "/examples/hopper/landing.toml";

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("kanegen_match_file_test_" + name);
  std::ofstream(p) << text;
  return p.string();
}

// a match over the hopper landing; `extra` is appended
std::string match_text(const std::string& extra) {
  return "format = \"kanegen.match/1\"\nscenario = \"" + kHopper + "\"\n"
         "[[trial]]\nname = \"a\"\nrecording = \"rec\"\n"
         "[[channel]]\nname = \"knee\"\nsimulated = \"knee_flexion_rad\"\nrecorded = \"knee_flexion\"\n"
         "[[parameter]]\nname = \"activation.knee_extensor.a[12]\"\nlower = 0.1\nupper = 0.9\n"
         "[[parameter]]\nname = \"contact_group.forefoot.k1\"\nrelative = [0.5, 2.0]\nlog = true\n"
         "[[parameter]]\nname = \"initial.com_velocity.y\"\ndelta = 0.2\nper_trial = true\n"
         "[score]\ntotal = \"s\"\n[[score.component]]\nname = \"s\"\nkind = \"rms\"\nchannel = \"knee\"\n" + extra;
}

std::string error_of(const std::string& name, const std::string& text) {
  try {
    load_match(write(name, text));
  } catch (const simulate::ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(MatchFile, PatternsAndBoundsExpandAgainstTheScenario) {
  const MatchSpec m = load_match(write("ok.toml", match_text("[optimiser]\nsigma0 = 0.05\n")));
  ASSERT_EQ(m.parameters.size(), 4u);
  EXPECT_EQ(m.parameters[0].name, "activation.knee_extensor.a1");
  EXPECT_EQ(m.parameters[1].name, "activation.knee_extensor.a2");
  EXPECT_EQ(m.parameters[0].lower, 0.1);
  const ParameterSpec& k1 = m.parameters[2];
  EXPECT_TRUE(k1.log);
  EXPECT_DOUBLE_EQ(k1.lower, 0.5 * k1.start);
  EXPECT_DOUBLE_EQ(k1.upper, 2.0 * k1.start);
  const ParameterSpec& vy = m.parameters[3];
  EXPECT_TRUE(vy.per_trial);
  EXPECT_NEAR(vy.upper - vy.lower, 0.4, 1e-12);
  EXPECT_NEAR(vy.lower + 0.2, vy.start, 1e-12);
  EXPECT_EQ(m.optimiser.sigma0, 0.05);
  EXPECT_EQ(m.optimiser.first_population, "uniform");
}

TEST(MatchFile, AnIncludeRemovesTrialsAndParametersByName) {
  const std::string base = write("base.toml", match_text(""));
  const MatchSpec m = load_match(write("refit.toml",
      "format = \"kanegen.match/1\"\ninclude = [\"" + base + "\"]\n"
      "[remove]\ntrial = [\"a\"]\nparameter = [\"contact_group.forefoot.k1\"]\n"
      "[[trial]]\nname = \"b\"\nrecording = \"rec_b\"\n"
      "[optimiser]\nfirst_population = \"around_start\"\nstart_spread = 0.02\n"));
  ASSERT_EQ(m.trials.size(), 1u);
  EXPECT_EQ(m.trials[0].name, "b");
  ASSERT_EQ(m.parameters.size(), 3u);
  for (const ParameterSpec& p : m.parameters) EXPECT_NE(p.name, "contact_group.forefoot.k1");
  EXPECT_EQ(m.optimiser.first_population, "around_start");
  EXPECT_EQ(m.optimiser.start_spread, 0.02);
}

// a match whose parameters are all removed is read (the diagnosis scores such a match once;
// kanegen match refuses it at the location of its parameter list)
TEST(MatchFile, AMatchWithNothingToVaryIsRead) {
  const std::string base = write("base.toml", match_text(""));
  const MatchSpec m = load_match(write("none.toml", "format = \"kanegen.match/1\"\ninclude = [\"" + base + "\"]\n"
      "[remove]\nparameter = [\"activation.knee_extensor.a[12]\",\n"
      "  \"contact_group.forefoot.k1\", \"initial.com_velocity.y\"]\n"));
  EXPECT_TRUE(m.parameters.empty());
  ASSERT_NE(m.tree.root().get("parameter"), nullptr);
  EXPECT_NE(m.tree.root().get("parameter")->at.file.find("kanegen_match_file_test_"), std::string::npos);
}

// each mistake at its line (what match_text appends starts at line 28, its first key at 29)
TEST(MatchFile, MistakesAreLocated) {
  const struct {
    const char* extra;
    const char* expected;
  } cases[] = {
      {"[optimiser]\nalgorithm = \"nelder_mead\"\n", ":29:1: match.optimiser: unknown algorithm 'nelder_mead'"},
      {"[optimiser]\nalgorithm = \"sga\"\nsigma0 = 0.1\n", ":30:1: match.optimiser: sigma0 is a setting of cmaes only"},
      {"[optimiser]\nsigma0 = 1.5\n", ":29:1: match.optimiser: sigma0 must be in (0, 1]"},
      {"[optimiser]\nfirst_population = \"latin\"\n", ":29:1: match.optimiser: first_population must be"},
      {"[optimiser]\nstart_spread = 0.1\n", ":29:1: match.optimiser: start_spread needs first_population = \"around_start\""},
      {"[optimiser]\npopulation = 3\n", ":29:1: match.optimiser: 'population' must be a whole number >= 5"},
      {"[[parameter]]\nname = \"activation.nothing.*\"\nlower = 0\nupper = 1\n", ":29:1: no number of the scenario matches 'activation.nothing.*'"},
      {"[scalars]\nh = { from_event = \"a\", to_event = \"b\", measure = \"height\" }\n",
       ":29:41: scalars.h: measure 'height': \"duration\" (s) or \"flight_height\" (m, g T^2 / 8)"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of("bad.toml", match_text(c.extra));
    EXPECT_NE(e.find(c.expected), std::string::npos) << "got: " << e << "\nexpected: " << c.expected;
  }
}

// a recorded scalar from two events: the time between them, or the height of a flight that long
// (g T^2 / 8, T = 0.6 s: 0.44145 m at g = 9.81)
TEST(MatchFile, ScalarsFromEventsAreATimeOrAFlightsHeight) {
  const MatchSpec m = load_match(write("scalars.toml", match_text(
      "[scalars]\ncontact = { from_event = \"touchdown\", to_event = \"takeoff\" }\n"
      "jump = { from_event = \"takeoff\", to_event = \"landing\", measure = \"flight_height\" }\nfixed = 0.3\n")));
  data::Recording r;
  r.events = {{"touchdown", 1.25}, {"takeoff", 1.5}, {"landing", 2.1}};
  std::map<std::string, double> value;
  for (const ScalarSpec& s : m.scalars) value[s.name] = recorded_scalar(s, r);
  EXPECT_NEAR(value.at("contact"), 0.25, 1e-15);
  EXPECT_NEAR(value.at("jump"), 9.81 * 0.6 * 0.6 / 8, 1e-15);
  EXPECT_EQ(value.at("fixed"), 0.3);
}

}  // namespace
}  // namespace kanegen::fit
