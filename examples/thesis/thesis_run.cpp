// The thesis drop-jump run (issue 4 item 7): the compliant model with Table 7.10 and the Appendix 5
// activations, the pin model with the same activations, and the sensitivity of contact time and jump
// height to +-5 deg in each touchdown joint angle.
//   thesis_run DATA_DIR OUTDIR    (DATA_DIR = models/drop_jump/data)
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "drop_jump_compliant.h"
#include "drop_jump_pin.h"
#include "kanegen/biomech/data.h"
#include "kanegen/simulate/drop_jump.h"

using namespace kanegen;
namespace fs = std::filesystem;

namespace {

simulate::DropJumpResult run(const Model& m, simulate::DropJumpSetup& setup, const simulate::TouchdownPosture& td,
                             const simulate::DropJumpOptions& opt) {
  return simulate::simulate_drop_jump(m, setup, simulate::touchdown_state(m, setup.p, td), opt);
}

void write(const fs::path& dir, const simulate::DropJumpResult& r) {
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << simulate::summary_json(r);
  simulate::write_csv(r, (dir / "timeseries.csv").string());
}

void print(const char* label, const simulate::DropJumpResult& r) {
  std::printf("%s: take-off %s at %.4f s, jump height %.4f m (CoM %.4f m, vy %.3f m/s; standing CoM %.4f m), "
              "peak GRFz %.0f N at %.4f s, flight before 0.2 s %.4f s (%d), %ld RHS, %ld steps, %ld events (%ld clamp events suspended), %ld solver restarts, %.3f s\n",
              label, r.taken_off ? "yes" : "NO", r.contact_time_s, r.jump_height_m, r.takeoff_com_height_m,
              r.takeoff_com_vy, r.standing_com_height_m, r.peak_grf_vertical_N, r.time_of_peak_grf_s,
              r.flight_time_before_min_s, r.flights_before_min, r.rhs_evaluations, r.steps, r.events, r.clamp_events_suspended, r.solver_restarts, r.wall_time_s);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DATA_DIR OUTDIR [--sec] [--rtol X] [--atol X]\n", argv[0]);
    return 2;
  }
  try {
    const fs::path data = argv[1], out = argv[2];
    const simulate::TouchdownPosture td = simulate::load_touchdown((data / "touchdown.toml").string());
    simulate::DropJumpOptions opt;  // direct formulation, BDF rtol 1e-6, 1 ms output, take-off after 0.2 s
    for (int i = 3; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--sec") {
        opt.sec = true;  // the theta_cc (SEC) formulation instead
      } else if ((a == "--rtol" || a == "--atol") && i + 1 < argc) {
        (a == "--rtol" ? opt.rtol : opt.atol) = std::stod(argv[++i]);  // CVODE tolerances
      } else {
        std::fprintf(stderr, "%s: unknown option '%s' (--sec, --rtol X, --atol X)\n", argv[0], a.c_str());
        return 2;
      }
    }

    Model compliant(kanegen_model_drop_jump_compliant()), pin(kanegen_model_drop_jump_pin());
    simulate::DropJumpSetup setup = simulate::load_thesis_setup(data.string(), compliant);
    const auto rc = run(compliant, setup, td, opt);
    print("compliant", rc);
    write(out / "compliant", rc);

    simulate::DropJumpSetup setup_pin = simulate::load_thesis_setup(data.string(), pin);
    const auto rp = run(pin, setup_pin, td, opt);
    print("pin", rp);
    write(out / "pin", rp);

    // sensitivity (compliant model): +-5 deg in each touchdown joint angle
    struct Angle { const char* name; double simulate::TouchdownPosture::*field; };
    const Angle angles[] = {{"hip_flexion", &simulate::TouchdownPosture::hip_flexion_deg},
                            {"knee_flexion", &simulate::TouchdownPosture::knee_flexion_deg},
                            {"ankle_plantar_flexion", &simulate::TouchdownPosture::ankle_plantar_flexion_deg},
                            {"shoulder_flexion", &simulate::TouchdownPosture::shoulder_flexion_deg},
                            {"elbow_flexion", &simulate::TouchdownPosture::elbow_flexion_deg}};
    std::string csv = "angle,delta_deg,contact_time_s,jump_height_m,d_contact_time_s,d_jump_height_m,taken_off\n";
    std::printf("\nsensitivity (compliant): base contact time %.4f s, jump height %.4f m\n", rc.contact_time_s,
                rc.jump_height_m);
    std::printf("%-22s %6s %10s %10s %10s %10s\n", "angle", "delta", "t_c (s)", "h (m)", "dt_c (s)", "dh (m)");
    for (const Angle& a : angles)
      for (double delta : {-5.0, 5.0}) {
        simulate::TouchdownPosture p = td;
        p.*a.field += delta;
        simulate::DropJumpResult r;
        try {
          r = run(compliant, setup, p, opt);
        } catch (const std::exception& e) {
          std::printf("%-22s %+6.0f failed: %s\n", a.name, delta, e.what());
          csv += std::string(a.name) + "," + std::to_string(delta) + ",,,,,0\n";
          continue;
        }
        std::printf("%-22s %+6.0f %10.4f %10.4f %+10.4f %+10.4f%s\n", a.name, delta, r.contact_time_s, r.jump_height_m,
                    r.contact_time_s - rc.contact_time_s, r.jump_height_m - rc.jump_height_m,
                    r.taken_off ? "" : " (no take-off)");
        char line[256];
        std::snprintf(line, sizeof line, "%s,%+.0f,%.6f,%.6f,%.6f,%.6f,%d\n", a.name, delta, r.contact_time_s,
                      r.jump_height_m, r.contact_time_s - rc.contact_time_s, r.jump_height_m - rc.jump_height_m,
                      r.taken_off ? 1 : 0);
        csv += line;
      }
    std::ofstream(out / "sensitivity.csv") << csv;
    return rc.taken_off && rp.taken_off ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thesis_run: %s\n", e.what());
    return 1;
  }
}
