// Autolev listings: scalar and vector algebra. A vector is a sum over frames of component
// triples; frames are oriented by a tree of simple rotations (SIMPROT) hanging from the
// newtonian frame (frame 0).
#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "kanegen/gen/system.h"

namespace kanegen::gen::autolev {

using GiNaC::ex;
using V3 = Vec3;
using Vec = std::map<int, V3>;  // frame -> components in that frame

// what cannot be formed (the caller adds the location)
struct AlgebraError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// an exact rational from a decimal literal ("1.0e-08" -> 1/100000000)
ex decimal(const std::string& text);

Vec add(const Vec& a, const Vec& b);
Vec subtract(const Vec& a, const Vec& b);
Vec scale(const ex& s, const Vec& v);
Vec unit(int frame, int axis);  // axis 0, 1, 2
bool is_zero(const Vec& v);

// the time derivative of a scalar (it knows which symbols depend on time)
using TimeDerivative = std::function<ex(const ex&)>;

class FrameTree {
 public:
  int add_frame(const std::string& name);
  int size() const { return static_cast<int>(names_.size()); }
  const std::string& name(int f) const { return names_.at(f); }
  void set_name(int f, const std::string& name) { names_.at(f) = name; }

  // b rotated from a about a's axis (0, 1, 2) by angle; false when a and b are already related
  bool rotate(int a, int b, int axis, const ex& angle);
  bool oriented(int f);
  int parent(int f);  // the frame f hangs from (-1 for the newtonian frame)
  // the rotation from the parent: (axis, angle)
  std::pair<int, ex> rotation_from_parent(int f);

  // R_FG: G's unit vectors in F components (same-axis rotations combined into angle sums)
  Mat3 dcm(int F, int G);
  V3 in_frame(const Vec& v, int F);
  ex dot(const Vec& a, const Vec& b);
  Vec cross(const Vec& a, const Vec& b);
  Vec angular_velocity(int f, const TimeDerivative& dt);  // of f in the newtonian frame
  Vec dt(const Vec& v, int A, const TimeDerivative& dt);   // d/dt in frame A

 private:
  struct Step {
    int axis;
    ex angle;
    int frame;  // the frame after the rotation
  };
  struct Edge {
    int a, b, axis;
    ex angle;
  };
  const std::vector<Step>& path(int f);

  std::vector<std::string> names_;
  std::vector<Edge> edges_;
  std::vector<std::vector<Step>> paths_;
  std::vector<int> parent_;
  std::vector<bool> reached_;
  std::map<std::pair<int, int>, Mat3> dcm_;
};

}  // namespace kanegen::gen::autolev
