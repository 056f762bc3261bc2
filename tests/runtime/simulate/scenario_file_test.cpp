// scenario files: includes laid over each other, [remove], replace, --set, the dotted names of
// every number with the file:line:col it came from, and located errors
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "kanegen/simulate/scenario_file.h"

namespace kanegen::simulate {
namespace {

namespace fs = std::filesystem;

// a folder of scenario files for one test
struct Files {
  fs::path dir;
  explicit Files(const std::string& name) : dir(fs::temp_directory_path() / ("kanegen_scenario_" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Files() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

std::string error_of(const std::string& path) {
  try {
    ScenarioFile::load(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kBase = R"(format = "kanegen.scenario/1"
[ground]
clamp_smoothing_N = 1.0
damping = "text"

[[contact]]
name = "toe"
vertical = "toe_mtp"

[[contact]]
name = "mtp"
vertical = "toe_mtp"

[activation.knee]
t = [0.0, 0.1, 0.2]
a = [0.1, 0.5, 0.9]
)";

TEST(ScenarioFile, IncludesMergeTablesAndNamedEntries) {
  Files f("merge");
  f.write("base.toml", kBase);
  const std::string top = f.write("top.toml", R"(format = "kanegen.scenario/1"
include = ["base.toml"]
[ground]
clamp_smoothing_N = 0   # overrides the included value, keeps damping

[[contact]]
name = "mtp"
vertical = "heel"       # merged into the included entry

[[contact]]
name = "heel"           # appended
vertical = "heel"

[model]
file = "m.toml"
)");
  const ScenarioFile s = ScenarioFile::load(top);
  EXPECT_EQ(s.find("ground.clamp_smoothing_N")->number, 0.0);
  EXPECT_EQ(s.find("ground.damping")->string, "text");
  const Value* c = s.root().get("contact");
  ASSERT_EQ(c->items.size(), 3u);
  EXPECT_EQ(c->items[0].entry_name(), "toe");
  EXPECT_EQ(c->items[1].get("vertical")->string, "heel");
  EXPECT_EQ(c->items[2].entry_name(), "heel");
  // the model file relative to the file naming it
  EXPECT_EQ(s.find("model.file")->string, (f.dir / "m.toml").string());
  // every number with its dotted name and origin, in file order
  const std::vector<Parameter> ps = s.parameters();
  ASSERT_EQ(ps.size(), 7u);
  EXPECT_EQ(ps[0].name, "ground.clamp_smoothing_N");
  EXPECT_EQ(ps[0].unit, "N");
  EXPECT_EQ(ps[0].at.str(), top + ":4:1");  // the including file's value
  EXPECT_EQ(ps[1].name, "activation.knee.t.0");
  EXPECT_EQ(ps[6].name, "activation.knee.a.2");
  EXPECT_EQ(ps[6].value, 0.9);
  EXPECT_EQ(ps[6].at.file, (f.dir / "base.toml").string());
}

TEST(ScenarioFile, RemoveAndReplace) {
  Files f("remove");
  f.write("base.toml", kBase);
  const std::string top = f.write("top.toml", R"(format = "kanegen.scenario/1"
include = ["base.toml"]
[remove]
contact = ["toe"]

[[contact]]
name = "mtp"
replace = true
position = ["a", "b"]
)");
  const ScenarioFile s = ScenarioFile::load(top);
  const Value* c = s.root().get("contact");
  ASSERT_EQ(c->items.size(), 1u);
  EXPECT_EQ(c->items[0].entry_name(), "mtp");
  EXPECT_EQ(c->items[0].get("vertical"), nullptr);  // replaced whole
  EXPECT_EQ(c->items[0].get("replace"), nullptr);
  const std::string bad = f.write("bad.toml", R"(format = "kanegen.scenario/1"
include = ["base.toml"]
[remove]
contact = ["heel"]
)");
  EXPECT_EQ(error_of(bad), bad + ":4:12: remove.contact: no included entry 'heel'");
}

TEST(ScenarioFile, RemoveDropsAnIncludedSubtableOrKey) {
  Files f("remove_table");
  f.write("base.toml", kBase);
  f.write("hip.toml", "format = \"kanegen.scenario/1\"\n[activation.hip]\nt = [0.0, 0.2]\na = [0.2, 0.4]\n");
  const std::string top = f.write("top.toml", R"(format = "kanegen.scenario/1"
include = ["base.toml", "hip.toml"]
[remove]
activation = ["knee", "hip"]

[activation.knee]
a0 = 0.1
)");
  // the tabulated activation removed and given again in another form, in the same file
  const ScenarioFile s = ScenarioFile::load(top);
  const Value* a = s.root().get("activation");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(a->get("knee"), nullptr);
  EXPECT_EQ(a->get("knee")->get("t"), nullptr);
  ASSERT_NE(a->get("knee")->get("a0"), nullptr);
  EXPECT_EQ(a->fields.size(), 1u);
  // a single key too
  const std::string key = f.write("key.toml", R"(format = "kanegen.scenario/1"
include = ["base.toml"]
[remove]
ground = ["clamp_smoothing_N"]
)");
  const ScenarioFile k = ScenarioFile::load(key);
  EXPECT_EQ(k.root().get("ground")->get("clamp_smoothing_N"), nullptr);
  EXPECT_NE(k.root().get("ground")->get("damping"), nullptr);
  const std::string bad = f.write("bad.toml", R"(format = "kanegen.scenario/1"
include = ["base.toml"]
[remove]
ground = ["clamp"]
)");
  EXPECT_EQ(error_of(bad), bad + ":4:11: remove.ground: no included entry 'clamp'");
}

TEST(ScenarioFile, RemoveReachesIntoATable) {
  Files f("remove_nested");
  f.write("base.toml", R"(format = "kanegen.scenario/1"
[initial]
hip = 0.1
[[initial.clearance]]
name = "toe"
height_m = 0.003
[[initial.clearance]]
name = "heel"
height_m = 0.01
)");
  const std::string top = f.write("top.toml", R"(format = "kanegen.scenario/1"
include = ["base.toml"]
[remove]
initial.clearance = ["toe"]
)");
  const ScenarioFile s = ScenarioFile::load(top);
  const Value* c = s.root().get("initial")->get("clearance");
  ASSERT_EQ(c->items.size(), 1u);
  EXPECT_EQ(c->items[0].entry_name(), "heel");
  const std::string bad = f.write("bad.toml", R"(format = "kanegen.scenario/1"
include = ["base.toml"]
[remove]
initial.clearance = ["ankle"]
events.x = ["y"]
)");
  EXPECT_EQ(error_of(bad), bad + ":4:22: remove.initial.clearance: no included entry 'ankle'");
  const std::string bad2 = f.write("bad2.toml", R"(format = "kanegen.scenario/1"
include = ["base.toml"]
[remove]
events.x = ["y"]
)");
  EXPECT_NE(error_of(bad2).find("remove.events: no included table 'events'"), std::string::npos) << error_of(bad2);
}

TEST(ScenarioFile, SetChangesAnyValueByItsDottedName) {
  Files f("set");
  const std::string p = f.write("s.toml", kBase);
  ScenarioFile s = ScenarioFile::load(p);
  s.set("ground.clamp_smoothing_N=2.5");
  s.set("ground.damping=listing");
  s.set("activation.knee.a.1=0.25");
  s.set("model.ks6=1e7");  // a model parameter the scenario did not name
  EXPECT_EQ(s.find("ground.clamp_smoothing_N")->number, 2.5);
  EXPECT_EQ(s.find("ground.clamp_smoothing_N")->at.str(), "--set");
  EXPECT_EQ(s.find("ground.damping")->string, "listing");
  EXPECT_EQ(s.find("activation.knee.a.1")->number, 0.25);
  EXPECT_EQ(s.find("model.ks6")->number, 1e7);
  auto message = [&](const std::string& a) {
    try {
      s.set(a);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message("ground.clamp_smothing_N=1").find("no number, switch or text 'ground.clamp_smothing_N'"),
            std::string::npos);
  EXPECT_NE(message("ground.clamp_smoothing_N=abc").find("not a finite number"), std::string::npos);
  EXPECT_NE(message("ground.clamp_smoothing_N=nan").find("not a finite number"), std::string::npos);
  EXPECT_NE(message("ground=1").find("no number"), std::string::npos);
  EXPECT_NE(message("novalue").find("expected name=value"), std::string::npos);
}

TEST(ScenarioFile, ErrorsNameFileLineAndColumn) {
  Files f("errors");
  const std::string nofmt = f.write("nofmt.toml", "[ground]\nk = 1\n");
  EXPECT_EQ(error_of(nofmt), nofmt + ":1:1: missing 'format = \"kanegen.scenario/1\"'");
  const std::string wrong = f.write("wrong.toml", "format = \"kanegen.biomech.activations/1\"\n");
  EXPECT_EQ(error_of(wrong), wrong + ":1:1: 'format' must be \"kanegen.scenario/1\"");
  const std::string syntax = f.write("syntax.toml", "format = \"kanegen.scenario/1\"\n[ground\n");
  EXPECT_EQ(error_of(syntax).rfind(syntax + ":2:", 0), 0u) << error_of(syntax);
  const std::string missing = f.write("missing.toml", "format = \"kanegen.scenario/1\"\ninclude = [\"nothere.toml\"]\n");
  EXPECT_NE(error_of(missing).find(missing + ":2:12: cannot open"), std::string::npos) << error_of(missing);
  f.write("a.toml", "format = \"kanegen.scenario/1\"\ninclude = [\"b.toml\"]\n");
  const std::string b = f.write("b.toml", "format = \"kanegen.scenario/1\"\ninclude = [\"a.toml\"]\n");
  EXPECT_NE(error_of(b).find("includes itself"), std::string::npos) << error_of(b);
  EXPECT_EQ(error_of((f.dir / "absent.toml").string()), (f.dir / "absent.toml").string() + ":0:0: cannot open the file");
}

TEST(ScenarioFile, UnitsFromKeySuffixes) {
  const ScenarioFile s = ScenarioFile::parse("format = \"kanegen.scenario/1\"\n[initial.joint_angles_deg]\nknee = 20\n"
                                             "[[contact]]\nname = \"heel_m\"\nk1 = 1\n", "u.toml");
  const std::vector<Parameter> ps = s.parameters();
  EXPECT_EQ(ps[0].unit, "deg");  // its table's key
  EXPECT_EQ(ps[1].unit, "");     // an entry's name lends no unit
  EXPECT_EQ(unit_from_name("initial.joint_angles_deg.knee"), "");
  EXPECT_EQ(unit_from_name("events.t_end_s"), "s");
  EXPECT_EQ(unit_from_name("initial.clearance.toe.height_m"), "m");
  EXPECT_EQ(unit_from_name("x.rate_deg_s"), "deg/s");
  EXPECT_EQ(unit_from_name("ground.clamp_smoothing_N"), "N");
}

}  // namespace
}  // namespace kanegen::simulate
