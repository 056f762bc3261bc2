// Reuse: include, override, replace and remove; a compliant joint turned into a pin joint.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "kanegen/gen/pipeline.h"
#include "numeric_eval.h"

namespace kanegen::gen {
namespace {

namespace fs = std::filesystem;

// two point masses, elbow compliant (planar translation with a linear spring)
const char* kBase = R"(name = "base"
gravity = ["0", "-g", "0"]
[[parameter]]
name = "m1"
value = 1.0
[[parameter]]
name = "m2"
value = 0.8
[[parameter]]
name = "l1"
value = 1.0
[[parameter]]
name = "l2"
value = 0.7
[[parameter]]
name = "g"
value = 9.81
[[parameter]]
name = "k"
value = 1e4
[[coordinate]]
name = "q1"
[[coordinate]]
name = "q2"
[[coordinate]]
name = "dx"
speed = "udx"
[[coordinate]]
name = "dy"
speed = "udy"
[[body]]
name = "A"
mass = "m1"
mass_centre = ["0", "-l1", "0"]
[[body]]
name = "B"
mass = "m2"
mass_centre = ["0", "-l2", "0"]
[[point]]
name = "P1"
body = "A"
position = ["0", "-l1", "0"]
[[joint]]
name = "shoulder"
type = "pin"
parent = "N"
child = "A"
coordinate = "q1"
[[joint]]
name = "elbow"
type = "compliant"
parent = "A"
child = "B"
location = "P1"
angle = "q2 - q1"
translation = ["dx", "dy"]
spring = ["-k*dx", "-k*dy"]
)";

class Overlay : public ::testing::Test {
 protected:
  void SetUp() override {
    // one folder per test: ctest runs the tests of this fixture in parallel processes
    dir_ = fs::temp_directory_path() /
           ("kanegen_overlay_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "variants");
    std::ofstream(dir_ / "base.toml") << kBase;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  void expect_library_gives(const std::string& base, const std::vector<std::string>& mechanisms,
                            const std::string& fuller);
  fs::path dir_;
};

TEST_F(Overlay, CompliantJointBecomesPin) {
  std::string v = write("variants/pin.toml", R"(include = ["../base.toml"]
name = "pin"
[[joint]]
name = "elbow"
override = true
type = "pin"
drop = ["translation", "spring"]
[remove]
coordinate = ["dx", "dy"]
)");
  GeneratedModel base = generate_model((dir_ / "base.toml").string());
  GeneratedModel pin = generate_model(v);
  EXPECT_EQ(base.system.q.size(), 4u);
  ASSERT_EQ(pin.system.q.size(), 2u);
  EXPECT_EQ(pin.system.name, "pin");
  EXPECT_EQ(pin.system.forces.size(), 0u);  // the spring went with the compliant joint
  // both files are dependencies of the variant
  ASSERT_EQ(pin.system.files.size(), 2u);
  EXPECT_EQ(fs::path(pin.system.files[1]).filename(), "base.toml");

  // the pin variant is the textbook double pendulum
  std::vector<double> q = {0.3, -0.7}, u = {1.1, -0.4}, p = {1.0, 0.8, 1.0, 0.7, 9.81, 1e4};
  auto n = testing::evaluate(pin.system, pin.equations, 0, q, u, {0, 0}, {}, p);
  const double m1 = 1, m2 = 0.8, l1 = 1, l2 = 0.7, g = 9.81;
  EXPECT_NEAR(n.M[0], (m1 + m2) * l1 * l1, 1e-14);
  EXPECT_NEAR(n.M[1], m2 * l1 * l2 * std::cos(q[0] - q[1]), 1e-14);
  EXPECT_NEAR(n.M[3], m2 * l2 * l2, 1e-14);
  EXPECT_NEAR(n.F[0], -m2 * l1 * l2 * std::sin(q[0] - q[1]) * u[1] * u[1] - (m1 + m2) * g * l1 * std::sin(q[0]), 1e-13);
  EXPECT_NEAR(n.F[1], m2 * l1 * l2 * std::sin(q[0] - q[1]) * u[0] * u[0] - m2 * g * l2 * std::sin(q[1]), 1e-13);

  // and the compliant model at zero stretch has the same M block for (q1, q2)
  auto c = testing::evaluate(base.system, base.equations, 0, {0.3, -0.7, 0, 0}, {1.1, -0.4, 0, 0}, {0, 0, 0, 0}, {}, p);
  EXPECT_NEAR(c.M[0 * 4 + 0], n.M[0], 1e-14);
  EXPECT_NEAR(c.M[0 * 4 + 1], n.M[1], 1e-14);
  EXPECT_NEAR(c.M[1 * 4 + 1], n.M[3], 1e-14);
}

TEST_F(Overlay, FixFreezesCoordinates) {
  // the one-line way: freeze the translation; the spring joins coincident points and does no work
  std::string v = write("variants/fixed.toml", "include = [\"../base.toml\"]\n[fix]\ndx = 0.0\ndy = 0\n");
  GeneratedModel g = generate_model(v);
  ASSERT_EQ(g.system.q_names, (std::vector<std::string>{"q1", "q2"}));
  ASSERT_EQ(g.system.u_names, (std::vector<std::string>{"u1", "u2"}));
  std::vector<double> q = {0.3, -0.7}, u = {1.1, -0.4}, p = {1.0, 0.8, 1.0, 0.7, 9.81, 1e4};
  auto n = testing::evaluate(g.system, g.equations, 0, q, u, {0, 0}, {}, p);
  const double m1 = 1, m2 = 0.8, l1 = 1, l2 = 0.7, gr = 9.81;
  EXPECT_NEAR(n.M[1], m2 * l1 * l2 * std::cos(q[0] - q[1]), 1e-14);
  EXPECT_NEAR(n.F[0], -m2 * l1 * l2 * std::sin(q[0] - q[1]) * u[1] * u[1] - (m1 + m2) * gr * l1 * std::sin(q[0]), 1e-13);
  // a frozen coordinate at a non-zero value moves the elbow point: bob 2 hangs 0.1 lower
  std::string w = write("variants/offset.toml", "include = [\"../base.toml\"]\n[fix]\ndx = 0.0\ndy = -0.1\n");
  GeneratedModel h = generate_model(w);
  auto k = testing::evaluate(h.system, h.equations, 0, {0, 0}, {0, 0}, {0, 0}, {}, p);
  EXPECT_NEAR(k.F[0], 0.0, 1e-12);          // hanging straight down: no gravity torque
  EXPECT_NEAR(k.F[1], 0.0, 1e-12);
  EXPECT_NEAR(k.M[0], 1.0 * 1.0 + 0.8 * 1.1 * 1.1, 1e-14);  // bob 2 at 1.1 from the pivot
  EXPECT_THROW(generate_model(write("bad_fix.toml", "include = \"base.toml\"\n[fix]\nqq = 0\n")), ModelError);
}

// [remove] fix: an overlay frees what an included file froze (a compliant joint given back to a pin
// variant); freeing everything gives the base's equations exactly
TEST_F(Overlay, RemoveFixFreesFrozenCoordinates) {
  write("variants/fixed.toml", "include = [\"../base.toml\"]\n[fix]\ndx = 0.0\ndy = 0\n");
  GeneratedModel half = generate_model(write("variants/half.toml", "include = [\"fixed.toml\"]\n[remove]\nfix = [\"dy\"]\n"));
  EXPECT_EQ(half.system.q_names, (std::vector<std::string>{"q1", "q2", "dy"}));
  GeneratedModel free = generate_model(write("variants/free.toml", "include = [\"fixed.toml\"]\n[remove]\nfix = [\"dx\", \"dy\"]\n"));
  GeneratedModel base = generate_model((dir_ / "base.toml").string());
  ASSERT_EQ(free.system.q_names, base.system.q_names);
  const std::vector<double> q = {0.3, -0.7, 0.01, -0.02}, u = {1.1, -0.4, 0.2, 0.1}, p = {1.0, 0.8, 1.0, 0.7, 9.81, 1e4};
  auto a = testing::evaluate(free.system, free.equations, 0, q, u, {0, 0, 0, 0}, {}, p);
  auto b = testing::evaluate(base.system, base.equations, 0, q, u, {0, 0, 0, 0}, {}, p);
  for (std::size_t i = 0; i < a.M.size(); ++i) EXPECT_EQ(a.M[i], b.M[i]) << i;
  for (std::size_t i = 0; i < a.F.size(); ++i) EXPECT_EQ(a.F[i], b.F[i]) << i;
  try {
    generate_model(write("variants/bad.toml", "include = [\"fixed.toml\"]\n[remove]\nfix = [\"q1\"]\n"));
    FAIL() << "freeing a coordinate nobody froze was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml:3:8: remove: no included file fixes 'q1'"), std::string::npos) << e.what();
  }
}

// `base` with the mechanisms' model overlays of the drop-jump library laid over it, against
// `fuller`: the same coordinates and, at a state away from rest, the same equations
void Overlay::expect_library_gives(const std::string& base, const std::vector<std::string>& mechanisms,
                                   const std::string& fuller) {
  const std::string src = KANEGEN_SOURCE_DIR;
  std::string includes = "\"" + src + "/models/drop_jump/" + base + "\"";
  for (const auto& m : mechanisms) includes += ", \"" + src + "/mechanisms/drop_jump/" + m + "/model.toml\"";
  GeneratedModel all = generate_model(write("variants/all.toml", "name = \"all\"\ninclude = [" + includes + "]\n"));
  GeneratedModel ref = generate_model(src + "/models/drop_jump/" + fuller);
  ASSERT_EQ(all.system.q_names, ref.system.q_names);
  const std::size_t n = ref.system.q.size();
  std::vector<double> q(n), u(n), r(ref.system.r.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) q[i] = 0.01 * std::sin(1.7 * i + 0.3), u[i] = 0.1 * std::cos(0.9 * i);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = 10.0 * std::sin(0.7 * i);
  const std::vector<double> zero(n, 0.0);
  auto a = testing::evaluate(all.system, all.equations, 0, q, u, zero, r, all.system.p_defaults);
  auto b = testing::evaluate(ref.system, ref.equations, 0, q, u, zero, r, ref.system.p_defaults);
  for (std::size_t i = 0; i < a.M.size(); ++i) EXPECT_NEAR(a.M[i], b.M[i], 1e-12 * (1 + std::fabs(b.M[i]))) << i;
  for (std::size_t i = 0; i < a.F.size(); ++i) EXPECT_NEAR(a.F[i], b.F[i], 1e-12 * (1 + std::fabs(b.F[i]))) << i;
}

// the pin model with all five compliant joints of the library given back is the compliant model
TEST_F(Overlay, PinModelWithTheLibrarysCompliantJointsIsTheCompliantModel) {
  expect_library_gives("pin.toml",
                       {"compliant_ankle", "compliant_knee", "compliant_hip", "compliant_mid_trunk", "compliant_shoulder"},
                       "compliant.toml");
}

// the rigid model with the library's three wobbling masses given back is the pin model
TEST_F(Overlay, RigidModelWithTheLibrarysWobblingMassesIsThePinModel) {
  expect_library_gives("rigid.toml", {"shank_wobbling_mass", "thigh_wobbling_mass", "trunk_wobbling_mass"},
                       "pin.toml");
}

TEST_F(Overlay, OverrideMustDropKeysThatNoLongerApply) {
  std::string v = write("variants/stale.toml", R"(include = ["../base.toml"]
[[joint]]
name = "elbow"
override = true
type = "pin"
[remove]
coordinate = ["dx", "dy"]
)");
  try {
    generate_model(v);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'elbow': 'translation' does not apply to a pin joint (drop it"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(Overlay, ParameterOverrideAndReplace) {
  std::string v = write("variants/heavy.toml", R"(include = "../base.toml"
[[parameter]]
name = "m2"
override = true
value = 5.0
[[body]]
name = "A"
replace = true
mass = "2*m1"
)");
  GeneratedModel g = generate_model(v);
  EXPECT_EQ(g.spec.parameters[1].value, 5.0);
  // replaced body A: mass 2*m1, mass centre at the origin (the replacement gave none)
  auto n = testing::evaluate(g.system, g.equations, 0, {0.3, -0.7, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {},
                             {1.0, 5.0, 1.0, 0.7, 9.81, 1e4});
  EXPECT_NEAR(n.M[0], 5.0 * 1.0, 1e-14);  // only m2 (at distance l1) contributes to M11
}

TEST_F(Overlay, DiamondIncludeAndOwnName) {
  // a.toml includes b and c, both include base: base is merged once; a variant without a name is
  // named after its own file, not its base
  write("b.toml", "include = \"base.toml\"\n");
  write("c.toml", "include = \"base.toml\"\n");
  std::string a = write("a.toml", "include = [\"b.toml\", \"c.toml\"]\n");
  GeneratedModel g = generate_model(a);
  EXPECT_EQ(g.system.name, "a");
  EXPECT_EQ(g.system.q.size(), 4u);
}

TEST_F(Overlay, Errors) {
  std::string dup = write("dup.toml", "include = \"base.toml\"\n[[parameter]]\nname = \"k\"\nvalue = 1.0\n");
  try {
    generate_model(dup);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("dup.toml:3:8: duplicate parameter name 'k' (first defined at"), std::string::npos)
        << e.what();
  }
  std::string rm = write("rm.toml", "include = \"base.toml\"\n[remove]\njoint = [\"knee\"]\n");
  try {
    generate_model(rm);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("rm.toml:3:10: remove: there is no joint named 'knee'"), std::string::npos)
        << e.what();
  }
  // removing a coordinate a joint still uses
  std::string dangling = write("dangling.toml", "include = \"base.toml\"\n[remove]\ncoordinate = [\"dx\"]\n");
  try {
    generate_model(dangling);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'elbow': 'dx' is not a coordinate"), std::string::npos) << e.what();
  }
  std::string self = write("self.toml", "include = \"self.toml\"\n");
  try {
    generate_model(self);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("includes itself"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kanegen::gen
