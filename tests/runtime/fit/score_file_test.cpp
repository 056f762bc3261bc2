// score definitions read from a match file's `score` table: presets, definitions of one's own, and
// the file:line:col errors of bad ones (the file's line 1 is its format line)
#include "test_support.h"

namespace kanegen::fit::test {
namespace {

TEST(ScoreFile, PresetByName) {
  const ScoreDefinition d = definition("[score]\npreset = \"mcerlain_naylor2017\"\n");
  EXPECT_EQ(d.preset, "mcerlain_naylor2017");
  EXPECT_EQ(d.root.name, "score");
  EXPECT_EQ(d.root.kind, Component::Kind::rms_of);
  ASSERT_EQ(d.root.of.size(), 5u);
  EXPECT_EQ(d.root.of[4].name, "jump_height");
  EXPECT_EQ(preset_names(), (std::vector<std::string>{"mcerlain_naylor2017", "mcerlain_naylor2017_com"}));
}

TEST(ScoreFile, OwnDefinitionKeepsTheFileOrder) {
  const ScoreDefinition d = definition(R"(
[score]
total = "s"
[[score.component]]
name = "s"
kind = "rms_of"
of = ["b", "a"]
[[score.component]]
name = "a"
kind = "peak_time"
channel = "fz"
peak = "min"
[[score.component]]
name = "b"
kind = "rms"
channel = "x"
scale = 57.29577951308232
[[score.penalty]]
name = "p"
kind = "outside_range"
channel = "x"
range = [-1, 2]
)");
  EXPECT_EQ(d.preset, "");
  ASSERT_EQ(d.root.of.size(), 2u);
  EXPECT_EQ(d.root.of[0].name, "b");
  EXPECT_EQ(d.root.of[0].scale, 57.29577951308232);
  EXPECT_EQ(d.root.of[1].extreme, Component::Extreme::min);
  EXPECT_EQ(d.root.of[1].at.str(), "match.toml:9:1");
  ASSERT_EQ(d.penalties.size(), 1u);
  EXPECT_EQ(d.penalties[0].lo, -1);
  EXPECT_EQ(d.penalties[0].hi, 2);
  EXPECT_EQ(d.penalties[0].weight, 1);
}

const char* const kLeafX = "[[score.component]]\nname = \"x\"\nkind = \"rms\"\nchannel = \"x\"\n";

TEST(ScoreFile, UnknownKeysAndKinds) {
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\n[[score.component]]\nname = \"x\"\nkind = \"rms\"\nchannel = \"x\"\nscael = 2\n"),
            "match.toml:8:1: score component 'x': unknown key 'scael'");
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\n[[score.component]]\nname = \"x\"\nkind = \"mean\"\n"),
            "match.toml:6:1: score component 'x': kind 'mean' is not one of rms, peak_value, peak_time, scalar, rms_of");
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\nweights = 1\n" + std::string(kLeafX)),
            "match.toml:4:1: score: unknown key 'weights'");
  // a key of another kind
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\n[[score.component]]\nname = \"x\"\nkind = \"scalar\"\nscalar = \"a\"\n"
                     "scale_by_peak_of = \"fz\"\n"),
            "match.toml:8:1: score component 'x': unknown key 'scale_by_peak_of'");
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\n" + std::string(kLeafX) + "[[score.penalty]]\nname = \"p\"\n"
                     "kind = \"over_limit\"\nscalar = \"a\"\nlimit = 1\nrange = [0, 1]\n"),
            "match.toml:13:9: score penalty 'p': unknown key 'range'");
}

TEST(ScoreFile, MissingAndMistypedValues) {
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\n[[score.component]]\nname = \"x\"\nkind = \"rms\"\n"),
            "match.toml:4:1: score component 'x': missing 'channel'");
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\n" + std::string(kLeafX) + "scale = \"2\"\n"),
            "match.toml:8:1: score component 'x': 'scale' must be a number");
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\n" + std::string(kLeafX) + "scale = -2\n"),
            "match.toml:8:1: score component 'x': 'scale' must be a finite number >= 0");
  EXPECT_EQ(error_of("[score]\n" + std::string(kLeafX)), "match.toml:2:1: score: missing 'total'");
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\ncomponent = 3\n"),
            "match.toml:4:1: score: 'component' must be an array of tables ([[score.component]])");
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\n" + std::string(kLeafX) + "peak = \"max\"\n"),
            "match.toml:8:1: score component 'x': unknown key 'peak'");
}

TEST(ScoreFile, TreeErrorsPointAtTheName) {
  const std::string leaf_a = "[[score.component]]\nname = \"a\"\nkind = \"scalar\"\nscalar = \"a\"\n";
  // line 7: of = ["a", "nope"], "nope" at column 12 (an array's items point at themselves)
  EXPECT_EQ(error_of("[score]\ntotal = \"g\"\n[[score.component]]\nname = \"g\"\nkind = \"rms_of\"\nof = [\"a\", \"nope\"]\n" + leaf_a),
            "match.toml:7:12: score: no component named 'nope'");
  EXPECT_EQ(error_of("[score]\ntotal = \"nope\"\n" + leaf_a), "match.toml:3:1: score: no component named 'nope'");
  // a cycle: g -> h -> g
  EXPECT_EQ(error_of("[score]\ntotal = \"g\"\n[[score.component]]\nname = \"g\"\nkind = \"rms_of\"\nof = [\"h\"]\n"
                     "[[score.component]]\nname = \"h\"\nkind = \"rms_of\"\nof = [\"g\"]\n"),
            "match.toml:11:7: score: component 'g' contains itself");
  // used twice
  EXPECT_EQ(error_of("[score]\ntotal = \"g\"\n[[score.component]]\nname = \"g\"\nkind = \"rms_of\"\nof = [\"a\", \"a\"]\n" + leaf_a),
            "match.toml:7:12: score: component 'a' is used a second time (give it a second name)");
  // defined but not part of the total
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\n" + std::string(kLeafX) + leaf_a),
            "match.toml:8:1: score: component 'a' is not part of the total");
  EXPECT_EQ(error_of("[score]\ntotal = \"x\"\n" + std::string(kLeafX) + kLeafX),
            "match.toml:8:1: 'x' appears twice in this file");
}

TEST(ScoreFile, GroupErrors) {
  const std::string leaves = "[[score.component]]\nname = \"a\"\nkind = \"scalar\"\nscalar = \"a\"\n"
                             "[[score.component]]\nname = \"b\"\nkind = \"scalar\"\nscalar = \"b\"\n";
  const std::string group = "[score]\ntotal = \"g\"\n[[score.component]]\nname = \"g\"\nkind = \"rms_of\"\nof = [\"a\", \"b\"]\n";
  EXPECT_EQ(error_of(group + "weights = [1]\n" + leaves),
            "match.toml:8:11: score component 'g': 'weights' must have one weight per name in 'of' (2)");
  EXPECT_EQ(error_of(group + "weights = [1, -1]\n" + leaves),
            "match.toml:8:11: score component 'g': every weight must be a finite number >= 0");
  EXPECT_EQ(error_of(group + "weights = [0, 0]\n" + leaves),
            "match.toml:8:11: score component 'g': the weights must not all be 0");
  EXPECT_EQ(error_of("[score]\ntotal = \"g\"\n[[score.component]]\nname = \"g\"\nkind = \"rms_of\"\nof = []\n"),
            "match.toml:7:6: score component 'g': 'of' must be a list of component names");
}

TEST(ScoreFile, PenaltyErrors) {
  const std::string head = "[score]\ntotal = \"x\"\n" + std::string(kLeafX) + "[[score.penalty]]\nname = \"p\"\n";
  // the penalty's table starts on line 8
  EXPECT_EQ(error_of(head + "kind = \"over_limit\"\nscalar = \"a\"\nchannel = \"b\"\nlimit = 1\n"),
            "match.toml:8:1: score penalty 'p': give exactly one of 'scalar' and 'channel'");
  EXPECT_EQ(error_of(head + "kind = \"over_limit\"\nscalar = \"a\"\n"), "match.toml:8:1: score penalty 'p': missing 'limit'");
  EXPECT_EQ(error_of(head + "kind = \"outside_range\"\nchannel = \"a\"\nrange = [2, 1]\n"),
            "match.toml:12:9: score penalty 'p': 'range' must be [lo, hi] with lo <= hi");
  EXPECT_EQ(error_of(head + "kind = \"per_unit\"\nchannel = \"a\"\n"),
            "match.toml:11:1: score penalty 'p': per_unit reads a scalar ('scalar = ...'), not a channel");
  EXPECT_EQ(error_of(head + "kind = \"per_unit\"\nscalar = \"a\"\nweight = -1\n"),
            "match.toml:12:1: score penalty 'p': 'weight' must be >= 0");
  EXPECT_EQ(error_of(head + "kind = \"cap\"\n"),
            "match.toml:10:1: score penalty 'p': kind 'cap' is not one of over_limit, outside_range, per_unit");
  EXPECT_EQ(error_of(head + "kind = \"per_unit\"\nscalar = \"a\"\n[[score.penalty]]\nname = \"p\"\nkind = \"per_unit\"\nscalar = \"b\"\n"),
            "match.toml:12:1: 'p' appears twice in this file");
}

TEST(ScoreFile, PresetErrors) {
  EXPECT_EQ(error_of("[score]\npreset = \"wilson2006\"\n"),
            "match.toml:3:1: score: no preset 'wilson2006' (known: mcerlain_naylor2017, mcerlain_naylor2017_com)");
  EXPECT_EQ(error_of("[score]\npreset = \"mcerlain_naylor2017\"\ntotal = \"x\"\n"),
            "match.toml:4:1: score: unknown key 'total'");
  EXPECT_THROW(preset_text("wilson2006"), std::invalid_argument);
}

TEST(ScoreFile, NumbersCanBeSetByTheirDottedNames) {
  // a definition's numbers are match-file parameters like any other (--set)
  auto f = simulate::ScenarioFile::parse("format = \"kanegen.match/1\"\n[score]\ntotal = \"x\"\n" + std::string(kLeafX) + "scale = 1\n",
                                         "match.toml", "kanegen.match/1");
  f.set("score.component.x.scale=3");
  EXPECT_EQ(read_score(*f.root().get("score")).root.scale, 3);
}

}  // namespace
}  // namespace kanegen::fit::test
