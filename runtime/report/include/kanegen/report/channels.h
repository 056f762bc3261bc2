// kanegen report: what a column of kanegen's CSV files is, from its name: the group it is shown in
// and the unit it is shown in (angles in degrees, deformations in millimetres).
#pragma once

#include <string>
#include <vector>

namespace kanegen::report {

// the time histories' groups, in the order a report shows them
enum class Group { grf, joint_angles, trunk, com, torques, deformations, accelerations, energy, other };

// grf_* -> grf; *orientation* and trunk_* -> trunk; com_* -> com; other *_rad -> joint_angles;
// torque_* -> torques; def_*, wob_*, compression_* -> deformations; acc_* -> accelerations;
// *_J -> energy; anything else other
Group group_of(const std::string& name);
const char* group_title(Group g);

struct Shown {
  double scale = 1;  // shown value = scale * value
  std::string unit;  // of the shown value ("" when the name gives none)
};

// by the name's unit suffix: _rad -> deg, deformations' _m -> mm, _N, _Nm, _m, _m_s, _m_s2, _J, _s
Shown shown(const std::string& name);

// whether name ends with suffix
bool ends_with(const std::string& name, const std::string& suffix);

// values (n) times s.scale
std::vector<double> scaled(const std::vector<double>& values, const Shown& s);

}  // namespace kanegen::report
