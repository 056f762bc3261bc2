#include "kanegen/report/channels.h"

#include <cmath>

namespace kanegen::report {
namespace {

bool starts(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

}  // namespace

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

Group group_of(const std::string& name) {
  if (starts(name, "grf_")) return Group::grf;
  if (name.find("orientation") != std::string::npos || starts(name, "trunk_")) return Group::trunk;
  if (starts(name, "com_")) return Group::com;
  if (ends_with(name, "_rad")) return Group::joint_angles;
  if (starts(name, "torque_")) return Group::torques;
  if (starts(name, "def_") || starts(name, "wob_") || starts(name, "compression_")) return Group::deformations;
  if (starts(name, "acc_")) return Group::accelerations;
  if (ends_with(name, "_J")) return Group::energy;
  return Group::other;
}

const char* group_title(Group g) {
  switch (g) {
    case Group::grf: return "Ground reaction forces";
    case Group::joint_angles: return "Joint angles";
    case Group::trunk: return "Trunk orientation";
    case Group::com: return "Centre of mass";
    case Group::torques: return "Joint torques";
    case Group::deformations: return "Deformations of springs and wobbling masses";
    case Group::accelerations: return "Accelerations at the accelerometer sites";
    case Group::energy: return "Energy";
    case Group::other: break;
  }
  return "Other channels";
}

Shown shown(const std::string& name) {
  if (ends_with(name, "_rad")) return {180.0 / M_PI, "deg"};
  if (group_of(name) == Group::deformations && ends_with(name, "_m")) return {1000.0, "mm"};
  static const std::pair<const char*, const char*> suffixes[] = {
      {"_m_s2", "m/s²"}, {"_m_s", "m/s"}, {"_Nm", "N m"}, {"_N", "N"}, {"_m", "m"}, {"_J", "J"}, {"_s", "s"}};
  for (const auto& [suffix, unit] : suffixes)
    if (ends_with(name, suffix)) return {1, unit};
  return {1, ""};
}

std::vector<double> scaled(const std::vector<double>& values, const Shown& s) {
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = s.scale * values[i];
  return out;
}

}  // namespace kanegen::report
