// C3D reader. Written here because no C3D library is packaged in Debian (ezc3d and BTK, the
// usual ones, are not), and the runtime takes its dependencies from Debian. The layout follows
// the C3D file format description of www.c3d.org: 512-byte blocks, block 1 the header, the
// parameter section at the block named by byte 0, the data section at the block named by header
// word 9. Every read goes through Bytes, which checks bounds and reports the byte offset.
#include "kanegen/data/c3d.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>

namespace kanegen::data {

namespace {

constexpr std::size_t kBlock = 512;
constexpr int kIntel = 84, kDec = 85, kMips = 86;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

using Vec3 = std::array<double, 3>;

[[noreturn]] void fail_at(const std::string& source, std::size_t byte, const std::string& what) {
  throw DataError(source + ": byte " + std::to_string(byte) + ": " + what);
}

// bounds-checked little-endian (Intel) reads from the file image
class Bytes {
 public:
  Bytes(const std::vector<std::uint8_t>& b, const std::string& source) : b_(b), source_(source) {}
  std::size_t size() const { return b_.size(); }
  const std::string& source() const { return source_; }

  // throws "byte pos: file ends inside <what>" unless n bytes from pos are in the file
  void need(std::size_t pos, std::size_t n, const std::string& what) const {
    if (pos > b_.size() || n > b_.size() - pos)
      fail_at(source_, pos, "file ends inside " + what + " (file has " + std::to_string(b_.size()) + " bytes)");
  }
  std::uint8_t u8(std::size_t pos, const char* what) const {
    need(pos, 1, what);
    return b_[pos];
  }
  int i8(std::size_t pos, const char* what) const { return static_cast<std::int8_t>(u8(pos, what)); }
  std::uint16_t u16(std::size_t pos, const char* what) const {
    need(pos, 2, what);
    return static_cast<std::uint16_t>(b_[pos] | (b_[pos + 1] << 8));
  }
  int i16(std::size_t pos, const char* what) const { return static_cast<std::int16_t>(u16(pos, what)); }
  float f32(std::size_t pos, const char* what) const {
    need(pos, 4, what);
    const std::uint32_t u = static_cast<std::uint32_t>(b_[pos]) | (static_cast<std::uint32_t>(b_[pos + 1]) << 8) |
                            (static_cast<std::uint32_t>(b_[pos + 2]) << 16) |
                            (static_cast<std::uint32_t>(b_[pos + 3]) << 24);
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
  }
  std::string text(std::size_t pos, std::size_t n, const char* what) const {
    need(pos, n, what);
    return std::string(reinterpret_cast<const char*>(b_.data() + pos), n);
  }

 private:
  const std::vector<std::uint8_t>& b_;
  const std::string& source_;
};

std::string rtrim(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0' || s.back() == '\t' || s.back() == '\r')) s.pop_back();
  return s;
}

std::string trim(std::string s) {
  s = rtrim(std::move(s));
  const auto begin = s.find_first_not_of(" \t");
  return begin == std::string::npos ? "" : s.substr(begin);
}

// ---------------------------------------------------------------------------------------------
// header and processor type

// the processor type (byte 3 of the parameter section); only Intel is read
int read_processor(const Bytes& b, std::size_t section) {
  const int p = b.u8(section + 3, "the parameter section header");
  if (p == kIntel) return p;
  if (p == kDec)
    fail_at(b.source(), section + 3, "processor type 85 (DEC floating point) is not supported; only Intel (84) files are read");
  if (p == kMips)
    fail_at(b.source(), section + 3, "processor type 86 (SGI/MIPS, big-endian) is not supported; only Intel (84) files are read");
  fail_at(b.source(), section + 3, "processor type " + std::to_string(p) + " is not a C3D processor type (84 Intel, 85 DEC, 86 MIPS)");
}

C3dHeader read_header(const Bytes& b) {
  if (b.size() < kBlock)
    fail_at(b.source(), 0, "file has " + std::to_string(b.size()) + " bytes, less than the 512-byte C3D header");
  C3dHeader h;
  h.parameter_block = b.u8(0, "the header");
  h.key = b.u8(1, "the header");
  if (h.key != 0x50) fail_at(b.source(), 1, "second byte is " + std::to_string(h.key) + ", not 80 (0x50): not a C3D file");
  if (h.parameter_block < 2) fail_at(b.source(), 0, "parameter section block " + std::to_string(h.parameter_block) + " is not after the header (block 1)");
  h.points = b.u16(2, "the header");
  h.analog_values_per_frame = b.u16(4, "the header");
  h.first_frame = b.u16(6, "the header");
  h.last_frame = b.u16(8, "the header");
  h.max_gap = b.u16(10, "the header");
  h.scale = b.f32(12, "the header");
  h.data_start_block = b.u16(16, "the header");
  h.analog_samples_per_frame = b.u16(18, "the header");
  h.frame_rate_hz = b.f32(20, "the header");
  return h;
}

// ---------------------------------------------------------------------------------------------
// parameter section

// element count of a parameter: product of its dimensions (1 for a scalar)
std::size_t element_count(const std::vector<int>& dims) {
  std::size_t n = 1;
  for (int d : dims) n *= static_cast<std::size_t>(d);
  return n;
}

// character data: dims[0] characters per string, product of the other dims strings
std::vector<std::string> split_strings(const std::string& data, const std::vector<int>& dims) {
  if (dims.empty()) return {rtrim(data)};
  const std::size_t len = static_cast<std::size_t>(dims[0]);
  const std::size_t count = len ? data.size() / len : 0;
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(rtrim(data.substr(i * len, len)));
  return out;
}

// a parameter's type, dimensions, values and description, from `pos` (just after the offset
// word) up to `limit`; returns the position after the description
std::size_t read_parameter_body(const Bytes& b, std::size_t pos, std::size_t limit, C3dParameter& p) {
  p.type = b.i8(pos, "a parameter record");
  if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4)
    fail_at(b.source(), pos, "parameter " + p.name + " has type " + std::to_string(p.type) + ", not -1, 1, 2 or 4");
  const int ndims = b.u8(pos + 1, "a parameter record");
  if (ndims > 7) fail_at(b.source(), pos + 1, "parameter " + p.name + " has " + std::to_string(ndims) + " dimensions, more than 7");
  for (int d = 0; d < ndims; ++d) p.dims.push_back(b.u8(pos + 2 + d, "a parameter's dimensions"));
  const std::size_t data = pos + 2 + ndims;
  const std::size_t width = static_cast<std::size_t>(std::abs(p.type));
  const std::size_t count = element_count(p.dims);
  if (data > limit || count * width > limit - data)
    fail_at(b.source(), data, "parameter " + p.name + " data (" + std::to_string(count * width) + " bytes) run past the parameter section");
  if (p.type == -1) {
    p.strings = split_strings(b.text(data, count, "a parameter's characters"), p.dims);
  } else {
    p.numbers.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t at = data + i * width;
      p.numbers.push_back(p.type == 1 ? b.u8(at, "a parameter's bytes")
                          : p.type == 2 ? b.i16(at, "a parameter's integers")
                                        : static_cast<double>(b.f32(at, "a parameter's floats")));
    }
  }
  const std::size_t desc = data + count * width;
  const std::size_t desc_len = b.u8(desc, "a parameter's description");
  p.description = b.text(desc + 1, desc_len, "a parameter's description");
  return desc + 1 + desc_len;
}

// all group and parameter records from the section at `start`; groups may follow their
// parameters, so group names are attached at the end
std::vector<C3dParameter> read_parameters(const Bytes& b, std::size_t start) {
  const std::size_t blocks = b.u8(start + 2, "the parameter section header");
  const std::size_t limit = blocks ? std::min(b.size(), start + blocks * kBlock) : b.size();
  std::vector<C3dParameter> parameters;
  std::vector<int> group_ids;              // (parameters) each one's group id
  std::map<int, std::string> group_names;  // group id (positive) -> name
  std::size_t pos = start + 4;
  while (pos + 2 <= limit) {
    const int name_len = std::abs(b.i8(pos, "a parameter record"));
    const int id = b.i8(pos + 1, "a parameter record");
    if (name_len == 0 || id == 0) break;
    const std::string name = b.text(pos + 2, name_len, "a parameter name");
    const std::size_t offset_at = pos + 2 + name_len;
    const std::size_t offset = b.u16(offset_at, "a parameter record");
    if (id < 0) {
      group_names[-id] = name;
    } else {
      C3dParameter p;
      p.name = name;
      p.byte = pos;
      read_parameter_body(b, offset_at + 2, limit, p);
      parameters.push_back(std::move(p));
      group_ids.push_back(id);
    }
    if (offset == 0) break;
    pos = offset_at + offset;
  }
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const auto g = group_names.find(group_ids[i]);
    parameters[i].group = g == group_names.end() ? "" : g->second;
  }
  return parameters;
}

// ---------------------------------------------------------------------------------------------
// parameter look-ups used by the data section

// typed access to the parameters, with errors placed at the parameter's record
class Params {
 public:
  Params(const C3dFile& f, const Bytes& b) : f_(f), b_(b) {}
  const C3dParameter* find(const std::string& g, const std::string& n) const { return f_.parameter(g, n); }

  // a count stored as a 16-bit integer, read unsigned (C3D counts are never negative)
  std::size_t count(const std::string& g, const std::string& n, std::size_t fallback) const {
    const C3dParameter* p = find(g, n);
    if (!p) return fallback;
    if (p->numbers.empty()) fail_at(b_.source(), p->byte, g + ":" + n + " has no value");
    double v = p->numbers[0];
    if (p->type == 2 && v < 0) v += 65536.0;
    if (!(v >= 0 && v < 4294967296.0) || v != std::floor(v)) fail_at(b_.source(), p->byte, g + ":" + n + " is not a count");
    return static_cast<std::size_t>(v);
  }
  double number(const std::string& g, const std::string& n, double fallback) const {
    const C3dParameter* p = find(g, n);
    if (!p) return fallback;
    if (p->numbers.empty()) fail_at(b_.source(), p->byte, g + ":" + n + " has no numeric value");
    return p->numbers[0];
  }
  // `needed` numbers of g:n (fallback each when absent); error when present but short
  std::vector<double> numbers(const std::string& g, const std::string& n, std::size_t needed, double fallback) const {
    const C3dParameter* p = find(g, n);
    if (!p) return std::vector<double>(needed, fallback);
    if (p->numbers.size() < needed)
      fail_at(b_.source(), p->byte, g + ":" + n + " has " + std::to_string(p->numbers.size()) + " values, " +
                                        std::to_string(needed) + " are needed");
    return std::vector<double>(p->numbers.begin(), p->numbers.begin() + static_cast<std::ptrdiff_t>(needed));
  }
  // the numbers of g:n, which must exist and hold at least `needed` values
  const std::vector<double>& at_least(const std::string& g, const std::string& n, std::size_t needed,
                                      std::size_t near) const {
    const C3dParameter& p = required(g, n, near);
    if (p.numbers.size() < needed)
      fail_at(b_.source(), p.byte, g + ":" + n + " has " + std::to_string(p.numbers.size()) + " values, " +
                                       std::to_string(needed) + " are needed");
    return p.numbers;
  }
  std::vector<std::string> strings(const std::string& g, const std::string& n) const {
    const C3dParameter* p = find(g, n);
    return p ? p->strings : std::vector<std::string>{};
  }
  // parameter g:n, which must exist
  const C3dParameter& required(const std::string& g, const std::string& n, std::size_t near) const {
    const C3dParameter* p = find(g, n);
    if (!p) fail_at(b_.source(), near, "parameter " + g + ":" + n + " is missing");
    return *p;
  }
  const Bytes& bytes() const { return b_; }

 private:
  const C3dFile& f_;
  const Bytes& b_;
};

// channel base names: trimmed labels, numbered when empty, made unique
std::vector<std::string> channel_names(std::vector<std::string> labels, std::size_t n, const std::string& stem,
                                       std::set<std::string>& taken) {
  labels.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::string name = trim(labels[i]);
    if (name.empty()) name = stem + std::to_string(i + 1);
    if (taken.count(name)) name += "_" + std::to_string(i + 1);
    taken.insert(name);
    labels[i] = name;
  }
  return labels;
}

// ---------------------------------------------------------------------------------------------
// data section layout

struct Layout {
  std::size_t points = 0;
  std::size_t analog = 0;       // channels
  std::size_t per_frame = 0;    // analog samples per channel per frame
  std::size_t word = 2;         // bytes per stored value
  std::size_t frame_bytes = 0;
  std::size_t start = 0;        // byte offset of frame 0
};

// storage format, point count, rate and frame count from the parameters (header values when
// absent), checked against the header
void read_point_layout(C3dFile& f, const Params& P, Layout& L) {
  const Bytes& b = P.bytes();
  const C3dHeader& h = f.header;
  const double scale = P.number("POINT", "SCALE", h.scale);
  f.float_storage = scale < 0;
  f.point_scale = std::fabs(scale);
  L.word = f.float_storage ? 4 : 2;
  L.points = P.count("POINT", "USED", static_cast<std::size_t>(h.points));
  if (L.points != static_cast<std::size_t>(h.points))
    fail_at(b.source(), 2, "header word 2 gives " + std::to_string(h.points) + " points per frame, POINT:USED " +
                               std::to_string(L.points));
  f.point_rate_hz = P.number("POINT", "RATE", h.frame_rate_hz);
  const C3dParameter* rate = P.find("POINT", "RATE");
  if (!(f.point_rate_hz > 0) || !std::isfinite(f.point_rate_hz))
    fail_at(b.source(), rate ? rate->byte : 20, "3-D frame rate " + std::to_string(f.point_rate_hz) + " is not a positive number");
  const std::size_t header_frames = h.last_frame >= h.first_frame ? static_cast<std::size_t>(h.last_frame - h.first_frame + 1) : 0;
  f.frames = P.count("POINT", "FRAMES", header_frames);
  f.first_time_s = (h.first_frame >= 1 ? h.first_frame - 1 : 0) / f.point_rate_hz;
}

// analog samples per frame (header word 10) and channels (ANALOG:USED), checked against header
// word 3 and ANALOG:RATE
void read_analog_layout(C3dFile& f, const Params& P, Layout& L) {
  const Bytes& b = P.bytes();
  const C3dHeader& h = f.header;
  L.per_frame = static_cast<std::size_t>(h.analog_samples_per_frame);
  const std::size_t header_channels = L.per_frame ? static_cast<std::size_t>(h.analog_values_per_frame) / L.per_frame : 0;
  L.analog = P.count("ANALOG", "USED", header_channels);
  if (L.analog * L.per_frame != static_cast<std::size_t>(h.analog_values_per_frame))
    fail_at(b.source(), 4, "header word 3 gives " + std::to_string(h.analog_values_per_frame) +
                               " analog values per frame, but ANALOG:USED x word 10 = " + std::to_string(L.analog) + " x " +
                               std::to_string(L.per_frame));
  f.analog_channels = L.analog;
  f.analog_samples_per_frame = L.per_frame;
  f.analog_rate_hz = f.point_rate_hz * static_cast<double>(L.per_frame);
  const C3dParameter* rate = P.find("ANALOG", "RATE");
  if (!rate || L.analog == 0) return;
  const double given = P.number("ANALOG", "RATE", 0);
  if (!(std::fabs(given - f.analog_rate_hz) <= 1e-3 * f.analog_rate_hz))
    fail_at(b.source(), rate->byte, "ANALOG:RATE " + std::to_string(given) + " Hz is not " + std::to_string(L.per_frame) +
                                        " samples per frame at " + std::to_string(f.point_rate_hz) + " Hz");
}

// the data section (header word 9) must hold every frame
void check_data_section(const C3dFile& f, const Bytes& b, Layout& L) {
  const int block = f.header.data_start_block;
  if (block < 2) fail_at(b.source(), 16, "data section block " + std::to_string(block) + " is not after the header");
  L.start = (static_cast<std::size_t>(block) - 1) * kBlock;
  L.frame_bytes = (4 * L.points + L.analog * L.per_frame) * L.word;
  const std::size_t available = b.size() > L.start ? b.size() - L.start : 0;
  if (L.frame_bytes > 0 && f.frames > available / L.frame_bytes)
    fail_at(b.source(), L.start, std::to_string(f.frames) + " frames of " + std::to_string(L.frame_bytes) +
                                     " bytes do not fit: the file has " + std::to_string(available) +
                                     " bytes from the data section start (truncated file?)");
}

Layout read_layout(C3dFile& f, const Params& P) {
  Layout L;
  read_point_layout(f, P, L);
  read_analog_layout(f, P, L);
  check_data_section(f, P.bytes(), L);
  return L;
}

// ---------------------------------------------------------------------------------------------
// 3-D points and analog channels

Channel make_channel(const std::string& name, const std::string& unit, double rate, std::size_t n, const std::string& source) {
  Channel c;
  c.name = name;
  c.unit = unit;
  c.rate_hz = rate;
  c.source = source;
  c.t.reserve(n);
  c.v.reserve(n);
  return c;
}

// stored value k of frame j: float, or 16-bit integer (signed, or unsigned when `is_unsigned`)
double stored(const Bytes& b, const Layout& L, std::size_t frame, std::size_t k, bool is_unsigned = false) {
  const std::size_t at = L.start + frame * L.frame_bytes + k * L.word;
  if (L.word == 4) return b.f32(at, "the data section");
  return is_unsigned ? b.u16(at, "the data section") : b.i16(at, "the data section");
}

// x y z and residual of every point in every frame
void read_points(C3dFile& f, const Bytes& b, const Layout& L) {
  // without points the frame count is bounded by nothing in the file: nothing to loop over
  if (L.points == 0) return;
  static const char* axis[4] = {".x", ".y", ".z", ".residual"};
  const std::size_t first = f.table.channels.size();
  for (std::size_t p = 0; p < L.points; ++p)
    for (int k = 0; k < 4; ++k)
      f.table.channels.push_back(make_channel(f.point_labels[p] + axis[k], f.point_unit, f.point_rate_hz, f.frames,
                                              f.source + ": POINT " + std::to_string(p + 1) + " (" + f.point_labels[p] + ")"));
  const double xyz_scale = f.float_storage ? 1.0 : f.point_scale;
  for (std::size_t j = 0; j < f.frames; ++j) {
    const double t = f.first_time_s + static_cast<double>(j) / f.point_rate_hz;
    for (std::size_t p = 0; p < L.points; ++p) {
      // fourth word: camera mask (high byte) and residual (low byte); negative = invalid
      const double w = stored(b, L, j, 4 * p + 3);
      const int word = std::isfinite(w) ? static_cast<int>(std::clamp(std::round(w), -32768.0, 32767.0)) : -1;
      const bool valid = word >= 0;
      for (int k = 0; k < 4; ++k) {
        Channel& c = f.table.channels[first + 4 * p + static_cast<std::size_t>(k)];
        const double v = k < 3 ? stored(b, L, j, 4 * p + static_cast<std::size_t>(k)) * xyz_scale
                               : static_cast<double>(word & 0xFF) * f.point_scale;
        c.t.push_back(t);
        c.v.push_back(valid ? v : kNaN);
      }
    }
  }
}

// scaled values of every analog channel; returns the index of the first analog channel
std::size_t read_analog(C3dFile& f, const Params& P, const Layout& L) {
  const std::size_t first = f.table.channels.size();
  if (L.analog == 0) return first;
  const bool is_unsigned = [&] {
    const auto fmt = P.strings("ANALOG", "FORMAT");
    return !fmt.empty() && trim(fmt[0]) == "UNSIGNED";
  }();
  const double gen_scale = P.number("ANALOG", "GEN_SCALE", 1.0);
  const auto scale = P.numbers("ANALOG", "SCALE", L.analog, 1.0);
  auto offset = P.numbers("ANALOG", "OFFSET", L.analog, 0.0);
  if (is_unsigned)
    for (auto& o : offset)
      if (o < 0) o += 65536.0;
  auto units = P.strings("ANALOG", "UNITS");
  units.resize(L.analog);
  const std::size_t n = f.frames * L.per_frame;
  for (std::size_t c = 0; c < L.analog; ++c)
    f.table.channels.push_back(make_channel(f.analog_labels[c], trim(units[c]), f.analog_rate_hz, n,
                                            f.source + ": ANALOG " + std::to_string(c + 1) + " (" + f.analog_labels[c] + ")"));
  for (std::size_t j = 0; j < f.frames; ++j)
    for (std::size_t s = 0; s < L.per_frame; ++s) {
      const std::size_t m = j * L.per_frame + s;
      const double t = f.first_time_s + static_cast<double>(m) / f.analog_rate_hz;
      for (std::size_t c = 0; c < L.analog; ++c) {
        const double raw = stored(P.bytes(), L, j, 4 * L.points + s * L.analog + c, is_unsigned && !f.float_storage);
        Channel& ch = f.table.channels[first + c];
        ch.t.push_back(t);
        ch.v.push_back((raw - offset[c]) * scale[c] * gen_scale);
      }
    }
  return first;
}

// ---------------------------------------------------------------------------------------------
// force platforms

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// platform axes in the lab: columns x, y, z of the rotation platform -> lab, from the corners
std::array<Vec3, 3> platform_axes(const C3dForcePlatform& fp, const std::string& source, std::size_t byte) {
  Vec3 x = sub(fp.corners[0], fp.corners[1]);
  Vec3 y = sub(fp.corners[0], fp.corners[3]);
  Vec3 z = cross(x, y);
  y = cross(z, x);
  const double nx = norm(x), ny = norm(y), nz = norm(z);
  if (!(nx > 0 && ny > 0 && nz > 0) || !std::isfinite(nx * ny * nz))
    fail_at(source, byte, fp.name + ": FORCE_PLATFORM:CORNERS do not span a plane");
  for (int i = 0; i < 3; ++i) {
    x[i] /= nx;
    y[i] /= ny;
    z[i] /= nz;
  }
  return {x, y, z};
}

Vec3 to_lab(const std::array<Vec3, 3>& axes, const Vec3& v) {
  Vec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = axes[0][i] * v[0] + axes[1][i] * v[1] + axes[2][i] * v[2];
  return r;
}

// a parameter value as a whole number for messages and indices; -1 when it is not one
long whole(double v) { return std::isfinite(v) && std::fabs(v) < 1e9 && v == std::floor(v) ? static_cast<long>(v) : -1; }

// platform i's analog channel numbers: CHANNEL(nch, USED), 6 needed (8 for type 3)
void read_platform_channels(const Params& P, std::size_t i, std::size_t near, std::size_t analog_channels,
                            C3dForcePlatform& fp) {
  const std::string& src = P.bytes().source();
  const auto& ch = P.required("FORCE_PLATFORM", "CHANNEL", near);
  const std::size_t needed = fp.type == 3 ? 8 : 6;
  const std::size_t rows = ch.dims.empty() ? ch.numbers.size() : static_cast<std::size_t>(ch.dims[0]);
  if (rows < needed || ch.numbers.size() < rows * (i + 1))
    fail_at(src, ch.byte, fp.name + ": FORCE_PLATFORM:CHANNEL does not give " + std::to_string(needed) + " channels for it");
  for (std::size_t k = 0; k < needed; ++k) {
    const long c = whole(ch.numbers[rows * i + k]);
    if (c < 1 || c > static_cast<long>(analog_channels))
      fail_at(src, ch.byte, fp.name + ": FORCE_PLATFORM:CHANNEL names analog channel " + std::to_string(c) +
                                " but there are " + std::to_string(analog_channels));
    fp.channels.push_back(static_cast<int>(c));
  }
}

// the identity, or for TYPE 4 platform i's CAL_MATRIX(6, 6, USED), stored column by column
void read_cal_matrix(const Params& P, std::size_t i, std::size_t near, C3dForcePlatform& fp) {
  for (int r = 0; r < 6; ++r) fp.cal_matrix[7 * r] = 1.0;
  if (fp.type != 4) return;
  const auto& cal = P.required("FORCE_PLATFORM", "CAL_MATRIX", near);
  if (cal.numbers.size() < 36 * (i + 1))
    fail_at(P.bytes().source(), cal.byte, fp.name + ": FORCE_PLATFORM:CAL_MATRIX has no 6 x 6 matrix for this TYPE 4 platform");
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) fp.cal_matrix[6 * r + c] = cal.numbers[36 * i + 6 * c + r];
}

// one platform's description from the FORCE_PLATFORM group
C3dForcePlatform read_platform(const Params& P, std::size_t i, std::size_t near, const std::vector<std::string>& analog_units,
                               const std::string& point_unit) {
  C3dForcePlatform fp;
  fp.name = "FP" + std::to_string(i + 1);
  const auto& type_p = P.required("FORCE_PLATFORM", "TYPE", near);
  fp.type = static_cast<int>(whole(P.at_least("FORCE_PLATFORM", "TYPE", i + 1, near)[i]));
  if (fp.type != 2 && fp.type != 3 && fp.type != 4)
    fail_at(P.bytes().source(), type_p.byte, fp.name + ": FORCE_PLATFORM:TYPE " + std::to_string(fp.type) +
                                                 " is not supported (2, 3 and 4 are); read with force_platforms = false for the raw channels");
  const auto& corners = P.at_least("FORCE_PLATFORM", "CORNERS", 12 * (i + 1), near);
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 3; ++k) fp.corners[c][k] = corners[12 * i + 3 * c + k];
  const auto& origin = P.at_least("FORCE_PLATFORM", "ORIGIN", 3 * (i + 1), near);
  fp.origin = {origin[3 * i], origin[3 * i + 1], origin[3 * i + 2]};
  if (fp.type == 3) fp.origin[2] = -std::fabs(fp.origin[2]);
  else if (fp.origin[2] > 0) fp.origin = {-fp.origin[0], -fp.origin[1], -fp.origin[2]};
  read_platform_channels(P, i, near, analog_units.size(), fp);
  read_cal_matrix(P, i, near, fp);
  fp.force_unit = fp.type == 4 ? "N" : analog_units[fp.channels[0] - 1];
  fp.moment_unit = fp.type == 2 ? analog_units[fp.channels[3] - 1] : fp.force_unit + point_unit;
  return fp;
}

struct Wrench {
  Vec3 force, moment;  // platform axes; moment about the platform origin
};

// force and moment of one analog sample in platform axes, by platform type
Wrench platform_wrench(const C3dForcePlatform& fp, const double* v) {
  if (fp.type == 3) {
    // Kistler: v = fx12 fx34 fy14 fy23 fz1 fz2 fz3 fz4; a, b the sensor offsets
    const double a = fp.origin[0], bo = fp.origin[1];
    return {{v[0] + v[1], v[2] + v[3], v[4] + v[5] + v[6] + v[7]},
            {bo * (v[4] + v[5] - v[6] - v[7]), a * (-v[4] + v[5] + v[6] - v[7]), bo * (-v[0] + v[1]) + a * (v[2] - v[3])}};
  }
  double w[6];
  for (int r = 0; r < 6; ++r) {
    w[r] = 0;
    for (int c = 0; c < 6; ++c) w[r] += fp.cal_matrix[6 * r + c] * v[c];
  }
  return {{w[0], w[1], w[2]}, {w[3], w[4], w[5]}};
}

// surface-centre vector r0 in platform axes (type 3: straight below the sensors' centre)
Vec3 surface_centre(const C3dForcePlatform& fp) {
  return fp.type == 3 ? Vec3{0, 0, fp.origin[2]} : fp.origin;
}

// a platform's pose in the lab: axes (platform -> lab), centre of the working surface, and r0
struct PlatformPose {
  std::array<Vec3, 3> axes;
  Vec3 centre;
  Vec3 r0;
};

PlatformPose pose_of(const C3dForcePlatform& fp, const std::string& source, std::size_t byte) {
  PlatformPose pose{platform_axes(fp, source, byte), {}, surface_centre(fp)};
  for (const auto& c : fp.corners)
    for (int k = 0; k < 3; ++k) pose.centre[k] += c[k] / 4.0;
  return pose;
}

// lab-frame force, moment about the surface centre, centre of pressure and free moment of one
// sample (v: the platform's channels, scaled)
std::array<Vec3, 4> platform_sample(const C3dForcePlatform& fp, const PlatformPose& pose, const double* v, double min_force) {
  const Wrench w = platform_wrench(fp, v);
  // moment about the surface centre; on the surface (z = 0 from it) M = P' x F + (0, 0, Tz)
  const Vec3 ms = sub(w.moment, cross(pose.r0, w.force));
  const bool loaded = std::fabs(w.force[2]) >= min_force;
  const Vec3 cop = loaded ? Vec3{-ms[1] / w.force[2], ms[0] / w.force[2], 0} : Vec3{kNaN, kNaN, kNaN};
  const double tz = loaded ? ms[2] - (cop[0] * w.force[1] - cop[1] * w.force[0]) : kNaN;
  Vec3 cop_lab = to_lab(pose.axes, cop);
  for (int k = 0; k < 3; ++k) cop_lab[k] += pose.centre[k];
  return {to_lab(pose.axes, w.force), to_lab(pose.axes, ms), cop_lab, to_lab(pose.axes, {0, 0, tz})};
}

// the twelve lab-frame channels of one platform, appended to the table
void add_platform_channels(C3dFile& f, const C3dForcePlatform& fp, std::size_t analog_first, double min_force,
                           std::size_t byte) {
  const PlatformPose pose = pose_of(fp, f.source, byte);
  static const char* names[12] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz", "CoPx", "CoPy", "CoPz", "Tx", "Ty", "Tz"};
  const std::string units[4] = {fp.force_unit, fp.moment_unit, f.point_unit, fp.moment_unit};
  const std::size_t n = f.frames * f.analog_samples_per_frame;
  const std::size_t first = f.table.channels.size();
  for (int k = 0; k < 12; ++k)
    f.table.channels.push_back(make_channel(fp.name + "." + names[k], units[k / 3], f.analog_rate_hz, n,
                                            f.source + ": FORCE_PLATFORM " + fp.name.substr(2) + " (TYPE " + std::to_string(fp.type) + ")"));
  const Channel& time = f.table.channels[analog_first];
  for (std::size_t m = 0; m < n; ++m) {
    double v[8];
    for (std::size_t k = 0; k < fp.channels.size(); ++k) v[k] = f.table.channels[analog_first + fp.channels[k] - 1].v[m];
    const auto out = platform_sample(fp, pose, v, min_force);
    for (int k = 0; k < 12; ++k) {
      Channel& c = f.table.channels[first + static_cast<std::size_t>(k)];
      c.t.push_back(time.t[m]);
      c.v.push_back(out[k / 3][k % 3]);
    }
  }
}

void read_platforms(C3dFile& f, const Params& P, std::size_t analog_first, const C3dOptions& options) {
  const std::size_t used = P.count("FORCE_PLATFORM", "USED", 0);
  if (used == 0) return;
  const std::size_t byte = P.required("FORCE_PLATFORM", "USED", 0).byte;
  if (f.analog_channels == 0) fail_at(f.source, byte, "FORCE_PLATFORM:USED is " + std::to_string(used) + " but there are no analog channels");
  std::vector<std::string> units;
  for (std::size_t c = 0; c < f.analog_channels; ++c) units.push_back(f.table.channels[analog_first + c].unit);
  for (std::size_t i = 0; i < used; ++i) f.platforms.push_back(read_platform(P, i, byte, units, f.point_unit));
  for (const auto& fp : f.platforms) add_platform_channels(f, fp, analog_first, options.cop_min_force, byte);
}

}  // namespace

const C3dParameter* C3dFile::parameter(const std::string& group, const std::string& name) const {
  for (const auto& p : parameters)
    if (p.group == group && p.name == name) return &p;
  return nullptr;
}

C3dFile parse_c3d(const std::vector<std::uint8_t>& bytes, const std::string& source, const C3dOptions& options) {
  C3dFile f;
  f.source = source;
  f.table.source = source;
  const Bytes b(bytes, f.source);
  f.header = read_header(b);
  const std::size_t section = (static_cast<std::size_t>(f.header.parameter_block) - 1) * kBlock;
  b.need(section, 4, "the parameter section header");
  f.processor = read_processor(b, section);
  f.parameters = read_parameters(b, section);

  const Params P(f, b);
  const Layout L = read_layout(f, P);
  f.point_unit = [&] {
    const auto u = P.strings("POINT", "UNITS");
    return u.empty() ? std::string() : trim(u[0]);
  }();
  std::set<std::string> taken;
  f.point_labels = channel_names(P.strings("POINT", "LABELS"), L.points, "POINT", taken);
  f.analog_labels = channel_names(P.strings("ANALOG", "LABELS"), L.analog, "ANALOG", taken);
  read_points(f, b, L);
  const std::size_t analog_first = read_analog(f, P, L);
  if (options.force_platforms) read_platforms(f, P, analog_first, options);
  return f;
}

C3dFile read_c3d(const std::string& path, const C3dOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path + ": cannot open the file");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_c3d(bytes, path, options);
}

}  // namespace kanegen::data
