// kanegen generator: ModelSpec -> System (stage 2): names resolved, expressions parsed by GiNaC,
// the kinematic tree checked; then KanesMethod (kane.h) derives the equations of motion.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "kanegen/gen/spec.h"

namespace kanegen::gen {

using Vec3 = std::array<GiNaC::ex, 3>;
using Mat3 = std::array<std::array<GiNaC::ex, 3>, 3>;

// a simple rotation about a body-fixed axis (Autolev SIMPROT)
struct SimpleRotation {
  int axis = 2;       // 0 x, 1 y, 2 z
  GiNaC::ex angle;    // of q, t, p
};

struct Frame {
  std::string name;
  int parent = -1;                       // -1: the newtonian frame itself
  std::vector<SimpleRotation> rotations; // parent -> this, applied in order
  int origin = 0;                        // index of the point it moves with
};

// point P with r_P = r_base + R_N,frame * s (s in frame components, may depend on q, t)
struct Point {
  std::string name;
  int frame = 0;
  int base = -1;  // -1: the newtonian origin
  Vec3 s;
  // kinematics as written (Autolev's V2PTS with a varying distance, say): velocity and acceleration
  // in newtonian components; the acceleration is linear in u' with the partial velocities as
  // coefficients (checked)
  bool explicit_kinematics = false;
  Vec3 velocity, acceleration;
};

struct Body {
  std::string name;
  int frame = 0;
  int mass_centre = 0;  // point index
  GiNaC::ex mass;
  Mat3 inertia;         // about the mass centre, body-frame components
  bool jointless = false;  // orientation and mass centre given directly, not by a joint
};

struct Force {  // f at `point` (components in `frame`), -f at `reaction` when >= 0
  std::string name;
  int point = 0, frame = 0, reaction = -1;
  Vec3 vector;
};

struct Torque {  // T on `frame_on` (components in `frame`), -T on `reaction` when >= 0
  std::string name;
  int frame_on = 0, frame = 0, reaction = -1;
  Vec3 vector;
};

struct Spring {  // along the line between points a and b; force on a is -(k*(L - rest) + c*L') e_ba
  std::string name;
  int a = 0, b = 0;
  GiNaC::ex stiffness, damping, rest_length;
  bool has_rest_length = false;  // without: linear component-wise, F_a = -k*(r_a - r_b) - c*(v_a - v_b)
};

// a torsional spring, as a torque (in System::torques) and its elastic energy of q and p
struct TorsionalSpring {
  std::string name;
  GiNaC::ex energy;
};

struct Output {
  std::string name;
  GiNaC::realsymbol sym;  // later outputs may refer to this one by name
  enum class Kind { expr, point_position, point_velocity, point_acceleration, angular_velocity,
                    com_position, com_velocity, com_acceleration, linear_momentum, angular_momentum,
                    kinetic_energy, gravity_energy, elastic_energy } kind = Kind::expr;
  GiNaC::ex expr;       // Kind::expr (may use other outputs and the energy names)
  int point = -1, frame_of = -1, frame = 0, component = 0;
  std::vector<int> bodies;  // what mass centres, momenta and energies sum over (indices; empty: all)
  int about = -1;           // angular momentum about this point (-1: the bodies' mass centre)
};

struct OutputGroup {  // outputs the generated code evaluates together, by index into System::outputs
  std::string name;
  std::vector<int> outputs;
};

// a constraint held by dependent speeds (constraints.h): a configuration constraint expr(q, t) = 0,
// a motion constraint expr(q, u, t) = 0 linear in u, or a disc rolling without slip on the
// newtonian plane through the origin normal to `normal_axis`
struct Constraint {
  std::string name;
  enum class Kind { configuration, motion, rolling } kind = Kind::motion;
  GiNaC::ex expr;           // configuration, motion
  int coordinate = -1;      // the dependent coordinate (configuration; rolling: the contact's height), or -1
  std::vector<int> speeds;  // the dependent speeds, one per velocity row (rolling: in-plane, then normal)
  int body = -1, centre = -1;  // rolling: the disc and its centre point
  int axis = 1;                // rolling: the disc's axis in the body's frame (0 x, 1 y, 2 z)
  GiNaC::ex radius;
  int normal_axis = 2, normal_sign = 1;  // rolling: the plane's normal away from the ground
  double stabilisation = 0;  // a configuration constraint's velocity row is f' + stabilisation f
  SourceLoc loc;
};

// the validated symbolic system
struct System {
  std::string name, description, source;
  std::vector<std::string> files;

  // every symbol is real (GiNaC's default is complex: d|x|/dx would need conjugate(x))
  GiNaC::realsymbol t{"t"};
  std::vector<GiNaC::realsymbol> q, u, udot, r, p;
  std::vector<std::string> q_names, u_names, r_names, p_names, p_units;
  std::vector<double> p_defaults, q_initial, u_initial;
  std::vector<GiNaC::ex> qdot;  // G(q, u, t, p), one per q

  Vec3 gravity;  // newtonian components
  std::vector<Frame> frames;    // 0 is the newtonian frame; parents before children
  std::vector<Point> points;    // 0 is the newtonian origin; bases before dependants
  std::vector<Body> bodies;
  std::vector<Force> forces;
  std::vector<Torque> torques;
  std::vector<Spring> springs;
  std::vector<TorsionalSpring> torsional_springs;
  std::vector<Output> outputs;
  std::vector<OutputGroup> output_groups;
  std::vector<Constraint> constraints;
  // after the constraints' reduction (constraints.h): u, u_names, udot and u_initial hold the
  // independent speeds only; the dependent ones, expressions of q and u, are these
  std::vector<GiNaC::realsymbol> u_dependent, udot_dependent;
  std::vector<std::string> u_dependent_names;
  GiNaC::realsymbol kinetic_energy{"kinetic_energy"}, gravity_energy{"gravity_energy"}, elastic_energy{"elastic_energy"};
};

// validate the whole model and build its symbolic system; throws ModelError
System build_system(const ModelSpec& spec);

}  // namespace kanegen::gen
