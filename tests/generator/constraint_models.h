// Test support: small constrained models as model-file text (a rolling disc, a four-bar linkage).
#pragma once

#include <string>

namespace kanegen::gen::testing {

// a thin uniform disc (mass m, radius r) rolling without slip on the plane z = 0 (z up): heading
// psi, lean phi about the heading, spin theta relative to the leaned frame; the contact point's
// in-plane speeds are dependent
inline const std::string kRollingDisc = R"toml(
name = "rolling_disc"
gravity = ["0", "0", "-g"]
[[parameter]]
name = "m"
value = 2.0
[[parameter]]
name = "r"
value = 0.3
[[parameter]]
name = "g"
value = 9.81
[[coordinate]]
name = "x"
[[coordinate]]
name = "y"
[[coordinate]]
name = "psi"
[[coordinate]]
name = "phi"
[[coordinate]]
name = "theta"
[[frame]]
name = "heading"
parent = "N"
rotations = [["z", "psi"]]
[[frame]]
name = "lean"
parent = "heading"
rotations = [["x", "phi"]]
[[point]]
name = "P"
frame = "N"
position = ["x", "y", "0"]
[[point]]
name = "C"
from = "P"
frame = "lean"
position = ["0", "0", "r"]
[[body]]
name = "disc"
parent = "lean"
rotations = [["y", "theta"]]
mass = "m"
mass_centre_point = "C"
inertia = { xx = "m*r^2/4", yy = "m*r^2/2", zz = "m*r^2/4" }
[[constraint]]
name = "contact"
type = "rolling"
body = "disc"
centre = "C"
axis = "y"
radius = "r"
normal = "z"
speeds = ["u_x", "u_y"]
)toml";

// a crank-rocker four-bar linkage in the vertical plane: crank (q1, from the ground pivot O),
// coupler (q2, relative to the crank) and rocker (q3, from the ground pivot Q at (d, 0)); the loop
// closes where the coupler's end meets the rocker's, two configuration constraints with q2 and q3
// dependent. Uniform rods; the initial q2, q3 are guesses the generator corrects.
inline const std::string kFourBar = R"toml(
name = "four_bar"
gravity = ["0", "-g", "0"]
[[parameter]]
name = "g"
value = 9.81
[[parameter]]
name = "d"
value = 1.0
[[parameter]]
name = "l1"
value = 0.4
[[parameter]]
name = "l2"
value = 1.0
[[parameter]]
name = "l3"
value = 0.8
[[parameter]]
name = "m1"
value = 1.0
[[parameter]]
name = "m2"
value = 2.0
[[parameter]]
name = "m3"
value = 1.5
[[coordinate]]
name = "q1"
initial = 0.5
initial_speed = 3.0
[[coordinate]]
name = "q2"
initial = 0.9
[[coordinate]]
name = "q3"
initial = 1.9
[[body]]
name = "crank"
mass = "m1"
mass_centre = ["l1/2", "0", "0"]
inertia = { zz = "m1*l1^2/12" }
[[body]]
name = "coupler"
mass = "m2"
mass_centre = ["l2/2", "0", "0"]
inertia = { zz = "m2*l2^2/12" }
[[body]]
name = "rocker"
mass = "m3"
mass_centre = ["l3/2", "0", "0"]
inertia = { zz = "m3*l3^2/12" }
[[joint]]
name = "O"
type = "pin"
parent = "N"
child = "crank"
axis = "z"
coordinate = "q1"
[[joint]]
name = "A"
type = "pin"
parent = "crank"
child = "coupler"
location = ["l1", "0", "0"]
axis = "z"
coordinate = "q2"
[[joint]]
name = "Q"
type = "pin"
parent = "N"
child = "rocker"
location = ["d", "0", "0"]
axis = "z"
coordinate = "q3"
[[constraint]]
name = "closure_x"
type = "configuration"
expr = "l1*cos(q1) + l2*cos(q1 + q2) - d - l3*cos(q3)"
coordinate = "q2"
[[constraint]]
name = "closure_y"
type = "configuration"
expr = "l1*sin(q1) + l2*sin(q1 + q2) - l3*sin(q3)"
coordinate = "q3"
[[output]]
name = "energy"
expr = "kinetic_energy + gravity_energy"
[[output]]
name = "residual_x"
expr = "l1*cos(q1) + l2*cos(q1 + q2) - d - l3*cos(q3)"
[[output]]
name = "residual_y"
expr = "l1*sin(q1) + l2*sin(q1 + q2) - l3*sin(q3)"
)toml";

}  // namespace kanegen::gen::testing
