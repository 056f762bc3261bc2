// the double pendulum's mass matrix, forcing and accelerations at one state, as JSON
#include <cstdio>

#include "double_pendulum.h"
#include "kanegen/dynamics.h"
#include "kanegen/model.h"

int main() {
  const kanegen::Model model(kanegen_model_double_pendulum());
  kanegen::Data data(model);
  const double q[] = {0.3, -0.5}, u[] = {0.2, 0.1};
  const std::vector<double> p = model.default_parameters();
  if (!kanegen::forward_dynamics(model, data, 0.0, q, u, nullptr, p.data())) return 1;
  const int n = model.nu();
  std::printf("{\"mass_matrix\": [");
  for (int i = 0; i < n * n; ++i) std::printf("%s%.17g", i ? ", " : "", data.M.data()[i]);
  std::printf("], \"forcing\": [");
  for (int i = 0; i < n; ++i) std::printf("%s%.17g", i ? ", " : "", data.F[i]);
  std::printf("], \"udot\": [");
  for (int i = 0; i < n; ++i) std::printf("%s%.17g", i ? ", " : "", data.udot[i]);
  std::printf("]}\n");
}
