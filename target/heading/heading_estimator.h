// The paper's heading estimator (section 3): the yaw of the vehicle from the angular
// histogram of one laser scan, in a world frame whose axes are the walls' directions.
// The histogram fixes the yaw only modulo 90 degrees; continuity resolves the rest: the
// first scan takes the solution nearest the known initial heading (this fixes the world
// frame: its axes are the walls seen in the first scan), every later scan the solution
// nearest the previous heading, so the yaw unwraps across the 90 degree ambiguity and
// across +-180 degrees.
#pragma once
#include <stdint.h>

#include "target/heading/folded_histogram.h"
#include "target/heading/heading_params.h"
#include "target/heading/scan_rotation.h"
#include "target/slam/point2.h"
#include "target/slam/scan.h"
#include "target/slam/scan_points.h"

namespace icam::heading {

struct HeadingResult {
  // False when the scan did not carry enough wall to measure the heading; yaw_rad then
  // repeats the previous heading (the best prediction without a gyro).
  bool valid = false;
  // Continuous (unwrapped) yaw in the world frame [rad].
  float yaw_rad = 0.0f;
  // Fraction of all counted surface in the winning peak, 0 .. 1: near 1 in a clean room,
  // low with clutter or non-orthogonal walls.
  float quality = 0.0f;
  // Surface weight in the winning peak [m^3] (SurfaceDirection::weight summed).
  float support = 0.0f;
  uint16_t valid_points = 0;     // scan values used (error codes and out-of-range dropped)
  uint16_t directions = 0;       // points whose local surface direction was counted
  uint16_t wall_runs = 0;        // runs of points fitted for the final refinement
  bool scan_truncated = false;   // the scan had more values than the scratch's capacity
  // With params.track_rotation: the turn since the previous scan measured from the two
  // scans' directions (scan_rotation.h), added to the prediction; invalid: the caller's
  // prediction was used as it was.
  bool rotation_valid = false;
  float rotation_rad = 0.0f;
  float rotation_quality = 0.0f;
};

// The caller's buffers for one scan, used only inside update() (free for other use between
// updates): the body-frame points and the local surface direction of each, both of
// points.capacity entries. On the SLAM board the points are the buffer the SLAM and the
// wall sensing use next (target/apps/slam_board.h).
struct HeadingScratch {
  icam::slam::PointScratch points;
  int16_t* directions = nullptr;
};

// Storage for a HeadingScratch of Capacity points.
template <uint16_t Capacity>
struct HeadingStorage : icam::slam::PointStorage<Capacity> {
  int16_t directions[Capacity] = {};
  HeadingScratch scratch() {
    return HeadingScratch{icam::slam::PointStorage<Capacity>::scratch(), directions};
  }
};

class HeadingEstimator {
 public:
  // scratch: the caller's buffers (see HeadingScratch); a scan with more values than they
  // hold is truncated (HeadingResult::scan_truncated).
  explicit HeadingEstimator(HeadingScratch scratch, const HeadingParams& params = HeadingParams{});

  // The known initial orientation of the vehicle in the world frame [rad].
  void reset(float initial_yaw_rad);
  // Continuity from the previous heading.
  HeadingResult update(const icam::slam::Scan& scan) { return update(scan, yaw_rad_); }
  // Continuity from a prediction (the previous heading plus a gyro's or the quadrotor's
  // own yaw change): the solution nearest predicted_yaw_rad is taken, so turns faster than
  // max_yaw_change_rad per scan are followed. Without a valid measurement the prediction
  // is kept. With params.track_rotation the measured turn since the previous scan, searched
  // around the predicted turn, refines the prediction first.
  HeadingResult update(const icam::slam::Scan& scan, float predicted_yaw_rad);

  float yaw_rad() const { return yaw_rad_; }
  const HeadingParams& params() const { return params_; }
  // The histogram of the last update (for tests and telemetry).
  const FoldedHistogram& histogram() const { return histogram_; }

 private:
  HeadingParams params_;
  float yaw_rad_ = 0.0f;
  FoldedHistogram histogram_;
  ScanRotationTracker rotation_;
  icam::slam::ScanPoints points_;  // over the caller's buffer
  // Local surface direction of each point (wall_runs.h), kept for the refinement; the
  // caller's buffer, points_.capacity() entries.
  int16_t* directions_ = nullptr;
};

// A HeadingEstimator with buffers of its own, for use on its own (tests, rig/replay,
// benchmarks): full resolution by default.
template <uint16_t Capacity = icam::slam::kFullScanPoints>
class StandaloneHeadingEstimator : private HeadingStorage<Capacity>, public HeadingEstimator {
 public:
  explicit StandaloneHeadingEstimator(const HeadingParams& params = HeadingParams{})
      : HeadingStorage<Capacity>(), HeadingEstimator(HeadingStorage<Capacity>::scratch(), params) {}
  StandaloneHeadingEstimator(const StandaloneHeadingEstimator&) = delete;
  StandaloneHeadingEstimator& operator=(const StandaloneHeadingEstimator&) = delete;
};

}  // namespace icam::heading
