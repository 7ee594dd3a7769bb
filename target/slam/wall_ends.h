// Step 5a: which ends of an extracted line are real ends of the wall. A scan shows where a
// wall ends only at a corner (the next line of the same cluster turns) or at an edge seen
// against a farther background (the next point, a little further round, is farther away).
// Everywhere else the view of the wall merely stopped: the field of view, the range cut, an
// occluder in front, beams lost without a return, a wall seen so obliquely that its points
// fall apart into clusters (the next point then lies on the line's continuation). Only real ends measure the vehicle's
// position along a wall (motion_estimate.h): in a corridor flown along its walls they are
// all there is to fix the position along it.
#pragma once
#include <stdint.h>

#include "target/slam/preprocess.h"
#include "target/slam/slam_params.h"
#include "target/slam/split_merge.h"

namespace icam::slam {

// The ends of one line in scan order: its first point and its last point.
struct ScanLineEnds {
  bool first_is_wall_end = false;
  bool last_is_wall_end = false;
};

// lines[k] of the split-and-merge output over points (both from the same scan).
// sensor_reach_m: the sensor's largest range (beyond it: no return).
ScanLineEnds wall_ends(const ScanPoints& points, const ScanLines& lines, uint16_t k,
                       const SlamParams& params, float sensor_reach_m);

}  // namespace icam::slam
