// Step 2: from raw ranges to points. Error codes and out-of-range values are dropped, the
// rest go from polar to Cartesian and are turned by the heading, so the points are in the
// world's orientation, centred on the vehicle: walls of the floor plan become lines
// parallel to the world axes.
#pragma once
#include <stdint.h>

#include "target/slam/scan.h"
#include "target/slam/scan_points.h"
#include "target/slam/slam_params.h"

namespace icam::slam {

struct PreprocessStats {
  uint16_t valid_points = 0;
  uint16_t dropped_points = 0;  // error codes, out of range, beyond max_range_used_m
  bool truncated = false;       // the scan had more values than out's capacity
};

// out: the caller's buffer (scan_points.h); values beyond its capacity are dropped.
PreprocessStats preprocess(const Scan& scan, float yaw_rad, const SlamParams& params,
                           ScanPoints& out);

}  // namespace icam::slam
