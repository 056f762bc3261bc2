// kanegen eval: the JSON contract other tools rely on (names, 17 significant digits, defaults).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "reference/double_pendulum.h"

namespace {

// run a command, return its stdout (and its exit status in *status)
std::string run(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  *status = pclose(p);
  return out;
}

std::string state_file(const std::string& json) {
  std::string path = "/tmp/kanegen_eval_state_" + std::to_string(getpid()) + ".json";
  std::ofstream(path) << json;
  return path;
}

TEST(Eval, DoublePendulumJsonContract) {
  std::string state = state_file(R"({"t": 0.0, "q": {"q1": 0.3, "q2": -0.7}, "u": {"u1": 1.1, "u2": -0.4},
                                     "parameters": {"m2": 0.5}})");
  int status = 0;
  std::string out = run(std::string(KANEGEN_EXE) + " eval " + KANEGEN_SOURCE_DIR +
                            "/models/double_pendulum/double_pendulum.toml --state " + state,
                        &status);
  ASSERT_EQ(status, 0) << out;
  nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["q_names"], nlohmann::json({"q1", "q2"}));
  EXPECT_EQ(j["u_names"], nlohmann::json({"u1", "u2"}));
  for (const char* key : {"mass_matrix", "forcing", "qdot", "udot", "outputs"}) EXPECT_TRUE(j.contains(key)) << key;
  // m2 from the state, the other parameters the model's defaults (m1 1, l1 1, l2 0.7, g 9.81)
  kanegen::reference::DoublePendulumParameters p;
  p.m2 = 0.5;
  Eigen::Matrix2d M;
  Eigen::Vector2d F;
  kanegen::reference::double_pendulum_mass_matrix_forcing(p, {0.3, -0.7}, {1.1, -0.4}, M, F);
  for (int r = 0; r < 2; ++r) {
    EXPECT_NEAR(j["forcing"][r].get<double>(), F[r], 1e-13 * std::fabs(F[r]));
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(j["mass_matrix"][r][c].get<double>(), M(r, c), 1e-14);
  }
  Eigen::Vector2d udot = M.ldlt().solve(F);
  EXPECT_NEAR(j["udot"][0].get<double>(), udot[0], 1e-12 * std::fabs(udot[0]));
  EXPECT_NEAR(j["qdot"][1].get<double>(), -0.4, 1e-16);
  // numbers printed with 17 significant digits: q1' = u1 = 1.1 reads 1.1000000000000001
  EXPECT_NE(out.find("\"qdot\": [1.1000000000000001, -0.40000000000000002]"), std::string::npos) << out;
  std::remove(state.c_str());
}

TEST(Eval, UnknownNameInStateIsAnError) {
  std::string state = state_file(R"({"q": {"q9": 1.0}})");
  int status = 0;
  std::string out = run(std::string(KANEGEN_EXE) + " eval " + KANEGEN_SOURCE_DIR +
                            "/models/double_pendulum/double_pendulum.toml --state " + state + " 2>&1",
                        &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("the model has no coordinate 'q9'"), std::string::npos) << out;
  std::remove(state.c_str());
}

}  // namespace
