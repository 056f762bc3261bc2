// Test support: the text of a planar two-link chain (no gravity): A turns by q1 about N's origin
// (mass 1, mass centre 0.5 along A's x, Izz 0.1), B by q2 relative to A on the pin joint j2 at
// (1, 0, 0) in A (mass 1.3, mass centre 0.4 along B's x, Izz 0.08); parameters k, c, k3 (40, 0.7,
// 25) for the loads a test appends.
#pragma once

#include <string>

namespace kanegen::gen::testing {

// two links, the second on a pin joint j2 relative to the first; `loads` is appended
inline std::string two_links(const std::string& loads) {
  return R"([[parameter]]
name = "k"
value = 40.0
[[parameter]]
name = "c"
value = 0.7
[[parameter]]
name = "k3"
value = 25.0
[[coordinate]]
name = "q1"
[[coordinate]]
name = "q2"
[[body]]
name = "A"
mass = "1"
mass_centre = ["0.5", "0", "0"]
inertia = { zz = "0.1" }
[[body]]
name = "B"
mass = "1.3"
mass_centre = ["0.4", "0", "0"]
inertia = { zz = "0.08" }
[[joint]]
name = "j1"
type = "pin"
parent = "N"
child = "A"
coordinate = "q1"
[[joint]]
name = "j2"
type = "pin"
parent = "A"
child = "B"
location = ["1", "0", "0"]
coordinate = "q2"
)" + loads;
}

}  // namespace kanegen::gen::testing
