// scenarios resolved against the thesis model: bad scenarios are refused with file:line:col and
// what is wrong (an unknown point or output, an input driven twice, a generator table missing a
// value, an angle outside a joint's range, a misspelt key), and --set values reach the simulation
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "thesis_scenario.h"

namespace kanegen::simulate {
namespace {

namespace fs = std::filesystem;

// the message of resolving the thesis scenario with `extra` laid over it, and the overlay's path
std::pair<std::string, std::string> error_with(const std::string& extra, const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("kanegen_resolve_" + name + ".toml");
  std::ofstream(p) << "format = \"kanegen.scenario/1\"\ninclude = [\"" << testing::kThesis << "/drop_jump.toml\"]\n"
                   << extra;
  const Model m(kanegen_model_drop_jump_compliant());
  std::string msg = "(no error)";
  try {
    const ScenarioFile f = ScenarioFile::load(p.string());
    resolve_simulation(f, m);
  } catch (const ScenarioError& e) {
    msg = e.what();
  }
  fs::remove(p);
  return {msg, p.string()};
}

void expect_error(const std::string& extra, const std::string& name, int line, const std::string& what) {
  const auto [msg, path] = error_with(extra, name);
  EXPECT_EQ(msg.rfind(path + ":" + std::to_string(line) + ":", 0), 0u) << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << msg;
}

TEST(ResolveScenario, UnknownOutputOfAContactElement) {
  expect_error("[[contact]]\nname = \"heel\"\nposition = [\"pop99_x\", \"pop5_y\"]\n", "output", 5,
               "model 'drop_jump_compliant' has no output 'pop99_x'");
}

TEST(ResolveScenario, InputDrivenTwice) {
  expect_error("[[contact]]\nname = \"heel2\"\nposition = [\"pop5_x\", \"pop5_y\"]\nvelocity = [\"vop5_x\", \"vop5_y\"]\n"
               "force = [\"ry5\", \"rz5\"]\nvertical = \"heel\"\n",
               "twice", 7, "input 'ry5' is driven twice (by contact 'heel' and by contact 'heel2')");
}

TEST(ResolveScenario, GeneratorMissingAValue) {
  expect_error("[[actuator]]\nname = \"elbow_extension\"\nreplace = true\nkind = \"monoarticular_king2006\"\n"
               "angle = { joint = \"elbow\", offset = 0.0, gain = 1.0 }\n",
               "missing", 3, "actuator 'elbow_extension': missing 't0'");
}

TEST(ResolveScenario, AngleOutsideTheJointsRange) {
  expect_error("[initial.joint_angles_deg]\nknee = 170\n", "range", 4,
               "initial.joint_angles_deg.knee = 170 deg is outside the range of motion of joint 'knee', [0, 135] deg");
}

TEST(ResolveScenario, MisspeltKey) {
  expect_error("[ground]\nclamp_smothing_N = 2\n", "typo", 4, "ground: unknown key 'clamp_smothing_N'");
  expect_error("[[metric]]\nname = \"x\"\nkind = \"peak\"\noutput = \"GRFz\"\ntime = \"t\"\n", "typo2", 7,
               "metric 'x': unknown key 'time'");
}

TEST(ResolveScenario, JacobianChoice) {
  expect_error("[integrator]\njacobian = \"exact\"\n", "jac", 4,
               "jacobian: \"automatic\", \"analytic\" or \"difference_quotient\"");
  EXPECT_EQ(error_with("[integrator]\njacobian = \"analytic\"\n", "jac2").first, "(no error)");
}

TEST(ResolveScenario, ColumnsAndMetricsNamedOnce) {
  expect_error("[output]\ncolumns = [{ name = \"x\", output = \"GRFy\", input = \"ry1\" }]\n", "twosources", 4,
               "column 'x': give one of output, input, contact or joint");
  expect_error("[[metric]]\nname = \"steps\"\nkind = \"compression\"\n", "fixed", 3,
               "metric name 'steps' is a key summary.json always has");
  expect_error("[[contact]]\nname = \"toe\"\n[[contact]]\nname = \"toe\"\n", "dup", 5, "'toe' appears twice in this file");
}

TEST(ResolveScenario, UnknownNames) {
  expect_error("[activation.knee_extensor]\nconstant = 1\n", "act", 3,
               "activation 'knee_extensor': no [[actuator]] of that name");
  expect_error("[model]\nks99 = 1\n", "param", 4, "model 'drop_jump_compliant' has no parameter 'ks99'");
  expect_error("[[passive]]\nname = \"p\"\nlaw = \"mtp_allen2010\"\njoint = \"toe\"\n", "joint", 6,
               "no [[joint]] named 'toe'");
}

TEST(ResolveScenario, SetReachesTheSimulation) {
  const auto s = testing::compliant({"contact_group.heel.k1=2e5", "model.ks9=1e8", "activation.hip_flexion_monoarticular.a1=0.5",
                                     "ground.clamp_smoothing_N=0", "initial.joint_angles_deg.knee=25"});
  EXPECT_EQ(s->sim.contacts[2].vertical.k1, 2e5);
  EXPECT_EQ(s->sim.contacts[0].vertical.k1, 2.9e4);  // the toe's group is another
  EXPECT_EQ(s->sim.p[s->model.parameter_index("ks9")], 1e8);
  const auto& g = s->sim.actuators.generators;
  EXPECT_EQ(s->sim.actuators.activations[g.index("hip_flexion_monoarticular")].quintic.a1, 0.5);
  EXPECT_EQ(s->sim.ground.options.clamp_smoothing_N, 0.0);
  EXPECT_NEAR(initial_state(s->sim).q[s->model.q_index("q24")], 25 * M_PI / 180, 1e-15);
}

// the output group holding the contact outputs is found (the right-hand side then evaluates 12
// outputs instead of 190), and gives the same point states as the full outputs
TEST(ResolveScenario, ContactOutputGroup) {
  const auto s = testing::compliant();
  ASSERT_GE(s->sim.ground.output_group, 0);
  EXPECT_EQ(std::string(s->model.output_group(s->sim.ground.output_group).name), "contact");
  Simulation full = s->sim;
  full.ground.output_group = -1;
  SimulationRhs a(s->sim), b(full);
  // without the group the outputs' derivatives are unknown: difference quotients then
  EXPECT_TRUE(a.has_jacobian());
  EXPECT_FALSE(b.has_jacobian());
  const ModelState st = testing::lifted(s->sim, -0.002);
  std::vector<double> y = testing::state_vector(a, s->model, st, 0.0);
  std::vector<biomech::PointState> pa(3), pb(3);
  a.points(0.0, y.data(), pa);
  b.points(0.0, y.data(), pb);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(pa[i].y, pb[i].y);
    EXPECT_EQ(pa[i].z, pb[i].z);
    EXPECT_EQ(pa[i].ydot, pb[i].ydot);
    EXPECT_EQ(pa[i].zdot, pb[i].zdot);
  }
}

}  // namespace
}  // namespace kanegen::simulate
