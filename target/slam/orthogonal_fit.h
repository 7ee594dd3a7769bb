// Step 5: the orthogonal fit. A line within the tolerance of one of the world axes becomes
// an axis-parallel line at the mean of its points across the axis; all others (slanted
// walls, clutter) are dropped and never reach the map. The tolerance falls with the line's
// number of points (SlamParams::tolerance_*, the paper's fig. 7): a short line's direction
// is noisy, a long one's is not, so a long line far off an axis is really slanted.
#pragma once
#include <math.h>
#include <stdint.h>

#include "protocol/common/fixed_vector.h"
#include "target/slam/map_line.h"
#include "target/slam/preprocess.h"
#include "target/slam/slam_params.h"
#include "target/slam/split_merge.h"
#include "target/slam/wall_ends.h"

namespace icam::slam {

// An axis-parallel line of one scan, in the world orientation centred on the vehicle
// (add the vehicle's position to place it in the world).
struct OrthoLine {
  Axis axis = Axis::kX;
  float offset_m = 0.0f;  // across the axis: y for kX, x for kY
  float from_m = 0.0f;    // along the axis, from_m <= to_m
  float to_m = 0.0f;
  uint16_t points = 0;
  uint8_t wall_ends = 0;  // kFromIsWallEnd | kToIsWallEnd (wall_ends.h)

  float length_m() const { return to_m - from_m; }
};

using OrthoLines = icam::FixedVector<OrthoLine, kMaxScanLines>;

struct OrthoFitStats {
  uint16_t kept = 0;
  uint16_t too_small = 0;   // fewer than line_min_points or shorter than line_min_length_m
  uint16_t off_axis = 0;    // outside the angle tolerance
  uint16_t beam_limited = 0; // offset known worse than max_beam_offset_error_m (far, oblique),
                             // or seen at less than min_incidence_rad
};

// sensor_reach_m: the farthest range the sensor reports (Scan::range_max_mm); a line ending
// near it (or near max_range_used_m) ends where the view stopped, not where the wall does.
// beam_step_rad: the angle one value stands for (Scan::angle_step_rad; 0: not checked).
OrthoFitStats orthogonal_fit(const ScanPoints& points, const ScanLines& lines,
                             const SlamParams& params, OrthoLines& out,
                             float sensor_reach_m = INFINITY, float beam_step_rad = 0.0f);

}  // namespace icam::slam
