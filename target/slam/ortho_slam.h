// The orthogonal SLAM of the paper (section 4), one scan at a time:
//   1. heading: passed in (target/heading estimates it from the same scan);
//   2. preprocessing (preprocess.h), 3. clustering (clustering.h),
//   4. split-and-merge (split_merge.h), 5. orthogonal fit (orthogonal_fit.h),
//   6. motion estimate per axis, one step (motion_estimate.h),
//   7. map update and optimisation (line_map.h).
// The pose is estimated on every call (5 Hz, for the controllers); the map is updated only
// when asked (1 Hz, as the paper's SLAM board). No heap: the state and the scratch of one
// step live in the object, bounded by the capacities of slam_params.h, except the scan's
// points, which go into a buffer the caller owns (scan_points.h: the SLAM board shares one
// with the heading and the wall sensing; StandaloneOrthoSlam brings its own).
#pragma once
#include <stdint.h>

#include "target/slam/clustering.h"
#include "target/slam/keyframes.h"
#include "target/slam/line_map.h"
#include "target/slam/loop_closure.h"
#include "target/slam/motion_estimate.h"
#include "target/slam/orthogonal_fit.h"
#include "target/slam/pose2.h"
#include "target/slam/preprocess.h"
#include "target/slam/scan.h"
#include "target/slam/scan_points.h"
#include "target/slam/slam_params.h"
#include "target/slam/split_merge.h"

namespace icam::slam {

// A motion prior from another sensor (a wheeled robot's odometry; on the UAV it would be the
// vehicle's own velocity estimate times dt): the displacement since the last step in the
// SLAM's world frame (the sensor's own change rotated by the heading). It replaces the
// internal prediction (constant velocity or zero motion) on both axes, centres the search
// (motion_prior_error_per_m bounds how wrong it may be), and is the position of an axis the
// scan does not measure.
struct MotionPrior {
  float dx_m = 0.0f;
  float dy_m = 0.0f;
  // An axis the other sensor did not measure (scan_translation.h: a corridor with nothing
  // across it) keeps the internal prediction and search on that axis.
  bool x_valid = true;
  bool y_valid = true;
};

struct StepResult {
  Pose2 pose;
  // Counts of the stages.
  uint16_t valid_points = 0;
  uint16_t dropped_points = 0;
  uint16_t clusters = 0;
  uint16_t lines_extracted = 0;
  uint16_t lines_orthogonal = 0;
  uint16_t lines_off_axis = 0;
  uint16_t matched_x = 0;  // new lines parallel to y agreeing on the x estimate
  uint16_t matched_y = 0;  // new lines parallel to x agreeing on the y estimate
  float support_x_m = 0.0f;
  float support_y_m = 0.0f;
  // Candidates from matched wall ends (lines along the axis), for x and for y.
  uint16_t end_candidates_x = 0;
  uint16_t end_candidates_y = 0;
  // x was measured (by lines parallel to y); false: x is the prediction. Same for y.
  bool x_constrained = false;
  bool y_constrained = false;
  // Map update of this step (only when update_map was true).
  bool map_updated = false;
  uint16_t map_lines = 0;
  uint16_t lines_added = 0;
  uint16_t lines_merged = 0;     // new lines merged into map lines
  uint16_t lines_optimised = 0;  // map lines merged into each other
  uint16_t lines_pruned = 0;     // map lines the scan saw through (confirm_map_at_next_update())
  uint16_t lines_dropped_full = 0;
  bool map_full = false;
  // The yaw passed in was not finite: the scan was not used (the pose is the prediction,
  // its yaw the previous one).
  bool yaw_rejected = false;
  // A stage hit its capacity (scan truncated, clusters, lines, candidates or split stack);
  // the step still ran on what fitted.
  bool scratch_full = false;
  // The step was given a motion prior (and it was finite: a non-finite one is ignored and
  // the internal prediction used, prior_rejected).
  bool prior_used = false;
  bool prior_rejected = false;
  // Loop closing (loop_closure.h): a loop detected by the wide search and confirmed this
  // step (loop_x: x corrected, by correction_x_m), or a jump of the motion estimate onto old
  // lines spread back (backcorrected_x). Either moves the pose (already in `pose`), the
  // keyframes after the loop's anchor and the map lines anchored there (lines_backcorrected);
  // map_corrected: the map changed on a step without a map update.
  bool loop_x = false;
  bool loop_y = false;
  bool backcorrected_x = false;
  bool backcorrected_y = false;
  float correction_x_m = 0.0f;
  float correction_y_m = 0.0f;
  uint16_t lines_backcorrected = 0;
  bool map_corrected = false;
  // The wide search's outcome per axis at this map update (found: it passed every test
  // but persistence; diagnostics for the rig).
  LoopMatch loop_match_x;
  LoopMatch loop_match_y;
};

class OrthoSlam {
 public:
  // points: the caller's buffer for one scan's points, used only inside step() (free for
  // other use between steps); a scan with more values than its capacity is truncated
  // (StepResult::scratch_full).
  explicit OrthoSlam(PointScratch points, const SlamParams& params = SlamParams{});

  // Empties the map; the world frame is the one start is given in.
  void reset(Pose2 start);
  // One scan taken at yaw_rad (the heading estimator's output, world frame).
  StepResult step(const Scan& scan, float yaw_rad, uint32_t now_ms, bool update_map);
  // The same with a motion prior since the last step (MotionPrior). The first step after
  // reset() is at the start pose and ignores it.
  StepResult step(const Scan& scan, float yaw_rad, uint32_t now_ms, bool update_map,
                  const MotionPrior& prior);

  // The next map update also removes the map lines its scan sees through (see_through.h;
  // StepResult::lines_pruned): the SLAM board calls it at flight altitude, so what the
  // laser saw only from the ground (clutter below the flight altitude) goes while the walls
  // keep what the ground scans measured. The pose is untouched.
  void confirm_map_at_next_update() { confirm_next_update_ = true; }

  const Pose2& pose() const { return pose_; }
  // Velocity estimate [m/s] (the constant-velocity prediction uses it).
  float velocity_x_mps() const { return vx_mps_; }
  float velocity_y_mps() const { return vy_mps_; }
  const LineMap& map() const { return map_; }
  // The keyframes (one per map update), corrected by every loop closure since.
  const KeyframeChain& keyframes() const { return keyframes_; }
  // Loops closed by the wide search, and jumps spread back, since reset().
  uint32_t loops_closed() const { return loops_closed_; }
  uint32_t backcorrections() const { return backcorrections_; }
  const SlamParams& params() const { return params_; }
  // The axis-parallel lines of the last scan (vehicle-centred, world orientation).
  const OrthoLines& scan_lines() const { return ortho_; }

 private:
  // Both step()s: prior null is the internal prediction.
  StepResult run_step(const Scan& scan, float yaw_rad, uint32_t now_ms, bool update_map,
                      const MotionPrior* prior);
  // A measurement that jumps from its prediction by backcorrect_min_jump_m or more onto map
  // lines at least loop_min_age_keyframes old: the correction to spread back (now_var_m2
  // left to the caller).
  bool jump_onto_old_lines(Axis line_axis, float measured_m, float predicted_m, float along_m,
                           AxisCorrection& out) const;

  SlamParams params_;
  Pose2 pose_;
  float vx_mps_ = 0.0f;
  float vy_mps_ = 0.0f;
  uint32_t last_ms_ = 0;
  bool has_last_ = false;
  bool confirm_next_update_ = false;  // confirm_map_at_next_update()
  // Time each axis has gone without a measurement [s] (widens its search bound).
  float unmeasured_x_s_ = 0.0f;
  float unmeasured_y_s_ = 0.0f;
  // Where each axis was last measured (or the start): an axis measured again after a
  // stretch without measurement learns its velocity from the whole stretch, not one step.
  float measured_x_m_ = 0.0f;
  float measured_y_m_ = 0.0f;

  // Cumulative variance of each axis along the trajectory [m^2] (keyframes.h).
  float var_x_m2_ = 0.0f;
  float var_y_m2_ = 0.0f;
  KeyframeChain keyframes_;
  // The newest keyframe at which each axis was measured (not dead-reckoned).
  uint32_t measured_seq_x_ = 0;
  uint32_t measured_seq_y_ = 0;
  // Where each axis was last put on the old map (loop_closure.h ChainPins).
  ChainPins pins_;
  LoopTracker loop_x_;
  LoopTracker loop_y_;
  uint32_t loops_closed_ = 0;
  uint32_t backcorrections_ = 0;

  ScanPoints points_;  // over the caller's buffer
  Clusters clusters_;
  ScanLines lines_;
  OrthoLines ortho_;
  Candidates candidates_;
  LineMap map_;
};

// An OrthoSlam with a points buffer of its own, for use on its own (tests, rig/replay,
// benchmarks): full resolution by default.
template <uint16_t Capacity = kFullScanPoints>
class StandaloneOrthoSlam : private PointStorage<Capacity>, public OrthoSlam {
 public:
  explicit StandaloneOrthoSlam(const SlamParams& params = SlamParams{})
      : PointStorage<Capacity>(), OrthoSlam(PointStorage<Capacity>::scratch(), params) {}
  StandaloneOrthoSlam(const StandaloneOrthoSlam&) = delete;
  StandaloneOrthoSlam& operator=(const StandaloneOrthoSlam&) = delete;
};

}  // namespace icam::slam
