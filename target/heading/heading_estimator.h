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
  // A peak beyond track_window_rad of a vehicle-motion prediction, within the drift bound,
  // was acceptable but not taken (not yet seen on far_peak_confirm_scans scans): the
  // prediction is kept and valid is false.
  bool far_peak_held = false;
  // Consecutive scans the held far peak has agreed with itself (0 when none is held).
  uint8_t far_peak_scans = 0;
  // The heading was measured from a learned slanted wall (no axis near the prediction).
  bool from_slanted_wall = false;
  // With params.track_rotation: the turn since the previous scan measured from the two
  // scans' directions (scan_rotation.h), added to the prediction; invalid: the caller's
  // prediction was used as it was.
  bool rotation_valid = false;
  float rotation_rad = 0.0f;
  float rotation_quality = 0.0f;
};

// A slanted wall's direction in the folded histogram, relative to the axes' peak.
struct SlantedDirection {
  float offset_rad = 0.0f;  // in (0, pi/2): the wall's peak minus the axes' peak, folded
  float weight = 0.0f;      // support summed over the sightings (the mean's weight)
  uint16_t sightings = 0;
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
  // is kept. source says what the prediction is worth: kVehicleMotion (the vehicle's own
  // measured yaw change) trusts it and holds a peak beyond track_window_rad to the drift
  // bound and the confirmation (HeadingParams, "a prediction from the vehicle's own motion").
  // With params.track_rotation the measured turn since the previous scan, searched around
  // the predicted turn, refines the prediction first.
  HeadingResult update(const icam::slam::Scan& scan, float predicted_yaw_rad,
                       PredictionSource source = PredictionSource::kContinuity);

  float yaw_rad() const { return yaw_rad_; }
  const HeadingParams& params() const { return params_; }
  // The histogram of the last update (for tests and telemetry).
  const FoldedHistogram& histogram() const { return histogram_; }
  // The slanted walls' directions learned so far (HeadingParams::learn_slanted_walls).
  const SlantedDirection* slanted_directions() const { return slanted_; }
  uint8_t slanted_direction_count() const { return slanted_count_; }

 private:
  // Whether a peak found with a vehicle-motion prediction may be taken now: within the track
  // window, or within reach_rad (the drift bound) and confirmed (updates the far candidate).
  bool far_peak_allowed(const HistogramPeak& peak, float previous_folded_rad, float reach_rad,
                        HeadingResult& result);

  // Learns a second, slanted peak beside the axes measured at axes_folded_rad.
  void learn_slanted(float axes_folded_rad, float total_weight);
  // The axes' folded angle from a learned slanted wall's peak near the prediction, or false.
  bool measure_from_slanted(float previous_folded_rad, float total_weight, float& axes_folded_rad,
                            HistogramPeak& used);

  HeadingParams params_;
  float yaw_rad_ = 0.0f;
  SlantedDirection slanted_[kMaxSlantedDirections] = {};
  uint8_t slanted_count_ = 0;
  // Stamp of the last measurement (or of the first scan after reset(): the initial heading
  // is known) [ms], for the drift bound of a vehicle-motion prediction.
  uint32_t measured_stamp_ms_ = 0;
  bool have_measured_stamp_ = false;
  // The far candidate: its offset from the prediction [rad] and the scans it has agreed.
  float far_offset_rad_ = 0.0f;
  uint8_t far_scans_ = 0;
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
