// Bad model files: one clear "file:line:col: what" message per error class, before any derivation.
#include <gtest/gtest.h>

#include <algorithm>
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
            "bad.toml:17:11: body 'A' mass: unknown symbol 'k' in \"m*k\"");
}

TEST(ModelErrors, ExpressionDoesNotParse) {
  // the column is the fault's: here the end of the text, after the opening quote at column 8
  EXPECT_EQ(error_of(replace(kGood, "mass = \"m\"", "mass = \"m*(1+\"")),
            "bad.toml:17:14: body 'A' mass: cannot parse \"m*(1+\": the expression ends where a number, name or '(' "
            "is expected");
  EXPECT_EQ(error_of(replace(kGood, "mass = \"m\"", "mass = \"m**2\"")),
            "bad.toml:17:11: body 'A' mass: cannot parse \"m**2\": unexpected '*' (a power is written '^')");
  // never the parser library's internals
  for (const char* bad : {"m*(1+2", "m $ 2", "sin(m,)", "m m", "1.2.3*m", ")m("}) {
    std::string e = error_of(replace(kGood, "mass = \"m\"", std::string("mass = \"") + bad + "\""));
    EXPECT_EQ(e.rfind("bad.toml:17:", 0), 0u) << e;
    EXPECT_EQ(e.find("GiNaC"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(ModelErrors, EveryIndependentErrorInOneRun) {
  std::string text = replace(kGood, "mass = \"m\"", "mass = \"m*(2+\"");
  text = replace(text, "name = \"g\"\nvalue = 9.81", "name = \"g\"\nvalue = 9.81\n\n[[parameter]]\nname = \"sin\"\nvalue = 1");
  text += "\n[[output]]\nname = \"o1\"\nexpr = \"q1 * zz\"\n\n[[output]]\nname = \"o2\"\nquantity = \"position\"\npoint = \"P9\"\n";
  try {
    generate_model_from_spec(load_model_spec_from_string(text, "bad.toml"), "bad.toml");
    FAIL() << "no error";
  } catch (const ModelErrors& e) {
    ASSERT_EQ(e.errors().size(), 4u) << e.what();
    EXPECT_NE(e.errors()[0].what_only().find("'sin': the name is reserved"), std::string::npos) << e.what();
    EXPECT_NE(e.errors()[1].what_only().find("body 'A' mass: cannot parse"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.errors()[2].what()), "bad.toml:33:14: output 'o1': unknown symbol 'zz' in \"q1 * zz\"");
    // at the key that names it
    EXPECT_EQ(std::string(e.errors()[3].what()), "bad.toml:38:9: unknown point or body 'P9'");
    // what() is every error, one line each
    const std::string all = e.what();
    EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 3) << all;
  }
}

TEST(ModelErrors, UsesOfAFailedNameAreNotReportedAgain) {
  // the bad parameter 'k' is reported once, not again at each use
  std::string text = replace(kGood, "name = \"g\"\nvalue = 9.81", "name = \"g\"\nvalue = 9.81\n\n[[variable]]\nname = \"k\"\nexpr = \"m*\"");
  text = replace(text, "mass = \"m\"", "mass = \"m*k\"");
  text += "\n[[output]]\nname = \"o1\"\nexpr = \"k*q1\"\n";
  std::string e = error_of(text);
  EXPECT_NE(e.find("variable 'k': cannot parse"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(ModelErrors, DependencyNotAllowedInContext) {
  EXPECT_EQ(error_of(replace(kGood, "mass = \"m\"", "mass = \"m*q1\"")),
            "bad.toml:17:11: body 'A' mass may not depend on coordinate 'q1'");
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
