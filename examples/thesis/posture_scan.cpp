// Touchdown-posture scan of the thesis scenario: the compliant drop jump (drop_jump.toml) from every
// posture of a hip x knee x ankle grid (the rest of the scenario kept), printing contact time, jump
// height, take-off CoM velocity, heel/MTP compression and toe slip.
//   posture_scan SCENARIO                 the 5 x 5 x 5 grid of docs/simulation.md (~70 s)
//   posture_scan SCENARIO HIP KNEE ANKLE  one posture (deg)
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "drop_jump_compliant.h"
#include "kanegen/simulate/simulation.h"

using namespace kanegen;

int main(int argc, char** argv) {
  if (argc != 2 && argc != 5) {
    std::fprintf(stderr, "usage: %s SCENARIO [HIP KNEE ANKLE]\n", argv[0]);
    return 2;
  }
  try {
    const Model m(kanegen_model_drop_jump_compliant());
    simulate::ScenarioFile file = simulate::ScenarioFile::load(argv[1]);
    file.set("events.t_end_s=0.8");
    std::vector<double> hips = {10, 20, 30, 40, 50}, knees = {10, 20, 30, 40, 50}, ankles = {-5, 5, 15, 25, 35};
    if (argc == 5) {
      hips = {std::stod(argv[2])};
      knees = {std::stod(argv[3])};
      ankles = {std::stod(argv[4])};
    }
    std::printf("hip_deg knee_deg ankle_pf_deg contact_s jump_m takeoff_vy_m_s heel_comp_m mtp_comp_m toe_slip_m\n");
    for (double h : hips)
      for (double k : knees)
        for (double a : ankles) {
          file.set_number("initial.joint_angles_deg.hip", h);
          file.set_number("initial.joint_angles_deg.knee", k);
          file.set_number("initial.joint_angles_deg.ankle", a);
          try {
            const simulate::Simulation sim = simulate::resolve_simulation(file, m);
            const auto r = simulate::simulate(sim, simulate::initial_state(sim));
            const auto& comp = r.metric("max_compression_m")->values;
            const auto& slip = r.metric("max_horizontal_slip_m")->values;
            if (r.taken_off)
              std::printf("%7.0f %8.0f %12.0f %9.3f %7.3f %14.2f %11.4f %10.4f %10.3f\n", h, k, a, r.contact_time_s,
                          r.jump_height_m, r.takeoff_com_vy, comp[2], comp[1], slip[0]);
            else
              std::printf("%7.0f %8.0f %12.0f no take-off by %.1f s\n", h, k, a, sim.events.t_end);
          } catch (const std::exception& e) {
            std::printf("%7.0f %8.0f %12.0f refused: %s\n", h, k, a, e.what());
          }
          std::fflush(stdout);
        }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "posture_scan: %s\n", e.what());
    return 1;
  }
}
