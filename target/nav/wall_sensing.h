// Wall sensing for the left-wall following (paper, section 5): from one scan in the body frame
// (x forward, y left, metres), the perpendicular distance to the left and right walls, the
// free distance ahead, and whether the left wall ends in an opening wide enough to turn into.
// Runs on the SLAM board (which has the scan); the report goes to the nav board over the
// board link.
//
// Robustness: distances are order statistics of the points in a sector, so a stray return, a
// mixed pixel at an edge or a missing patch does not move them. Abeam, the median is taken only
// over the points near the sector's lower quartile: at a corner or an edge the sector also holds
// a wall running away at right angles, whose points all lie farther out and would drag a plain
// median outwards (by 0.5 m at the ring's corners). An opening is a stretch of the left side,
// binned along x, with no return closer than opening_depth_m, and seen to be free: enough of
// its bins are crossed by rays that returned from beyond the depth (the far walls seen through
// a real opening). Without that second condition a patch of wall that returns nothing (dark
// paint, a dropout: the UTM-30LX reports no echo) would read as an opening to turn into.
// Third, the wall must end at the stretch's near edge: a wall slanted away from the flight
// direction also leaves the strip, but its returns past the edge continue its line.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/common/fixed_vector.h"
#include "target/slam/point2.h"

namespace icam::nav {

// A point in the body frame: x_m forward, y_m left. The SLAM's point type, so that the SLAM
// board senses the walls in the scan buffer the heading and the SLAM used before
// (target/apps/slam_board.h), without a buffer of its own.
using ScanPoint = icam::slam::Point2;

// Parameter table. Distances in metres, body frame (after the optional rotation, see sense()).
struct WallSensingParams {
  float min_range_m = 0.15f;          // range [0, 0.5]: closer returns are the vehicle itself
  // Side walls: points with |x| <= side_half_length_m and min_range < |y| <= side_max_m.
  float side_half_length_m = 1.0f;    // range [0.2, 3]
  float side_max_m = 4.0f;            // range [1, 10]: beyond it there is no wall "beside" us
  uint16_t min_side_points = 8;       // range [1, 200]: fewer → no wall reported
  float side_reference_quantile = 0.25f;  // range [0, 0.5]: where the nearest wall's points are
  float side_band_m = 0.15f;          // range [0.05, 0.5]: points up to this beyond it count
                                      //   (several times the range noise, below a wall's depth)
  // Front: points with |y| <= front_half_width_m and x > min_range; the front_quantile of
  // their x (0.2: a few close strays do not stop us, a real wall does).
  float front_half_width_m = 0.6f;    // range [0.3, 2]: the AR100B is 1 m across
  float front_max_m = 30.0f;          // range [1, 30]: the UTM-30LX's range
  float front_quantile = 0.2f;        // range [0, 0.5]
  uint16_t min_front_points = 3;      // range [1, 100]
  // Opening on the left: bins of opening_bin_m along x in [opening_from_m, opening_to_m];
  // a bin is a wall when it holds a return with min_range < y <= opening_depth_m.
  float opening_depth_m = 3.0f;       // range [1, 10]: > the wall distance flown
  float opening_from_m = -1.0f;       // range [-2, 0]: behind the vehicle (the scan sees ±135°)
  float opening_to_m = 4.0f;          // range [1, 10]
  float opening_bin_m = 0.1f;         // range [0.02, 0.5]
  float opening_min_width_m = 2.5f;   // range [1, 10]: the paper's corridors are >= 4 m wide
  float opening_min_seen_free = 0.3f; // range [0, 1]: fraction of the stretch's bins crossed by
                                      //   rays from beyond the depth; 0 accepts no-echo stretches
  // The near edge must be where the wall ENDS. A wall slanted away from the flight direction
  // (the hall's 25° wall) passes the depth smoothly: its returns beyond the depth lie on the
  // line of its returns before the stretch. A doorway or an open corner has the wall's points
  // stop there; the rays just past the edge land on something else (a room, the far walls).
  // So the strip's returns within opening_edge_fit_m before the stretch are fitted as a line,
  // and the returns beyond the depth whose rays cross the first opening_check_m of the
  // stretch are tested against it: when more than opening_max_continuation of them lie within
  // opening_continuation_tol_m of the line, the stretch is the wall receding, not an opening.
  // Without enough points for either (the edge behind the window, nothing seen past it), the
  // stretch is judged as before.
  float opening_edge_fit_m = 1.0f;          // range [0.2, 3]: wall length fitted before the edge
  uint16_t opening_edge_min_points = 5;     // range [2, 200]: fewer → no line, no test
  float opening_check_m = 1.0f;             // range [0.1, 5]: the stretch's first part tested
  float opening_continuation_tol_m = 0.15f; // range [0.02, 1]: several times the range noise
                                            //   (UTM-30LX ±30 mm, URG-04LX ±1 % of range) plus
                                            //   the line's error extrapolated ~2 m; well below
                                            //   depth − wall distance (a straight wall's returns
                                            //   past the depth are never on its line)
  float opening_max_continuation = 0.5f;    // range [0, 1]: 1 disables the test
};

struct WallReport {
  bool left_valid = false;
  bool right_valid = false;
  bool front_valid = false;   // false: nothing ahead within front_max_m (free)
  float left_m = 0.0f;        // perpendicular distance to the left wall
  float right_m = 0.0f;       // perpendicular distance to the right wall (positive)
  float front_m = 0.0f;       // free distance ahead
  bool opening_left = false;  // a free stretch >= opening_min_width_m on the left
  float opening_start_m = 0.0f;   // body x where that stretch begins (the wall's edge)
  float opening_length_m = 0.0f;  // its length seen (cut at opening_to_m)
};

class WallSensor {
 public:
  // Points kept per sector; a denser sector is thinned evenly (counted in thinned_sectors()).
  static constexpr size_t kSectorCapacity = 256;
  static constexpr size_t kMaxOpeningBins = 128;

  explicit WallSensor(const WallSensingParams& params = {});

  // rotate_rad turns the points counter-clockwise before sensing: pass the body's yaw minus
  // the corridor axis' yaw, and the distances are perpendicular to the corridor's walls even
  // while the vehicle is a few degrees off. Non-finite points are skipped (and counted).
  WallReport sense(const ScanPoint* points, size_t count, float rotate_rad = 0.0f);
  template <size_t N>
  WallReport sense(const FixedVector<ScanPoint, N>& points, float rotate_rad = 0.0f) {
    return sense(points.data(), points.size(), rotate_rad);
  }

  uint32_t thinned_sectors() const { return thinned_sectors_; }
  // Free stretches long and seen free enough that were rejected because the returns past
  // their edge continue the wall before it (a receding slanted wall, not an opening).
  uint32_t receding_walls() const { return receding_walls_; }
  uint32_t rejected_points() const { return rejected_points_; }
  const WallSensingParams& params() const { return params_; }

 private:
  enum class Sector : uint8_t { kLeft, kRight, kFront };
  bool in_sector(Sector s, float x, float y) const;
  // The side distance from the gathered values: median of those near the reference quantile.
  float side_distance(size_t n);
  // Gathers one coordinate of the sector's points into scratch_; returns how many.
  size_t gather(Sector s, const ScanPoint* points, size_t count, float c, float sn);
  void find_opening(const ScanPoint* points, size_t count, float c, float sn, WallReport* out);
  // True when the returns past the edge at edge_x_m continue the wall before it (see the
  // table's opening_edge_* parameters).
  bool wall_continues(const ScanPoint* points, size_t count, float c, float sn, float edge_x_m) const;

  WallSensingParams params_;
  float scratch_[kSectorCapacity] = {};
  uint8_t bins_[kMaxOpeningBins] = {};  // kBinUnknown, or a mask of kBinWall / kBinSeenFree
  uint32_t thinned_sectors_ = 0;
  uint32_t receding_walls_ = 0;
  uint32_t rejected_points_ = 0;
};

}  // namespace icam::nav
