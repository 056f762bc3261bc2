// kanegen fit: the presets, written as score definitions in a match file's form (docs/score.md).
//
// mcerlain_naylor2017: thesis §7.5.3 eqs 7.1-7.5 and the penalties of §7.5.4.
// mcerlain_naylor2017_com: the same with the jump-height component replaced by the RMS of the
// horizontal and vertical whole-body centre-of-mass position RMS differences (§7.7.1).
#include <map>
#include <stdexcept>

#include "kanegen/fit/score_file.h"

namespace kanegen::fit {
namespace {

// eq 7.5 over the five components; the fifth is jump height or the centre of mass
std::string root(const char* fifth) {
  return std::string(R"(format = "kanegen.match/1"

[score]
total = "score"

# eq 7.5: the RMS of the five components
[[score.component]]
name = "score"
kind = "rms_of"
of = ["orientation", "joint_angles", "grf", "contact_time", ")") + fifth + R"("]
)";
}

// S_ori, S_ang (eq 7.1), S_grf (eqs 7.2-7.4), S_tgc
const char* const kCommon = R"(
# S_ori: trunk orientation RMS difference, 1 deg = 1 %
[[score.component]]
name = "orientation"
kind = "rms"
channel = "trunk_orientation_rad"
scale = 57.29577951308232

# S_ang, eq 7.1: the RMS of the six joint-angle RMS differences, 1 deg = 1 %
[[score.component]]
name = "joint_angles"
kind = "rms_of"
of = ["mtp", "ankle", "knee", "hip", "shoulder", "elbow"]

[[score.component]]
name = "mtp"
kind = "rms"
channel = "mtp_angle_rad"
scale = 57.29577951308232

[[score.component]]
name = "ankle"
kind = "rms"
channel = "ankle_plantar_flexion_rad"
scale = 57.29577951308232

[[score.component]]
name = "knee"
kind = "rms"
channel = "knee_flexion_rad"
scale = 57.29577951308232

[[score.component]]
name = "hip"
kind = "rms"
channel = "hip_flexion_rad"
scale = 57.29577951308232

[[score.component]]
name = "shoulder"
kind = "rms"
channel = "shoulder_flexion_rad"
scale = 57.29577951308232

[[score.component]]
name = "elbow"
kind = "rms"
channel = "elbow_flexion_rad"
scale = 57.29577951308232

# S_grf, eq 7.4: the RMS of the horizontal and vertical GRF scores
[[score.component]]
name = "grf"
kind = "rms_of"
of = ["grf_horizontal", "grf_vertical"]

# S_grf,y: horizontal GRF RMS difference as % of the recorded peak vertical GRF
[[score.component]]
name = "grf_horizontal"
kind = "rms"
channel = "grf_horizontal_N"
scale = 100
scale_by_peak_of = "grf_vertical_N"

# S_grf,z, eq 7.3: the RMS of the peak score and the vertical GRF RMS difference
[[score.component]]
name = "grf_vertical"
kind = "rms_of"
of = ["grf_vertical_peak", "grf_vertical_rms"]

# S_grf,z,peak, eq 7.2: the RMS of the peak timing and peak force differences
[[score.component]]
name = "grf_vertical_peak"
kind = "rms_of"
of = ["grf_peak_time", "grf_peak_force"]

# S_tpeak: 10 ms = 1 %
[[score.component]]
name = "grf_peak_time"
kind = "peak_time"
channel = "grf_vertical_N"
scale = 100

# S_Fpeak: peak vertical GRF difference as % of the recorded peak
[[score.component]]
name = "grf_peak_force"
kind = "peak_value"
channel = "grf_vertical_N"
scale = 100
scale_by_peak_of = "grf_vertical_N"

# S_grf,z,RMS: vertical GRF RMS difference as % of the recorded peak
[[score.component]]
name = "grf_vertical_rms"
kind = "rms"
channel = "grf_vertical_N"
scale = 100
scale_by_peak_of = "grf_vertical_N"

# S_tgc: ground contact duration, 10 ms = 1 %
[[score.component]]
name = "contact_time"
kind = "scalar"
scalar = "contact_time_s"
scale = 100
)";

// S_jh: jump height, 1 cm = 1 %
const char* const kJumpHeight = R"(
[[score.component]]
name = "jump_height"
kind = "scalar"
scalar = "jump_height_m"
scale = 100
)";

// §7.7.1: the RMS of the horizontal and vertical CoM position RMS differences, 1 cm = 1 %
const char* const kCentreOfMass = R"(
[[score.component]]
name = "centre_of_mass"
kind = "rms_of"
of = ["com_horizontal", "com_vertical"]

[[score.component]]
name = "com_horizontal"
kind = "rms"
channel = "com_horizontal_m"
scale = 100

[[score.component]]
name = "com_vertical"
kind = "rms"
channel = "com_vertical_m"
scale = 100
)";

// one range-of-motion penalty: 1.0 per degree outside Table 7.5, the Table's angle being
// scale * (anatomical angle, rad) + offset
std::string range_of_motion(const char* joint, const char* channel, const char* scale, const char* offset,
                            const char* lo, const char* hi) {
  return std::string("\n[[score.penalty]]\nname = \"range_of_motion.") + joint + "\"\nkind = \"outside_range\"\n" +
         "channel = \"" + channel + "\"\nscale = " + scale + "\noffset = " + offset + "\nrange = [" + lo + ", " +
         hi + "]\nweight = 1.0\n";
}

// one displacement penalty: 0.1 per mm beyond limit_mm of a simulated maximum in m
std::string per_mm_over(const char* name, const char* scalar, const char* limit_mm) {
  return std::string("\n[[score.penalty]]\nname = \"") + name + "\"\nkind = \"over_limit\"\nscalar = \"" + scalar +
         "\"\nscale = 1000\nlimit = " + limit_mm + "\nweight = 0.1\n";
}

// §7.5.4
std::string penalties() {
  const char* deg = "57.29577951308232";
  const char* minus_deg = "-57.29577951308232";
  std::string s = R"(
# premature take-off: 1.0 per ms of flight before 0.2 s
[[score.penalty]]
name = "premature_take_off"
kind = "per_unit"
scalar = "flight_time_before_min_s"
scale = 1000
weight = 1.0

# range of motion (Table 7.5, deg): the Table's angles from the anatomical ones (rad) as in
# models/drop_jump/data/joints.toml: MTP 180 + q22 = mtp + 180 - thetarfoot (0.888189 rad),
# ankle 90 + plantar flexion, knee, hip and elbow 180 - flexion, shoulder flexion
)";
  s += range_of_motion("mtp", "mtp_angle_rad", deg, "129.11051889005492", "80", "170");
  s += range_of_motion("ankle", "ankle_plantar_flexion_rad", deg, "90", "70", "170");
  s += range_of_motion("knee", "knee_flexion_rad", minus_deg, "180", "45", "180");
  s += range_of_motion("hip", "hip_flexion_rad", minus_deg, "180", "45", "200");
  s += range_of_motion("shoulder", "shoulder_flexion_rad", deg, "0", "-60", "150");
  s += range_of_motion("elbow", "elbow_flexion_rad", minus_deg, "180", "20", "180");
  s += "\n# horizontal foot-ground displacement: 0.1 per mm over 26.5 mm\n";
  for (const char* p : {"toe", "mtp", "heel"})
    s += per_mm_over((std::string("slip.") + p).c_str(), (std::string("max_horizontal_slip_m.") + p).c_str(), "26.5");
  s += "\n# vertical foot-ground compression: 0.1 per mm over 11.5 mm (toe, MTP), 24.2 mm (heel)\n";
  s += per_mm_over("compression.toe", "max_compression_m.toe", "11.5");
  s += per_mm_over("compression.mtp", "max_compression_m.mtp", "11.5");
  s += per_mm_over("compression.heel", "max_compression_m.heel", "24.2");
  s += "\n# wobbling-mass displacement: 0.1 per mm over 38 / 49 / 44 mm (shank / thigh / trunk)\n";
  s += per_mm_over("wobbling_mass.shank", "max_deformation_m.shank_wobble", "38");
  s += per_mm_over("wobbling_mass.thigh", "max_deformation_m.thigh_wobble", "49");
  s += per_mm_over("wobbling_mass.trunk", "max_deformation_m.trunk_wobble", "44");
  s += "\n# compliant-joint deformation: 0.1 per mm over 20.4 / 7.5 / 7.5 / 31.2 / 10.6 mm\n";
  s += per_mm_over("joint_deformation.ankle", "max_deformation_m.ankle", "20.4");
  s += per_mm_over("joint_deformation.knee", "max_deformation_m.knee", "7.5");
  s += per_mm_over("joint_deformation.hip", "max_deformation_m.hip", "7.5");
  s += per_mm_over("joint_deformation.mid_trunk", "max_deformation_m.mid_trunk", "31.2");
  s += per_mm_over("joint_deformation.shoulder", "max_deformation_m.shoulder", "10.6");
  return s;
}

const std::map<std::string, std::string>& texts() {
  static const std::map<std::string, std::string> t = {
      {"mcerlain_naylor2017", root("jump_height") + kCommon + kJumpHeight + penalties()},
      {"mcerlain_naylor2017_com", root("centre_of_mass") + kCommon + kCentreOfMass + penalties()},
  };
  return t;
}

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& [name, text] : texts()) names.push_back(name);
  return names;
}

const std::string& preset_text(const std::string& name) {
  auto it = texts().find(name);
  if (it == texts().end()) throw std::invalid_argument("no score preset '" + name + "'");
  return it->second;
}

ScoreDefinition preset(const std::string& name) {
  const simulate::ScenarioFile f = simulate::ScenarioFile::parse(preset_text(name), "preset " + name, "kanegen.match/1");
  ScoreDefinition d = read_score(*f.root().get("score"));
  d.preset = name;
  return d;
}

}  // namespace kanegen::fit
