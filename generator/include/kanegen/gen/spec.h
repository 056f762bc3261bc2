// kanegen generator: model file -> ModelSpec (stage 1 of 3: spec -> system -> code).
//
// A ModelSpec is the merged, typed content of a model file and the files it includes, with the
// source location of every piece of text, so that later stages can report "file:line:col: what".
// Nothing here knows GiNaC: expressions are still text.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace kanegen::gen {

// where a piece of model text came from
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:col"
};

// every error in a model file: what() is "file:line:col: what is wrong"
class ModelError : public std::runtime_error {
 public:
  ModelError(const SourceLoc& where, const std::string& what);
  const SourceLoc& where() const { return where_; }
  const std::string& what_only() const { return what_only_; }

 protected:
  ModelError(const SourceLoc& where, const std::string& what, const std::string& message);

 private:
  SourceLoc where_;
  std::string what_only_;
};

// several independent errors of one model: what() is one "file:line:col: what" line each, in the
// order found; where() and what_only() are the first's
class ModelErrors : public ModelError {
 public:
  explicit ModelErrors(std::vector<ModelError> errors);
  const std::vector<ModelError>& errors() const { return errors_; }

 private:
  std::vector<ModelError> errors_;
};

// an expression as written, with its location
struct ExprText {
  std::string text;
  SourceLoc loc;
  bool empty() const { return text.empty(); }
};
using Vec3Text = std::array<ExprText, 3>;

struct ParameterSpec {
  std::string name;
  double value = 0;
  std::string unit, description;
  SourceLoc loc;
};

struct ConstantSpec {
  std::string name;
  ExprText value;
  std::string description;
  SourceLoc loc;
};

struct CoordinateSpec {
  std::string name;
  std::string speed;  // name of the generalised speed
  ExprText qdot;      // kinematic equation q' = G(q, u); empty: q' = speed
  double initial = 0, initial_speed = 0;
  std::string unit, description;
  SourceLoc loc;
};

struct InputSpec {
  std::string name;
  std::string unit, description;
  SourceLoc loc;
};

// a named expression of q, u, t, parameters, inputs and earlier variables (Autolev's assigned
// variables); every later expression may use it, and `output` also makes it an output
struct VariableSpec {
  std::string name;
  ExprText expr;
  bool output = false;
  std::string unit, description;
  SourceLoc loc;
};

struct RotationSpec {
  char axis = 'z';  // 'x', 'y' or 'z' (body-fixed)
  ExprText angle;
};

struct FrameSpec {
  std::string name, parent;
  std::vector<RotationSpec> rotations;
  SourceLoc loc;
};

struct BodySpec {
  std::string name;
  ExprText mass;
  Vec3Text mass_centre;                // in the body frame from the body's origin
  std::array<ExprText, 6> inertia;     // xx yy zz xy yz zx, about the mass centre
  // instead of a joint (Autolev style): the orientation as a [[frame]] and a named mass-centre point
  std::string parent;
  std::vector<RotationSpec> rotations;
  std::string mass_centre_point;
  std::string description;
  SourceLoc loc;
};

struct PointSpec {
  std::string name, body;  // body: a body or a frame
  std::string from, frame; // instead of body: base point and the frame of `position`
  Vec3Text position;
  // optional kinematics as written (newtonian components) instead of the derivatives of the position
  std::optional<Vec3Text> velocity, acceleration;
  SourceLoc loc;
};

// a place on a parent: either a named point or a vector in the parent's frame
struct LocationSpec {
  std::string point;
  Vec3Text vector;
  SourceLoc loc;
};

enum class JointType { pin, slider, planar, weld, compliant, spherical };

struct JointSpec {
  std::string name;
  JointType type = JointType::pin;
  std::string parent, child;
  LocationSpec location;
  char axis = 'z';
  ExprText motion;                        // pin/compliant: angle; slider: distance
  std::vector<std::string> coordinates;   // planar: x, y, angle; spherical: a, b, c
  std::string sequence;                   // spherical: e.g. "zxy"
  std::vector<std::string> translation;   // compliant: 1 or 2 coordinates
  char translation_axis = 0;              // compliant 1-D: axis of the parent
  std::vector<ExprText> spring;           // compliant: force per translation coordinate
  std::vector<RotationSpec> rotations;    // constant offset before the motion
  SourceLoc loc;
};

struct ForceSpec {
  std::string name, point, frame, reaction;
  Vec3Text vector;
  SourceLoc loc;
};

struct TorqueSpec {
  std::string name, body, frame, reaction;
  Vec3Text vector;
  SourceLoc loc;
};

struct SpringSpec {
  std::string name;
  std::array<std::string, 2> points;
  ExprText stiffness, damping, rest_length;
  SourceLoc loc;
};

// a torque -k (angle - rest_angle) - c angle' about a pin or compliant joint's axis, on the child
// and its reaction on the parent; or an elastic torque of any form in `deflection` (angle - rest_angle)
struct TorsionalSpringSpec {
  std::string name, joint;
  ExprText stiffness, elastic_torque, energy, damping, rest_angle;
  SourceLoc loc;
};

struct OutputSpec {
  std::string name;
  ExprText expr;         // either an expression ...
  std::string quantity;  // ... or a named quantity
  std::string point, body, frame;
  std::vector<std::string> bodies;  // the bodies a system quantity sums over: `body`, `bodies`,
  std::string subtree;              // or `subtree` (a body and all distal to it); none: all bodies
  std::vector<char> components;  // subset of x y z
  SourceLoc loc;
  std::map<std::string, SourceLoc> key_loc;  // where each key given is
  const SourceLoc& at(const std::string& key) const {
    auto it = key_loc.find(key);
    return it == key_loc.end() ? loc : it->second;
  }
};

// a named subset of the outputs that the generated code can evaluate on its own (output_group_<name>:
// only the work those outputs need), e.g. the contact points a right-hand side reads at every call
struct OutputGroupSpec {
  std::string name;
  std::vector<std::string> outputs;  // output names as listed (components expanded: "p_x")
  SourceLoc loc;
};

// a constraint on the motion, held by dependent speeds (SymPy's KanesMethod u_dependent): a
// configuration constraint f(q, t) = 0, a motion constraint f(q, u, t) = 0 linear in u, or a disc
// rolling without slip on a newtonian plane through the origin
struct ConstraintSpec {
  std::string name, type;          // "configuration", "motion" or "rolling"
  ExprText expr;                   // configuration, motion: the expression held at 0
  std::string coordinate;          // configuration: the dependent coordinate; rolling: optional, the one
                                   // the contact's height fixes
  std::vector<std::string> speeds; // the dependent speeds: configuration 1 (default: the coordinate's
                                   // speed), motion 1, rolling 2 (in-plane) or 3 (and the normal)
  std::string body, centre;        // rolling: the disc and its centre point (default: its mass centre)
  char axis = 'y';                 // rolling: the disc's axis in the body's frame
  ExprText radius;                 // rolling
  std::string normal = "z";        // rolling: the plane's normal away from the ground, newtonian: x, -x, y, ...
  double stabilisation = 10;       // configuration, rolling with a coordinate: the rate (1/s) at which a drift
                                   // of the configuration constraint decays (f' = -rate f; 0: none)
  SourceLoc loc;
  std::map<std::string, SourceLoc> key_loc;  // where each key given is
  const SourceLoc& at(const std::string& key) const {
    auto it = key_loc.find(key);
    return it == key_loc.end() ? loc : it->second;
  }
};

// a coordinate frozen at a value: it leaves q (and its speed leaves u); every expression sees the value
struct FixedCoordinateSpec {
  std::string name;
  double value = 0;
  SourceLoc loc;
};

struct ModelSpec {
  std::string name, description;
  std::string newtonian = "N";
  std::optional<Vec3Text> gravity;
  std::string file;                   // the top model file
  std::vector<std::string> files;     // it and every file it includes (for build dependencies)

  std::vector<ParameterSpec> parameters;
  std::vector<ConstantSpec> constants;
  std::vector<CoordinateSpec> coordinates;
  std::vector<FixedCoordinateSpec> fixed;  // [fix] name = value (later files override)
  std::vector<InputSpec> inputs;
  std::vector<VariableSpec> variables;
  std::vector<FrameSpec> frames;
  std::vector<BodySpec> bodies;
  std::vector<PointSpec> points;
  std::vector<JointSpec> joints;
  std::vector<ForceSpec> forces;
  std::vector<TorqueSpec> torques;
  std::vector<SpringSpec> springs;
  std::vector<TorsionalSpringSpec> torsional_springs;
  std::vector<OutputSpec> outputs;
  std::vector<OutputGroupSpec> output_groups;
  std::vector<ConstraintSpec> constraints;
};

// read a model file and everything it includes; throws ModelError
ModelSpec load_model_spec(const std::string& path);
// the same from text (tests); `virtual_path` names it in messages and resolves includes
ModelSpec load_model_spec_from_string(const std::string& text, const std::string& virtual_path);

}  // namespace kanegen::gen
