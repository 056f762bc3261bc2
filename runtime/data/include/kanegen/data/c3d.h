// C3D files (www.c3d.org): the 512-byte header, the parameter section (groups and parameters),
// 3-D points (16-bit integer or 32-bit float storage, chosen by the sign of POINT:SCALE; the
// fourth word of each point holds the residual, negative for an invalid point), analog channels
// (several samples per 3-D frame, scaled by ANALOG:SCALE, GEN_SCALE and OFFSET) and force
// platforms of TYPE 2, 3 and 4 (FORCE_PLATFORM:CORNERS, ORIGIN, CHANNEL, CAL_MATRIX), turned into
// force, moment and centre of pressure in the lab frame.
//
// Only the Intel number format (processor type 84) is read; DEC (85) and SGI/MIPS (86) files
// are refused with a message saying so. Errors are DataError "file: byte N: what", N the byte
// offset in the file (from 0) of the item that is wrong or missing.
#ifndef KANEGEN_DATA_C3D_H
#define KANEGEN_DATA_C3D_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kanegen/data/channel_table.h"

namespace kanegen::data {

// the 12-word header record as stored (block 1, bytes 0-23)
struct C3dHeader {
  int parameter_block = 0;           // byte 0: first block of the parameter section (1-based)
  int key = 0;                       // byte 1: 0x50
  int points = 0;                    // word 2: 3-D points per frame
  int analog_values_per_frame = 0;   // word 3: analog channels x samples per frame
  int first_frame = 0;               // word 4: first raw frame number (1-based)
  int last_frame = 0;                // word 5
  int max_gap = 0;                   // word 6: largest interpolation gap (frames)
  double scale = 0.0;                // words 7-8: POINT:SCALE (negative: float storage)
  int data_start_block = 0;          // word 9: first block of the data section (1-based)
  int analog_samples_per_frame = 0;  // word 10: samples of each analog channel per 3-D frame
  double frame_rate_hz = 0.0;        // words 11-12: 3-D frame rate
};

// one parameter record; arrays are stored with the first dimension varying fastest
struct C3dParameter {
  std::string group;                 // owning group's name ("" if no group has its id)
  std::string name;
  std::string description;
  int type = 0;                      // -1 character, 1 byte, 2 16-bit integer, 4 float
  std::vector<int> dims;             // (ndims) dimensions, ndims 0..7 (0: a scalar)
  std::vector<double> numbers;       // (product of dims) values of a numeric parameter
  std::vector<std::string> strings;  // character parameter: product of dims[1..] strings of dims[0]
                                     // characters, trailing blanks removed
  std::size_t byte = 0;              // file offset of the record
};

// one force platform as read from the FORCE_PLATFORM group; lengths in POINT:UNITS
struct C3dForcePlatform {
  std::string name;                              // "FP1", "FP2", ... (channel prefix)
  int type = 0;                                  // 2, 3 or 4
  std::array<std::array<double, 3>, 4> corners{};  // (4 x 3) lab positions of the corners
  std::array<double, 3> origin{};                // ORIGIN as applied (see "force platforms" below)
  std::vector<int> channels;                     // (6 or 8) 1-based analog channel numbers
  std::array<double, 36> cal_matrix{};           // (6 x 6, row-major) type 4 calibration matrix
  std::string force_unit, moment_unit;
};

struct C3dOptions {
  // compute the plates' channels; with false the FORCE_PLATFORM group is not read at all
  bool force_platforms = true;
  // below this normal force (force units) the centre of pressure and free moment are NaN
  double cop_min_force = 20.0;
};

// a C3D file: its header, parameters and channels.
//
// channels of `table`, each with its unit, rate and source:
//   "<label>.x", ".y", ".z" per 3-D point (POINT:LABELS; POINT:UNITS; NaN when the point is
//     invalid) and "<label>.residual" (POINT:UNITS, NaN when invalid), at the point rate;
//   "<label>" per analog channel (ANALOG:LABELS; ANALOG:UNITS), at the analog rate, scaled:
//     value = (stored - OFFSET) x SCALE x GEN_SCALE;
//   per force platform i, at the analog rate, all in the lab frame:
//     "FPi.Fx", "FPi.Fy", "FPi.Fz": the platform's force signals rotated into the lab frame, with
//       the sign the platform gives them. With the usual convention (platform z into the floor,
//       Fz negative under load, as in the AMTI plates of the real sprint file) this is the ground
//       reaction on the subject: vertical component up, positive under load;
//     "FPi.Mx", "FPi.My", "FPi.Mz": the moment of that force system about the centre of the
//       working surface (the mean of the corners);
//     "FPi.CoPx", "FPi.CoPy", "FPi.CoPz": centre of pressure on the working surface;
//     "FPi.Tx", "FPi.Ty", "FPi.Tz": free moment at the centre of pressure (along the plate normal);
//     CoP and free moment are NaN while the normal force is below options.cop_min_force.
// Labels are trimmed; an empty one becomes "POINT<k>" / "ANALOG<k>", a repeated one gets "_<k>"
// appended (k the 1-based index). Times: frame j (0-based) at (first_frame - 1 + j) / rate,
// analog sample m at (first_frame - 1) / rate + m / analog_rate.
//
// force platforms: the platform axes come from the corners (x along corner1 - corner2, y along
// corner1 - corner4, z = x cross y). TYPE 2: channels Fx Fy Fz Mx My Mz about the platform
// origin; TYPE 4: the same after the calibration matrix, CAL_MATRIX (6,6,USED) column by column,
// applied to the six scaled channels; TYPE 3: eight channels fx12 fx34 fy14 fy23 fz1 fz2 fz3 fz4
// combined with the sensor offsets ORIGIN(1), ORIGIN(2) (Kistler's equations). ORIGIN is the
// vector from the platform origin to the centre of the working surface, in platform axes, its z
// negative: a TYPE 2/4 ORIGIN with positive z (the older AMTI sign) is negated, a TYPE 3 z is
// taken as -|z|. FORCE_PLATFORM:ZERO (baseline removal) is not applied.
struct C3dFile {
  std::string source;
  C3dHeader header;
  int processor = 0;                    // 84 (Intel)
  std::vector<C3dParameter> parameters;  // in file order
  bool float_storage = false;           // POINT:SCALE < 0
  double point_scale = 0.0;             // |POINT:SCALE|
  std::size_t frames = 0;               // POINT:FRAMES (header words 4-5 when absent)
  double point_rate_hz = 0.0;           // POINT:RATE (header words 11-12 when absent)
  std::size_t analog_channels = 0;      // ANALOG:USED
  std::size_t analog_samples_per_frame = 0;
  double analog_rate_hz = 0.0;          // point rate x samples per frame
  double first_time_s = 0.0;            // (first_frame - 1) / point rate
  std::string point_unit;               // POINT:UNITS
  std::vector<std::string> point_labels;   // (points) channel base names
  std::vector<std::string> analog_labels;  // (analog_channels) channel names
  std::vector<C3dForcePlatform> platforms;  // (FORCE_PLATFORM:USED)
  ChannelTable table;

  // the parameter GROUP:NAME, nullptr when absent
  const C3dParameter* parameter(const std::string& group, const std::string& name) const;
};

// read a C3D file held in memory; `source` names it in messages. Throws DataError
// "source: byte N: what" for every defect (file shorter than a section it declares, wrong key
// byte, unsupported processor type, malformed parameter record, counts that disagree between the
// header and the parameters, missing or short force-platform parameters, analog channel numbers
// out of range, unsupported platform TYPE while options.force_platforms is set).
C3dFile parse_c3d(const std::vector<std::uint8_t>& bytes, const std::string& source, const C3dOptions& options = {});

// parse_c3d of a file; DataError when it cannot be read
C3dFile read_c3d(const std::string& path, const C3dOptions& options = {});

}  // namespace kanegen::data

#endif
