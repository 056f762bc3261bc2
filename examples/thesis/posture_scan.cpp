// Touchdown-posture scan of the thesis run: the compliant model with Table 7.10 and the Appendix 5
// activations from every posture of a hip x knee x ankle grid (the rest of touchdown.toml kept),
// printing contact time, jump height, take-off CoM velocity, heel/MTP compression and toe slip.
//   posture_scan DATA_DIR                 the 5 x 5 x 5 grid of docs/simulation.md (~70 s)
//   posture_scan DATA_DIR HIP KNEE ANKLE  one posture (deg)
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "drop_jump_compliant.h"
#include "kanegen/simulate/drop_jump.h"

using namespace kanegen;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 2 && argc != 5) {
    std::fprintf(stderr, "usage: %s DATA_DIR [HIP KNEE ANKLE]\n", argv[0]);
    return 2;
  }
  try {
    const fs::path data = argv[1];
    const Model m(kanegen_model_drop_jump_compliant());
    const simulate::DropJumpSetup setup = simulate::load_thesis_setup(data.string(), m);
    const simulate::TouchdownPosture td = simulate::load_touchdown((data / "touchdown.toml").string());
    simulate::DropJumpOptions opt;
    opt.t_end = 0.8;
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
          simulate::TouchdownPosture p = td;
          p.hip_flexion_deg = h;
          p.knee_flexion_deg = k;
          p.ankle_plantar_flexion_deg = a;
          try {
            const auto r = simulate::simulate_drop_jump(m, setup, simulate::touchdown_state(m, setup.p, p), opt);
            if (r.taken_off)
              std::printf("%7.0f %8.0f %12.0f %9.3f %7.3f %14.2f %11.4f %10.4f %10.3f\n", h, k, a, r.contact_time_s,
                          r.jump_height_m, r.takeoff_com_vy, r.max_compression_m[2], r.max_compression_m[1],
                          r.max_horizontal_slip_m[0]);
            else
              std::printf("%7.0f %8.0f %12.0f no take-off by %.1f s\n", h, k, a, opt.t_end);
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
