// parameter files: the shipped ones load; bad ones give file:line:col messages
#include <gtest/gtest.h>

#include <string>

#include "kanegen/biomech/data.h"

using namespace kanegen::biomech;

namespace {
const std::string kDir = KANEGEN_DROP_JUMP_DATA;

const char* kOneGen = R"(format = "kanegen.biomech.torque_generators/1"
[[generator]]
name = "ankle_dorsiflexion"
kind = "monoarticular_king2006"
angle = { joint = "ankle", offset = "pi", gain = 1.0 }
tmax = 99.17
t0 = 71.36
omega_max = 13.34
omega_c = 4.65
k2 = 1.95
theta_opt = 2.40
a_min = 0.79
m = 0.67
omega_1 = 0.60
sec_stiffness = 208.5
)";

std::string message_of(const std::string& text) {
  try {
    parse_torque_generators(text, "gen.toml");
  } catch (const BiomechDataError& e) {
    return e.what();
  }
  return "(no error)";
}
std::string replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}
}  // namespace

TEST(BiomechData, ShippedFilesLoad) {
  const GeneratorSet set = load_torque_generators(kDir + "/torque_generators.toml");
  const ActivationSet acts = load_activations(kDir + "/activation_appendix5.toml", set);
  ASSERT_EQ(acts.profiles.size(), 15u);
  // Appendix 5, hip monoarticular extension: a0 0.424, a1 0.990, a2 0.629, ts1 -0.01, tr1 0.103, tp 0.280, tr2 0.277
  const auto& h = acts.profiles[set.index("hip_extension_monoarticular")];
  EXPECT_DOUBLE_EQ(h.a1, 0.990);
  EXPECT_NEAR(h.ts2(), -0.01 + 0.103 + 0.280, 1e-15);
  // all fifteen rows are the table's (none a placeholder); the last, elbow extension: 0.261 0.629
  // 0.825 0.087 0.339 0.159 0.203
  for (std::size_t i = 0; i < 15; ++i) EXPECT_FALSE(acts.placeholder[i]) << set.generators[i].name;
  const auto& e = acts.profiles[set.index("elbow_extension")];
  EXPECT_DOUBLE_EQ(e.a0, 0.261);
  EXPECT_DOUBLE_EQ(e.a2, 0.825);
  EXPECT_DOUBLE_EQ(e.tr1, 0.339);
  EXPECT_NEAR(e.ts2(), 0.087 + 0.339 + 0.159, 1e-15);
  const FootContactParams c = load_ground_contact(kDir + "/ground_contact.toml");
  EXPECT_DOUBLE_EQ(c.toe_mtp.c, 3.8e6);
  EXPECT_DOUBLE_EQ(c.heel.k1, 1.0e5);
  EXPECT_DOUBLE_EQ(c.horizontal.k2, 3623);
  EXPECT_EQ(c.options.nonlinear, NonlinearTerm::x_abs_x);
}

TEST(BiomechData, ErrorsCarryFileLineColumn) {
  EXPECT_EQ(message_of(kOneGen), "(no error)");
  // a syntax error
  EXPECT_EQ(message_of(replace(kOneGen, "t0 = 71.36", "t0 = = 71.36")).rfind("gen.toml:7:", 0), 0u);
  // an unknown key (typo) at its own position
  EXPECT_EQ(message_of(replace(kOneGen, "omega_1 = 0.60", "omega1 = 0.60")),
            "gen.toml:14:1: generator 'ankle_dorsiflexion': unknown key 'omega1'");
  // a string where a number belongs
  EXPECT_EQ(message_of(replace(kOneGen, "k2 = 1.95", "k2 = \"0/52\"")),
            "gen.toml:10:6: generator 'ankle_dorsiflexion': 'k2' must be a number");
  // an impossible parameter set, reported at the generator's table
  EXPECT_NE(message_of(replace(kOneGen, "tmax = 99.17", "tmax = 60.0")).find("gen.toml:2:1: generator 'ankle_dorsiflexion': Tmax must exceed T0"), std::string::npos);
  // an unknown joint and a bad offset
  EXPECT_EQ(message_of(replace(kOneGen, "joint = \"ankle\"", "joint = \"ankel\"")).rfind("gen.toml:5:", 0), 0u);
  EXPECT_NE(message_of(replace(kOneGen, "offset = \"pi\"", "offset = \"tau\"")).find("offset 'tau'"), std::string::npos);
  // a missing parameter
  EXPECT_NE(message_of(replace(kOneGen, "a_min = 0.79\n", "")).find("missing 'a_min'"), std::string::npos);
  // the wrong file
  EXPECT_NE(message_of("format = \"x\"\n").find("gen.toml:1:10: 'format' must be"), std::string::npos);
  // no such file
  EXPECT_THROW(load_torque_generators("/nonexistent/x.toml"), BiomechDataError);
}

TEST(BiomechData, ActivationErrors) {
  const GeneratorSet set = parse_torque_generators(kOneGen, "gen.toml");
  const std::string ok = "format = \"kanegen.biomech.activations/1\"\n[activation.ankle_dorsiflexion]\n"
                         "a0 = 0.3\na1 = 0.8\na2 = 0.2\nts1 = 0.0\ntr1 = 0.1\ntp = 0.05\ntr2 = 0.1\n";
  EXPECT_NO_THROW(parse_activations(ok, "act.toml", set));
  auto msg = [&](const std::string& text) {
    try {
      parse_activations(text, "act.toml", set);
    } catch (const BiomechDataError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(msg(replace(ok, "a1 = 0.8", "a1 = 1.8")).find("act.toml:2:1: activation 'ankle_dorsiflexion': activation levels must lie in [0, 1]"), std::string::npos);
  EXPECT_NE(msg(replace(ok, "ankle_dorsiflexion", "ankle_dorsi")).find("no torque generator of that name"), std::string::npos);
  EXPECT_NE(msg("format = \"kanegen.biomech.activations/1\"\n[activation]\n").find("no activation for generator 'ankle_dorsiflexion'"), std::string::npos);
}

TEST(BiomechData, GroundContactErrors) {
  const std::string ok = "format = \"kanegen.biomech.ground_contact/1\"\n[toe_mtp]\nk1 = 1\nk2 = 1\nc = 1\n"
                         "[heel]\nk1 = 1\nk2 = 1\nc = 1\n[horizontal]\nk1 = 1\nk2 = 1\nc = 1\n"
                         "[options]\nnonlinear = \"x_cubed\"\n";
  EXPECT_EQ(parse_ground_contact(ok, "gc.toml").options.nonlinear, NonlinearTerm::x_cubed);
  try {
    parse_ground_contact(replace(ok, "x_cubed", "x_quartic"), "gc.toml");
    FAIL();
  } catch (const BiomechDataError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("gc.toml:15:", 0), 0u) << e.what();
  }
}
