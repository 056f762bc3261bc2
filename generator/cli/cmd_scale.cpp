// kanegen scale SCENARIO --recording RECDIR [--static RECDIR] --mass KG -o SUBJECT.toml: a
// subject-specific scenario overlay (docs/subject-scaling.md)
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "commands.h"
#include "kanegen/fit/subject_scale.h"

namespace kanegen::cli {

void add_scale_command(CLI::App& app) {
  struct Opts {
    std::string scenario, recording, static_trial, out;
    double mass = 0, exponent = 2.0 / 3.0, sole = 0;
    bool sole_given = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "scale", "a subject-specific scenario from a recording: lengths, masses, inertias, strength, touchdown state "
               "(docs/subject-scaling.md)");
  cmd->add_option("SCENARIO", o->scenario, "the base scenario (e.g. examples/thesis/drop_jump.toml)")->required();
  cmd->add_option("--recording", o->recording, "the trial's recording directory (touchdown state; standing frames "
                                              "without --static)")->required();
  cmd->add_option("--static", o->static_trial, "a static trial's recording directory: the standing frame");
  cmd->add_option("--mass", o->mass, "body mass (kg); default: the recording's subject mass");
  cmd->add_option("--strength-exponent", o->exponent, "T0, Tmax, SEC stiffness x (mass ratio)^this (default 2/3)");
  auto* sole = cmd->add_option("--sole-height", o->sole, "the floor's height (m) in the standing frame (default: the "
                                                        "plates' CoP height; none: ankle height not measured)");
  cmd->add_option("-o,--out", o->out, "the subject's scenario file (.toml)")->required();
  cmd->callback([o, sole]() {
    fit::ScaleOptions opt;
    opt.mass_kg = o->mass;
    opt.strength_exponent = o->exponent;
    if (sole->count()) opt.sole_height_m = o->sole;
    const std::filesystem::path parent = std::filesystem::path(o->out).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    const std::optional<std::string> st = o->static_trial.empty() ? std::nullopt : std::optional<std::string>(o->static_trial);
    const fit::ScaleRun run = fit::write_subject_scenario(o->scenario, o->recording, st, opt, o->out);
    fmt::print("{:<16} {:>11} {:>9} {:>11} {:>9}\n", "segment", "base len m", "len m", "base mass", "mass kg");
    for (const fit::SegmentRow& r : run.scale.segments)
      fmt::print("{:<16} {:>11.4f} {:>9.4f} {:>11.3f} {:>9.3f}\n", r.name, r.base_length_m, r.length_m, r.base_mass_kg, r.mass_kg);
    const auto& td = run.touchdown;
    fmt::print("mass ratio {:.4f}, strength factor {:.4f}; touchdown {} s: hip {:.1f}, knee {:.1f}, ankle {:.1f}, shoulder "
               "{:.1f}, elbow {:.1f} deg, trunk {:.1f} deg, CoM velocity ({:.3f}, {:.3f}) m/s\nwrote {}\n",
               run.scale.mass_ratio, run.scale.strength_factor, td.t_s, td.angles_deg.at("hip"), td.angles_deg.at("knee"),
               td.angles_deg.at("ankle"), td.angles_deg.at("shoulder"), td.angles_deg.at("elbow"), td.trunk_rad * 180 / M_PI,
               td.com_vx_m_s, td.com_vy_m_s, o->out);
  });
}

}  // namespace kanegen::cli
