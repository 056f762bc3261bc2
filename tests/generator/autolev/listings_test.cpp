// The importer's own test listings (listings/*.al), each written with the constructs real lab
// listings use, against the same systems derived independently with SymPy's KanesMethod
// (reference/kanes_method.py, run when the listings were written; its numbers are stored in
// reference/*.json): M, F and q' at seeded states.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "kanegen/gen/autolev.h"
#include "kanegen/gen/pipeline.h"
#include "numeric_eval.h"

namespace kanegen::gen {
namespace {

const std::string kDir = std::string(KANEGEN_SOURCE_DIR) + "/tests/generator/autolev/";

nlohmann::json reference(const std::string& name) {
  std::ifstream in(kDir + "reference/" + name + ".json");
  return nlohmann::json::parse(in);
}

GeneratedModel imported(const std::string& name, std::vector<std::string>* warnings = nullptr) {
  AutolevImport im = import_autolev(kDir + "listings/" + name + ".al");
  if (warnings) *warnings = im.warnings;
  return generate_model_from_spec(imported_model_spec(im), name);
}

double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::max(std::abs(a), std::abs(b))); }

// parameters: the listing's own values (checked against the reference), or the reference's
// where the listing leaves them to the user (never assigned VARIABLES)
std::vector<double> parameters(const GeneratedModel& g, const nlohmann::json& ref, bool listing_values) {
  std::vector<double> p = g.system.p_defaults;
  for (size_t i = 0; i < p.size(); ++i) {
    const std::string& n = g.system.p_names[i];
    if (!ref["p"].contains(n)) continue;
    if (listing_values) EXPECT_DOUBLE_EQ(p[i], ref["p"][n].get<double>()) << n;
    else p[i] = ref["p"][n].get<double>();
  }
  return p;
}

void compare(const std::string& name, bool listing_values) {
  nlohmann::json ref = reference(name);
  GeneratedModel g = imported(name);
  ASSERT_EQ(g.system.q_names, ref["q"].get<std::vector<std::string>>());
  ASSERT_EQ(g.system.u_names, ref["u"].get<std::vector<std::string>>());
  ASSERT_EQ(g.system.r_names, ref["r"].get<std::vector<std::string>>());
  std::vector<double> p = parameters(g, ref, listing_values);
  double worst = 0;
  for (const auto& s : ref["states"]) {
    std::vector<double> q = s["q"], u = s["u"], r = s["r"], zero(u.size(), 0.0);
    auto e = testing::evaluate(g.system, g.equations, 0.2, q, u, zero, r, p);
    std::vector<double> M = s["M"], F = s["F"], qdot = s["qdot"];
    ASSERT_EQ(e.M.size(), M.size());
    for (size_t i = 0; i < M.size(); ++i) worst = std::max(worst, rel(e.M[i], M[i]));
    for (size_t i = 0; i < F.size(); ++i) worst = std::max(worst, rel(e.F[i], F[i]));
    for (size_t i = 0; i < qdot.size(); ++i) worst = std::max(worst, rel(e.G[i], qdot[i]));
  }
  EXPECT_LT(worst, 1e-12) << name;
  std::printf("%s: largest relative difference %.2e\n", name.c_str(), worst);
}

// bodies before NEWTONIAN, CONSTANTS g = 9.81, MASS A = mA = 2, INERTIA A, 0, 0, IA = 0.3,
// INERTIA B(B), P_NO_AO>, SIMPROT about -a3, trailing ';', INPUT with units and qA'
TEST(AutolevListings, DeclarationsMatchKanesMethod) {
  std::vector<std::string> w;
  imported("declarations", &w);
  EXPECT_TRUE(w.empty()) << w[0];
  compare("declarations", true);
  GeneratedModel g = imported("declarations");
  EXPECT_NEAR(g.system.q_initial[0], M_PI / 6, 1e-15);   // INPUT qA = 30 deg
  EXPECT_NEAR(g.system.q_initial[1], -M_PI / 18, 1e-15);  // qB = -10 deg
  EXPECT_DOUBLE_EQ(g.system.u_initial[0], 0.5);          // qA' = 0.5 rad/sec
}

// W_B_N> = u1*B1> + u2*B2> + u3*B3> with q' equations that each use several speeds
TEST(AutolevListings, BodyFixedRatesMatchKanesMethod) {
  std::vector<std::string> w;
  imported("body_rates", &w);
  EXPECT_TRUE(w.empty()) << w[0];
  compare("body_rates", true);
}

// gait2d's way: VARIABLES as parameters and lengths in V2PTS, q{5}'', VECTOR(), FORCE_P> +=,
// a macro file (ground_spring.a), matrices for output, SOLVE(Zero, qdd), EXIT
TEST(AutolevListings, PlanarWalkerMatchesKanesMethod) {
  std::vector<std::string> w;
  GeneratedModel g = imported("planar_walker", &w);
  // the never assigned VARIABLES are parameters, each reported
  EXPECT_EQ(w.size(), 16u);
  for (const auto& x : w) EXPECT_NE(x.find("is never assigned: imported as a parameter"), std::string::npos) << x;
  compare("planar_walker", false);
  // ENCODE Stick and qdd: outputs; the foot's height among them
  std::set<std::string> outputs;
  for (const auto& o : g.system.outputs) outputs.insert(o.name);
  for (const char* n : {"Stick_1", "Stick_2", "qdd_1", "qdd_5"}) EXPECT_TRUE(outputs.count(n)) << n;
}

}  // namespace
}  // namespace kanegen::gen
