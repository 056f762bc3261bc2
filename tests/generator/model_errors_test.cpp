// Bad model files: one clear "file:line:col: what" message per error class, before any derivation.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>
#include <string>

#include "kanegen/gen/pipeline.h"

namespace kanegen::gen {
namespace {

// a small valid model; tests break one thing at a time
const char* kGood = R"(name = "bad"
gravity = ["0", "-g", "0"]

[[parameter]]
name = "m"
value = 1.0

[[parameter]]
name = "g"
value = 9.81

[[coordinate]]
name = "q1"

[[body]]
name = "A"
mass = "m"
mass_centre = ["0", "-1", "0"]

[[joint]]
name = "pin"
type = "pin"
parent = "N"
child = "A"
coordinate = "q1"
)";

// the message of the ModelError raised by generating `text`, or "" when none
std::string error_of(const std::string& text, const std::string& path = "bad.toml") {
  try {
    ModelSpec spec = load_model_spec_from_string(text, path);
    generate_model_from_spec(spec, path);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

TEST(ModelErrors, GoodModelHasNone) { EXPECT_EQ(error_of(kGood), ""); }

TEST(ModelErrors, TomlSyntaxError) {
  std::string e = error_of(replace(kGood, "[[body]]", "[[body]"));
  EXPECT_EQ(e.rfind("bad.toml:15:", 0), 0u) << e;
  EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << e;
}

TEST(ModelErrors, UnknownSymbol) {
  EXPECT_EQ(error_of(replace(kGood, "mass = \"m\"", "mass = \"m*k\"")),
            "bad.toml:17:8: body 'A' mass: unknown symbol 'k' in \"m*k\"");
}

TEST(ModelErrors, ExpressionDoesNotParse) {
  std::string e = error_of(replace(kGood, "mass = \"m\"", "mass = \"m*(1+\""));
  EXPECT_EQ(e.rfind("bad.toml:17:", 0), 0u) << e;
  EXPECT_NE(e.find("cannot parse \"m*(1+\""), std::string::npos) << e;
}

TEST(ModelErrors, DependencyNotAllowedInContext) {
  EXPECT_EQ(error_of(replace(kGood, "mass = \"m\"", "mass = \"m*q1\"")),
            "bad.toml:17:8: body 'A' mass may not depend on coordinate 'q1'");
}

TEST(ModelErrors, DuplicateName) {
  std::string e = error_of(replace(kGood, "name = \"g\"", "name = \"m\""));
  EXPECT_EQ(e, "bad.toml:9:8: duplicate parameter name 'm'") << e;
  // the same name in two kinds of scalar
  e = error_of(replace(kGood, "name = \"q1\"", "name = \"g\"\nspeed = \"u1\""));
  EXPECT_NE(e.find("duplicate name 'g' (coordinate; first declared at bad.toml:9:8)"), std::string::npos) << e;
}

TEST(ModelErrors, BadOutputGroup) {
  const std::string with_output = std::string(kGood) + "\n[[output]]\nname = \"c\"\nquantity = \"position\"\npoint = \"A\"\n";
  std::string e = error_of(with_output + "\n[[output_group]]\nname = \"g1\"\noutputs = [\"c_x\", \"c\"]\n");
  EXPECT_NE(e.find("output_group 'g1': no output 'c' (components are named like 'p_x')"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("bad.toml:", 0), 0u) << e;
  e = error_of(with_output + "\n[[output_group]]\nname = \"g1\"\noutputs = [\"c_x\", \"c_x\"]\n");
  EXPECT_NE(e.find("output 'c_x' listed twice"), std::string::npos) << e;
  e = error_of(with_output + "\n[[output_group]]\nname = \"g1\"\noutputs = []\n");
  EXPECT_NE(e.find("output_group 'g1': 'outputs' must name at least one output"), std::string::npos) << e;
  EXPECT_EQ(error_of(with_output + "\n[[output_group]]\nname = \"g1\"\noutputs = [\"c_y\"]\n"), "");
}

TEST(ModelErrors, BodyWithoutMass) {
  EXPECT_EQ(error_of(replace(kGood, "mass = \"m\"\n", "")), "bad.toml:16:8: body 'A' has no mass");
}

TEST(ModelErrors, JointClosingALoop) {
  std::string text = replace(kGood, "[[joint]]", R"([[coordinate]]
name = "q2"

[[body]]
name = "B"
mass = "m"

[[joint]]
name = "elbow"
type = "pin"
parent = "A"
child = "B"
coordinate = "q2"

[[joint]]
name = "loop"
type = "pin"
parent = "N"
child = "B"
coordinate = "q2"

[[joint]])");
  std::string e = error_of(text);
  EXPECT_EQ(e.rfind("bad.toml:", 0), 0u) << e;
  EXPECT_NE(e.find("joint 'loop' closes a loop: body 'B' already has parent joint 'elbow'"), std::string::npos) << e;
}

TEST(ModelErrors, MissingIncludedFile) {
  std::string e = error_of("include = [\"nowhere.toml\"]\n", "dir/variant.toml");
  EXPECT_EQ(e, "dir/variant.toml:1:12: cannot open included file 'dir/nowhere.toml'");
}

TEST(ModelErrors, MissingModelFile) {
  try {
    load_model_spec("/nonexistent/model.toml");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/model.toml:0:0: cannot open the model file");
  }
}

TEST(ModelErrors, UnknownKeyIsNotIgnored) {
  EXPECT_EQ(error_of(replace(kGood, "mass = \"m\"", "mass = \"m\"\nmas_centre = [\"0\", \"0\", \"0\"]")),
            "bad.toml:18:14: body 'A': unknown key 'mas_centre'");
}

TEST(ModelErrors, UnusedCoordinate) {
  EXPECT_EQ(error_of(replace(kGood, "[[body]]", "[[coordinate]]\nname = \"q9\"\n\n[[body]]")),
            "bad.toml:16:8: coordinate 'q9' is not used by any joint, frame or point");
}

TEST(ModelErrors, UnknownPointAndBody) {
  EXPECT_EQ(error_of(replace(kGood, "coordinate = \"q1\"", "coordinate = \"q1\"\nlocation = \"P\"")),
            "bad.toml:26:12: unknown point 'P'");
  EXPECT_EQ(error_of(replace(kGood, "child = \"A\"", "child = \"Z\"")), "bad.toml:21:8: joint 'pin': child 'Z' is not a body");
}

TEST(ModelErrors, KinematicEquationNotLinearInSpeeds) {
  std::string e = error_of(replace(kGood, "name = \"q1\"", "name = \"q1\"\nqdot = \"u1*u1\""));
  EXPECT_NE(e.find("qdot of coordinate 'q1' is not linear in the speeds"), std::string::npos) << e;
}

TEST(ModelErrors, ExpressionsWithoutARealCppForm) {
  EXPECT_EQ(error_of(replace(kGood, "mass = \"m\"", "mass = \"m*I\"")),
            "bad.toml:17:8: body 'A' mass: \"m*I\" has the complex number I");
  EXPECT_EQ(error_of(replace(kGood, "mass = \"m\"", "mass = \"m*acos(2)\"")),
            "bad.toml:17:8: body 'A' mass: acos(2) is not a real number");
  EXPECT_EQ(error_of(replace(kGood, "mass = \"m\"", "mass = \"m*sqrt(-1)\"")),
            "bad.toml:17:8: body 'A' mass: \"m*sqrt(-1)\" has the complex number I");
  std::string e = error_of(replace(kGood, "mass = \"m\"", "mass = \"m*step(m)\""));
  EXPECT_NE(e.find("bad.toml:17:8: body 'A' mass: function 'step' is not supported"), std::string::npos) << e;
  EXPECT_EQ(error_of(replace(kGood, "value = 1.0", "value = inf")), "bad.toml:6:9: parameter 'm': 'value' must be a finite number");
}

TEST(ModelErrors, SpeedsMustBeLinearAndUsed) {
  EXPECT_EQ(error_of(replace(kGood, "name = \"q1\"", "name = \"q1\"\nqdot = \"u1^2\"")),
            "bad.toml:14:8: qdot of coordinate 'q1' is not linear in the speeds (it has 'u1' times 'u1')");
  EXPECT_EQ(error_of(replace(kGood, "name = \"q1\"", "name = \"q1\"\nqdot = \"0\"")),
            "bad.toml:13:8: speed 'u1' appears in no kinematic equation (qdot): it would move nothing");
}

TEST(ModelErrors, WriteLeavesNoPartialOutput) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("kanegen_no_partial_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::path model = dir / "m.toml";
  fs::create_directories(dir);
  std::ofstream(model) << replace(kGood, "mass = \"m\"", "mass = \"m*k\"");
  EXPECT_THROW(write_generated(generate_model(model.string()), (dir / "out").string()), ModelError);
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kanegen::gen
