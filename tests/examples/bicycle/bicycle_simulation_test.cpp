// The Whipple bicycle (examples/bicycle/whipple.toml) generated, compiled and simulated: energy is
// conserved (rolling without slip does no work), and a roll-rate disturbance dies out between the
// weave and capsize speeds (at 5 m/s) and grows below the weave speed (at 3 m/s), as the
// linearised equations' eigenvalues say.
#include <cmath>

#include <gtest/gtest.h>

#include "jit.h"
#include "kanegen/dynamics.h"
#include "kanegen/gen/pipeline.h"
#include "kanegen/integrate.h"

namespace kanegen {
namespace {

struct Bicycle {
  gen::GeneratedModel generated = gen::generate_model(KANEGEN_BICYCLE_MODEL);
  std::shared_ptr<ModelLibrary> library = cli::compile_and_load(generated.code.source, generated.system.name);
  Model model{library->abi()};
};

int index_of(const std::vector<std::string>& names, const std::string& n) {
  return static_cast<int>(std::find(names.begin(), names.end(), n) - names.begin());
}

struct Disturbed {
  double energy_drift = 0, roll_early = 0, roll_late = 0;
};

// from upright at speed v with a roll rate: the largest |roll| in the first and in the last second
// of t_end
Disturbed disturbed(const Bicycle& b, double v, double roll_rate, double t_end) {
  const Model& m = b.model;
  Data d(m);
  auto p = m.default_parameters();
  std::vector<double> q = m.initial_q(), u(m.nu(), 0.0);
  u[index_of(m.u_names(), "u_thetaR")] = -v / p[m.parameter_index("rR")];
  u[index_of(m.u_names(), "u_phi")] = roll_rate;
  const int phi = index_of(m.q_names(), "phi"), energy = m.output_index("energy");
  IntegratorOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-10;
  Disturbed r;
  double e0 = 0;
  integrate(m, q, u, p, 0, t_end, 0.01, o, [&](double t, const double* qq, const double* uu) {
    EXPECT_TRUE(compute_outputs(m, d, t, qq, uu, nullptr, p.data()));
    if (t == 0) e0 = d.y[energy];
    r.energy_drift = std::max(r.energy_drift, std::fabs(d.y[energy] - e0) / std::fabs(e0));
    if (t <= 1) r.roll_early = std::max(r.roll_early, std::fabs(qq[phi]));
    if (t >= t_end - 1) r.roll_late = std::max(r.roll_late, std::fabs(qq[phi]));
    return true;
  });
  return r;
}

TEST(BicycleSimulation, SelfStableAtFiveMetresPerSecondNotAtThree) {
  Bicycle b;
  ASSERT_EQ(b.model.nu(), 3);
  // 6 s at 5 m/s after 0.5 rad/s; 3 s at 3 m/s after 0.05 rad/s (it falls over later)
  Disturbed stable = disturbed(b, 5, 0.5, 6), weave = disturbed(b, 3, 0.05, 3);
  std::printf("5 m/s: |roll| %.4f in the first second, %.4f in the sixth; 3 m/s: %.4f in the first, %.4f in the "
              "third; energy drift %.1e, %.1e\n",
              stable.roll_early, stable.roll_late, weave.roll_early, weave.roll_late, stable.energy_drift,
              weave.energy_drift);
  EXPECT_LT(stable.energy_drift, 1e-7);
  EXPECT_LT(weave.energy_drift, 1e-7);
  EXPECT_LT(stable.roll_late, 0.3 * stable.roll_early);  // the slowest mode, -0.32 /s: exp(-0.32 * 4.5) = 0.24
  EXPECT_GT(weave.roll_late, 5 * weave.roll_early);      // the weave grows at 1.71 /s: exp(1.71 * 2) = 30
}

}  // namespace
}  // namespace kanegen
