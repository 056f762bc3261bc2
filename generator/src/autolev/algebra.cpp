// Autolev listings: scalar and vector algebra (see algebra.h).
#include "autolev/algebra.h"

#include <algorithm>

#include <fmt/format.h>

#include "vec3.h"

namespace kanegen::gen::autolev {

ex decimal(const std::string& text) {
  std::string mant = text, exp;
  auto e = text.find_first_of("eE");
  if (e != std::string::npos) {
    mant = text.substr(0, e);
    exp = text.substr(e + 1);
  }
  auto dot = mant.find('.');
  std::string digits = mant;
  int scale = 0;
  if (dot != std::string::npos) {
    digits = mant.substr(0, dot) + mant.substr(dot + 1);
    scale = static_cast<int>(mant.size() - dot - 1);
  }
  if (digits.empty() || digits.find('.') != std::string::npos) throw AlgebraError(fmt::format("'{}' is not a number", text));
  if (exp.size() > 4) throw AlgebraError(fmt::format("the exponent of '{}' is out of range", text));
  GiNaC::numeric v(digits.c_str());
  int e10 = (exp.empty() ? 0 : std::stoi(exp)) - scale;
  if (e10 > 400 || e10 < -400) throw AlgebraError(fmt::format("the exponent of '{}' is out of range", text));
  return e10 >= 0 ? ex(v * GiNaC::pow(GiNaC::numeric(10), e10)) : ex(v / GiNaC::pow(GiNaC::numeric(10), -e10));
}

namespace {
Vec without_zeros(Vec v) {
  for (auto it = v.begin(); it != v.end();) {
    if (vec3::is_zero(it->second)) it = v.erase(it);
    else ++it;
  }
  return v;
}
}  // namespace

Vec add(const Vec& a, const Vec& b) {
  Vec v = a;
  for (auto& [f, c] : b) {
    auto& d = v.emplace(f, vec3::zero3()).first->second;
    d = vec3::add(d, c);
  }
  return without_zeros(v);
}
Vec subtract(const Vec& a, const Vec& b) { return add(a, scale(-1, b)); }
Vec scale(const ex& s, const Vec& v) {
  Vec o;
  for (auto& [f, c] : v) o[f] = vec3::scale(s, c);
  return without_zeros(o);
}
Vec unit(int frame, int axis) {
  V3 e = vec3::zero3();
  e[axis] = 1;
  return Vec{{frame, e}};
}
bool is_zero(const Vec& v) { return without_zeros(v).empty(); }

// ---- the frame tree ------------------------------------------------------------------------------
int FrameTree::add_frame(const std::string& name) {
  names_.push_back(name);
  paths_.clear();
  return size() - 1;
}

bool FrameTree::rotate(int a, int b, int axis, const ex& angle) {
  // the edges stay a tree: a and b not yet linked
  std::vector<int> seen{a};
  for (size_t qi = 0; qi < seen.size(); ++qi)
    for (const Edge& e : edges_) {
      int y = e.a == seen[qi] ? e.b : e.b == seen[qi] ? e.a : -1;
      if (y >= 0 && std::find(seen.begin(), seen.end(), y) == seen.end()) seen.push_back(y);
    }
  if (std::find(seen.begin(), seen.end(), b) != seen.end()) return false;
  edges_.push_back({a, b, axis, angle});
  paths_.clear();
  dcm_.clear();
  return true;
}

// the rotations from the newtonian frame to f, found breadth first over the SIMPROT edges
const std::vector<FrameTree::Step>& FrameTree::path(int f) {
  if (paths_.empty()) {
    paths_.assign(names_.size(), {});
    reached_.assign(names_.size(), false);
    parent_.assign(names_.size(), -1);
    std::vector<int> queue{0};
    reached_[0] = true;
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      int x = queue[qi];
      for (const Edge& e : edges_) {
        int y = e.a == x ? e.b : e.b == x ? e.a : -1;
        if (y < 0 || reached_[y]) continue;
        reached_[y] = true;
        paths_[y] = paths_[x];
        // the inverse of a simple rotation: the same axis, minus the angle
        paths_[y].push_back({e.axis, e.a == x ? e.angle : -e.angle, y});
        parent_[y] = x;
        queue.push_back(y);
      }
    }
  }
  if (!reached_.at(f))
    throw AlgebraError(fmt::format("frame '{}' has no orientation (no SIMPROT links it to '{}')", names_[f], names_[0]));
  return paths_[f];
}

bool FrameTree::oriented(int f) {
  path(0);
  return reached_.at(f);
}
int FrameTree::parent(int f) {
  path(f);
  return parent_[f];
}
std::pair<int, ex> FrameTree::rotation_from_parent(int f) {
  const Step& s = path(f).back();
  return {s.axis, s.angle};
}

Mat3 FrameTree::dcm(int F, int G) {
  if (F == G) return vec3::identity();
  auto key = std::make_pair(F, G);
  if (auto it = dcm_.find(key); it != dcm_.end()) return it->second;
  const auto& pf = path(F);
  const auto& pg = path(G);
  size_t common = 0;
  while (common < pf.size() && common < pg.size() && pf[common].frame == pg[common].frame) ++common;
  std::vector<std::pair<int, ex>> seq;
  auto push = [&](int axis, const ex& angle) {
    if (!seq.empty() && seq.back().first == axis) seq.back().second += angle;
    else seq.push_back({axis, angle});
  };
  for (size_t k = pf.size(); k-- > common;) push(pf[k].axis, -pf[k].angle);
  for (size_t k = common; k < pg.size(); ++k) push(pg[k].axis, pg[k].angle);
  Mat3 R = vec3::identity();
  for (auto& [axis, angle] : seq)
    if (!angle.is_zero()) R = vec3::mul(R, vec3::simple_rotation(axis, angle));
  return dcm_[key] = R;
}

V3 FrameTree::in_frame(const Vec& v, int F) {
  V3 o = vec3::zero3();
  for (auto& [g, c] : v) o = vec3::add(o, vec3::mul(dcm(F, g), c));
  return o;
}

ex FrameTree::dot(const Vec& a, const Vec& b) {
  ex s = 0;
  for (auto& [f, c] : a) s += vec3::dot(c, in_frame(b, f));
  return s;
}

Vec FrameTree::cross(const Vec& a, const Vec& b) {
  Vec o;
  for (auto& [f, c] : a) o = add(o, Vec{{f, vec3::cross(c, in_frame(b, f))}});
  return o;
}

Vec FrameTree::angular_velocity(int f, const TimeDerivative& dt) {
  Vec w;
  for (const Step& s : path(f)) w = add(w, scale(dt(s.angle), unit(s.frame, s.axis)));
  return w;
}

Vec FrameTree::dt(const Vec& v, int A, const TimeDerivative& dt) {
  Vec o;
  Vec wa = angular_velocity(A, dt);
  for (auto& [f, c] : v) {
    V3 d{dt(c[0]), dt(c[1]), dt(c[2])};
    V3 w = in_frame(subtract(angular_velocity(f, dt), wa), f);
    o = add(o, Vec{{f, vec3::add(d, vec3::cross(w, c))}});
  }
  return o;
}

}  // namespace kanegen::gen::autolev
