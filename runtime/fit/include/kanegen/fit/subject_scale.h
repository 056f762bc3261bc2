// kanegen fit: a subject-specific drop-jump scenario from a recording (`kanegen scale`,
// docs/subject-scaling.md). Segment lengths are measured in a standing frame (the static trial, or
// the first frames of the trial before touchdown); the thesis subject's masses are scaled by the
// mass ratio (each segment's share and the rigid/wobbling split kept), inertias by mass ratio x
// length ratio^2 (uniform-density similarity), mass-centre and sensor distances by their segment's
// length ratio, the torque generators' T0, Tmax and SEC stiffness by (mass ratio)^e (e = 2/3 by
// default); the touchdown state (joint angles, trunk orientation, their rates, the CoM velocity)
// is read from the recording at its touchdown event. The result is written as a scenario overlay
// (overlay.h) over the base scenario.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kanegen/data/recording.h"
#include "kanegen/simulate/scenario_file.h"

namespace kanegen::fit {

// bad input of the scaling (missing channels, no touchdown, non-positive mass, a length that is
// not finite): the message names the recording, channel or parameter
class ScaleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// a subject's lengths (m) in a standing frame: 3-D distances between joint centres / markers,
// each the mean over the standing frames and over the left and right side
struct SubjectLengths {
  double heel_toe_m = 0;      // heel (calcaneus) marker to toe marker
  double ankle_height_m = 0;  // ankle joint centre above the sole (the floor under the foot); NaN when
                              // there is no floor to measure from (no plate, no sole height given)
  double shank_m = 0;         // knee - ankle joint centres
  double thigh_m = 0;         // hip - knee joint centres
  double hip_neck_m = 0;      // hip-centre midpoint - neck centre (the model's li + lj)
  double hip_shoulder_m = 0;  // hip-centre midpoint - shoulder marker midpoint (reported; shdist scales with the trunk)
  double upper_arm_m = 0;     // shoulder - elbow joint centres
  double forearm_m = 0;       // elbow - wrist joint centres (reported; the model's lr runs to the fingertips)
  std::string standing;       // which frames were measured, e.g. "s4_static1 samples [0, 517)"
  std::string sole;           // how the sole height was found
};

struct ScaleOptions {
  double mass_kg = 0;                   // the subject's body mass (> 0): the model's total mass
                                        // (write_subject_scenario: 0 takes the recording's subject mass)
  double strength_exponent = 2.0 / 3.0; // T0, Tmax, SEC stiffness x (mass ratio)^this
  std::size_t standing_samples = 20;    // without a static trial: samples [0, this) (before touchdown)
  std::optional<double> sole_height_m;  // the floor's vertical coordinate in the standing frame; else
                                        // the plates' CoP height under load, else none (ankle height NaN)
  std::size_t rate_fit_samples = 6;     // rates: least-squares quadratic over this many samples
                                        // before the touchdown sample, evaluated at touchdown
};

// the lengths of a standing recording; `static_trial`: the whole recording is standing (all its
// samples are used), else samples [0, standing_samples), which must end before touchdown. Joint
// centres are the tracks of data::opencap_joint_centres ("<joint>_jc_r/_l", "neck_jc"); made here
// (Davis hip with the leg length of the same samples) when the recording has the markers only.
SubjectLengths measure_standing(const data::Recording& r, bool static_trial, const ScaleOptions& options);

// the touchdown state of a drop jump (model conventions, models/drop_jump/data/joints.toml)
struct TouchdownState {
  double t_s = 0;                                // the recording's touchdown event
  std::map<std::string, double> angles_deg;      // hip, knee, ankle, mtp, shoulder, elbow (anatomical)
  std::map<std::string, double> rates_deg_s;     // the same joints' rates
  double trunk_rad = 0, trunk_rate_rad_s = 0;    // the model's q3, u3 (hip -> neck from the horizontal)
  double com_vx_m_s = 0, com_vy_m_s = 0;         // whole-body CoM velocity (anterior, up)
  std::string com_source;                        // how the CoM was found
};

// the base scenario's model parameters (the model file's [[parameter]] defaults, then the
// scenario's [model] values laid over them)
std::map<std::string, double> scenario_model_parameters(const simulate::ScenarioFile& base);

// one segment of the table of a scaled subject
struct SegmentRow {
  std::string name;
  double base_length_m = 0, length_m = 0;  // the thesis subject's and this subject's
  double base_mass_kg = 0, mass_kg = 0;    // rigid + wobbling
};

struct SubjectScale {
  double mass_ratio = 1;                                   // mass_kg / the base model's total mass
  double strength_factor = 1;                              // mass_ratio^strength_exponent
  std::map<std::string, double> length_ratios;             // foot, ankle_height, shank, thigh, trunk, arm
  std::vector<std::pair<std::string, double>> model;       // model parameter -> value
  std::vector<std::pair<std::string, double>> actuators;   // "actuator.<name>.t0" etc. -> value
  std::vector<SegmentRow> segments;                        // forefoot ... forearm + hand
};

// the scaled parameters (pure: no recording). base_parameters: scenario_model_parameters(base).
// Throws ScaleError for a non-positive mass or a length that is not finite and positive.
SubjectScale scale_subject(const simulate::ScenarioFile& base, const std::map<std::string, double>& base_parameters,
                           const SubjectLengths& lengths, const ScaleOptions& options);

// the touchdown state of recording r at its "touchdown" event: angles at the touchdown sample
// (the first sample of contact), rates from the quadratic fit before it, the CoM of the scaled
// segment model (its masses and mass-centre distances placed on the joint centres). `scaled`: the
// subject's model parameters (base parameters with SubjectScale::model laid over them).
TouchdownState touchdown_state(const data::Recording& r, const std::map<std::string, double>& scaled,
                               const ScaleOptions& options);

// the overlay text: `include` (relative to where it is written), [model] parameters, actuator
// strengths and the [initial] values of the touchdown state, with a comment giving the rules and
// the segment table
std::string subject_scenario(const simulate::ScenarioFile& base, const std::string& include, const SubjectScale& scale,
                             const TouchdownState& touchdown, const SubjectLengths& lengths, const std::string& comment);

// the bodies' masses of an OpenSim model file (<Body name="..."> ... <mass>m</mass>), by body name,
// read by simple string search (no XML library); throws ScaleError when the file cannot be read
std::map<std::string, double> osim_body_masses(const std::string& path);

// the whole command: base scenario file, the trial's recording directory, optionally a static
// trial's, the options; writes `out` atomically and returns what was computed
struct ScaleRun {
  SubjectLengths lengths;
  SubjectScale scale;
  TouchdownState touchdown;
  std::string text;
};
ScaleRun write_subject_scenario(const std::string& base_path, const std::string& recording_dir,
                                const std::optional<std::string>& static_dir, const ScaleOptions& options,
                                const std::string& out);

}  // namespace kanegen::fit
