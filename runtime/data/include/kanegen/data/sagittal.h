// Points of a recording as 3-D tracks (channels "<name>.x", ".y", ".z") and their projection onto
// the sagittal plane (thesis §7.3.1: only the anterior-posterior and vertical coordinates are
// kept). A projected point is (anterior, vertical), viewed from the subject's right: anterior to
// the right, up upwards, angles positive anticlockwise.
#ifndef KANEGEN_DATA_SAGITTAL_H
#define KANEGEN_DATA_SAGITTAL_H

#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/data/recording.h"

namespace kanegen::data {

// which lab axes (0 x, 1 y, 2 z) and signs give anterior and vertical
struct SagittalFrame {
  int anterior_axis = 0;
  double anterior_sign = 1;
  int vertical_axis = 1;
  double vertical_sign = 1;
};

// OpenSim / OpenCap: X anterior, Y up (Z to the right)
inline SagittalFrame opensim_sagittal_frame() { return {0, 1, 1, 1}; }

// (anterior, vertical) of lab point p (3)
Eigen::Vector2d project_sagittal(const Eigen::Vector3d& p, const SagittalFrame& frame);

// the track of point `base` (channels base.x/.y/.z, one grid): (n) positions; throws DataError
// when a channel is missing or the three are on different grids
std::vector<Eigen::Vector3d> point_track(const Recording& r, const std::string& base);

// the track projected: (n) sagittal points
std::vector<Eigen::Vector2d> sagittal_track(const Recording& r, const std::string& base, const SagittalFrame& frame);

// stores track p (n, on the grid of channel `like`) as base.x/.y/.z, each with provenance `step`
void put_point_track(Recording& r, const std::string& base, const std::string& unit, const std::vector<Eigen::Vector3d>& p,
                     const RecordingChannel& like, const std::string& step);

// adds "<base>.ap" and "<base>.vert", the sagittal projection of point `base`
void add_sagittal_projection(Recording& r, const std::string& base, const SagittalFrame& frame);

}  // namespace kanegen::data

#endif
