// A small C3D writer for the tests: it lays out the header, a parameter section (POINT, ANALOG
// and FORCE_PLATFORM groups plus whatever a test adds) and the data section byte by byte, from
// the C3D file format description, independently of the reader under test.
#ifndef KANEGEN_TESTS_DATA_C3D_WRITER_H
#define KANEGEN_TESTS_DATA_C3D_WRITER_H

#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace kanegen_test {

struct TestParameter {
  std::string group, name;
  int type = 4;              // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;     // empty: scalar
  std::vector<double> numbers;
  std::vector<std::string> strings;  // character data, each padded to dims[0]
};

class C3dWriter {
 public:
  bool float_storage = false;
  double scale = 0.1;          // |POINT:SCALE|; stored negative for float storage
  double rate_hz = 100.0;
  int first_frame = 1;
  int samples_per_frame = 1;   // analog samples per channel per frame
  int processor = 84;
  std::string point_units = "mm";
  std::vector<std::string> point_labels;
  std::vector<std::string> analog_labels, analog_units;
  std::vector<double> analog_scale, analog_offset;
  double gen_scale = 1.0;
  // stored values: points[frame][point] = x, y, z, fourth word; analog[frame][s * channels + c]
  std::vector<std::vector<std::array<double, 4>>> points;
  std::vector<std::vector<double>> analog;
  std::vector<TestParameter> extra;  // more parameters (FORCE_PLATFORM:..., or overrides)

  std::vector<std::uint8_t> bytes() const {
    const std::size_t frames = points.size() > analog.size() ? points.size() : analog.size();
    const std::size_t npoints = point_labels.size(), nanalog = analog_labels.size();
    // parameter section first with a placeholder DATA_START, then again with the real one
    std::vector<std::uint8_t> params = parameter_section(frames, 0);
    const std::size_t param_blocks = (params.size() + 511) / 512;
    const int data_start = static_cast<int>(2 + param_blocks);
    params = parameter_section(frames, data_start);
    params.resize(param_blocks * 512, 0);
    params[2] = static_cast<std::uint8_t>(param_blocks);

    std::vector<std::uint8_t> out(512, 0);
    out[0] = 2;
    out[1] = 0x50;
    put16(out, 2, static_cast<int>(npoints));
    put16(out, 4, static_cast<int>(nanalog * static_cast<std::size_t>(samples_per_frame)));
    put16(out, 6, first_frame);
    put16(out, 8, first_frame + static_cast<int>(frames) - 1);
    putf(out, 12, float_storage ? -scale : scale);
    put16(out, 16, data_start);
    put16(out, 18, samples_per_frame);
    putf(out, 20, rate_hz);
    out.insert(out.end(), params.begin(), params.end());
    for (std::size_t j = 0; j < frames; ++j) {
      for (std::size_t p = 0; p < npoints; ++p)
        for (int k = 0; k < 4; ++k) value(out, j < points.size() ? points[j][p][k] : 0.0);
      for (std::size_t v = 0; v < nanalog * static_cast<std::size_t>(samples_per_frame); ++v)
        value(out, j < analog.size() ? analog[j][v] : 0.0);
    }
    out.resize((out.size() + 511) / 512 * 512, 0);
    return out;
  }

 private:
  void value(std::vector<std::uint8_t>& out, double v) const {
    const std::size_t at = out.size();
    out.resize(at + (float_storage ? 4 : 2));
    if (float_storage) putf(out, at, v);
    else put16(out, at, static_cast<int>(v));
  }
  static void put16(std::vector<std::uint8_t>& b, std::size_t at, int v) {
    const auto u = static_cast<std::uint16_t>(v);
    b[at] = static_cast<std::uint8_t>(u & 0xFF);
    b[at + 1] = static_cast<std::uint8_t>(u >> 8);
  }
  static void putf(std::vector<std::uint8_t>& b, std::size_t at, double v) {
    const float f = static_cast<float>(v);
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(u >> (8 * i));
  }

  std::vector<TestParameter> standard(std::size_t frames, int data_start) const {
    const double n = static_cast<double>(analog_labels.size());
    std::vector<TestParameter> ps = {
        {"POINT", "USED", 2, {}, {static_cast<double>(point_labels.size())}, {}},
        {"POINT", "FRAMES", 2, {}, {static_cast<double>(frames)}, {}},
        {"POINT", "DATA_START", 2, {}, {static_cast<double>(data_start)}, {}},
        {"POINT", "SCALE", 4, {}, {float_storage ? -scale : scale}, {}},
        {"POINT", "RATE", 4, {}, {rate_hz}, {}},
        {"POINT", "UNITS", -1, {static_cast<int>(point_units.size())}, {}, {point_units}},
        {"POINT", "LABELS", -1, {8, static_cast<int>(point_labels.size())}, {}, point_labels},
        {"ANALOG", "USED", 2, {}, {n}, {}},
        {"ANALOG", "RATE", 4, {}, {rate_hz * samples_per_frame}, {}},
        {"ANALOG", "GEN_SCALE", 4, {}, {gen_scale}, {}},
        {"ANALOG", "SCALE", 4, {static_cast<int>(n)}, analog_scale, {}},
        {"ANALOG", "OFFSET", 2, {static_cast<int>(n)}, analog_offset, {}},
        {"ANALOG", "LABELS", -1, {8, static_cast<int>(n)}, {}, analog_labels},
        {"ANALOG", "UNITS", -1, {4, static_cast<int>(n)}, {}, analog_units},
    };
    // a test's parameter of the same name replaces the standard one
    std::vector<TestParameter> out;
    for (const auto& p : ps) {
      bool replaced = false;
      for (const auto& e : extra) replaced = replaced || (e.group == p.group && e.name == p.name);
      if (!replaced) out.push_back(p);
    }
    out.insert(out.end(), extra.begin(), extra.end());
    return out;
  }

  std::vector<std::uint8_t> parameter_section(std::size_t frames, int data_start) const {
    std::vector<std::uint8_t> s = {1, 0x50, 0, static_cast<std::uint8_t>(processor)};
    const auto ps = standard(frames, data_start);
    std::map<std::string, int> ids;
    for (const auto& p : ps)
      if (!ids.count(p.group)) ids[p.group] = static_cast<int>(ids.size()) + 1;
    for (const auto& [group, id] : ids) {
      // group record: name length, -id, name, offset word, description length (0)
      s.push_back(static_cast<std::uint8_t>(group.size()));
      s.push_back(static_cast<std::uint8_t>(static_cast<std::int8_t>(-id)));
      s.insert(s.end(), group.begin(), group.end());
      s.push_back(3);
      s.push_back(0);
      s.push_back(0);
    }
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const auto& p = ps[i];
      std::vector<std::uint8_t> body = {static_cast<std::uint8_t>(static_cast<std::int8_t>(p.type)),
                                        static_cast<std::uint8_t>(p.dims.size())};
      for (int d : p.dims) body.push_back(static_cast<std::uint8_t>(d));
      if (p.type == -1) {
        const std::size_t len = p.dims.empty() ? 1 : static_cast<std::size_t>(p.dims[0]);
        for (std::string str : p.strings) {
          str.resize(len, ' ');
          body.insert(body.end(), str.begin(), str.end());
        }
      } else {
        for (double v : p.numbers) {
          const std::size_t at = body.size();
          body.resize(at + static_cast<std::size_t>(p.type));
          if (p.type == 1) body[at] = static_cast<std::uint8_t>(v);
          if (p.type == 2) put16(body, at, static_cast<int>(v));
          if (p.type == 4) putf(body, at, v);
        }
      }
      body.push_back(0);  // description length
      s.push_back(static_cast<std::uint8_t>(p.name.size()));
      s.push_back(static_cast<std::uint8_t>(ids.at(p.group)));
      s.insert(s.end(), p.name.begin(), p.name.end());
      const std::size_t offset = i + 1 == ps.size() ? 0 : 2 + body.size();
      s.push_back(static_cast<std::uint8_t>(offset & 0xFF));
      s.push_back(static_cast<std::uint8_t>(offset >> 8));
      s.insert(s.end(), body.begin(), body.end());
    }
    return s;
  }
};

}  // namespace kanegen_test

#endif
