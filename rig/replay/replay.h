// The offline replay: a CARMEN log's FLASER scans fed straight to the firmware's SLAM core
// (target/heading HeadingEstimator + target/slam OrthoSlam), one scan per step, as the SLAM
// board would receive them from its SCIP client.
//
// - Geometry: beam i of n at -90° + i·180°/(n-1) (BeamSpacing::kFullSpan, the `from-bag`
//   files and the 361-beam CSAIL log) or -90° + i·180°/n (kClassicCarmen, what classic CARMEN
//   readers assume). Ranges in metres become millimetres; values at or beyond no_return_m
//   (the SICK's "nothing within reach": 50.00 m in ACES, 81.91 m in CSAIL) and anything that
//   does not fit the firmware's uint16 millimetres become the error code 0 (no return).
// - Heading from the scans only: the first scan's dominant wall direction fixes the world
//   frame (the first scan's frame rotated onto the building's axes), every later scan is
//   tracked from the previous heading. With use_odometry the heading estimator's prediction
//   is the previous heading plus the logged odometry's yaw change since the last scan (its
//   documented "prediction" input), and the odometry's move since the last scan, rotated into
//   the SLAM's world frame by the heading, is OrthoSlam::step's motion prior (both axes
//   predicted by it; an axis the scan does not measure keeps it).
// - Clock: the scans' ipc_timestamp, relative to the first scan. A log whose clock runs
//   backwards or jumps (the Radish corrected logs: 4.29497e+09 after four scans) is replayed on
//   a nominal period instead, and the report says so.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rig/replay/carmen_log.h"
#include "rig/replay/se2.h"
#include "target/heading/heading_params.h"
#include "target/slam/map_line.h"
#include "target/slam/scan.h"
#include "target/slam/scan_icp.h"
#include "target/slam/scan_translation.h"
#include "target/slam/slam_params.h"

namespace rig::replay {

enum class BeamSpacing {
  kFullSpan,        // 180°/(n-1): the first and last beams at -90° and +90°
  kClassicCarmen,   // 180°/n
};

struct ReplayOptions {
  BeamSpacing spacing = BeamSpacing::kFullSpan;
  double fov_rad = M_PI;          // the scanner's field of view [rad] (SICK LMS: 180°)
  double no_return_m = 49.9;      // ranges at or beyond are "no return" [m], 1 .. 80
  double min_range_m = 0.02;      // ranges below are error codes [m]
  // The logged odometry as the motion prior: its yaw change is the heading estimator's
  // prediction, and (odometry_position_prior) its move, rotated into the SLAM's world frame
  // by the heading, is OrthoSlam::step's motion prior (MotionPrior).
  bool use_odometry = false;
  bool odometry_position_prior = true;  // false: the heading prior only (the earlier --odometry)
  // The odometry's yaw change is a vehicle-motion prediction (HeadingEstimator's
  // PredictionSource::kVehicleMotion, as the SLAM board declares the IMU's): a peak beyond
  // the track window is a slanted wall, not the axes, until the drift bound and the
  // confirmation allow it. false: kContinuity, a peak up to max_yaw_change_rad away is
  // taken at once: on MIT CSAIL (walls at many angles) the heading then re-locked onto
  // other wall families (rot error 15.5 deg, 4.59 m; with this 2.8 deg, 1.50 m).
  bool odometry_heading_as_motion = true;
  // Without odometry the heading prediction is the previous heading plus a yaw rate learnt
  // from the scans' own headings (the rig-side stand-in for the UAV's gyro-free constant-rate
  // prediction): a wheeled robot turning on the spot at 40°/s moves 8° per scan, and scans in
  // a turn often carry too little wall to measure, so a frozen heading falls behind by more
  // than the 45° that continuity can resolve. Low-pass gain per valid scan, 0 .. 1 (0: the
  // previous heading is the prediction, as the firmware's update(scan) does).
  double heading_rate_gain = 0.0;
  // The learnt rate decays by this factor per scan without a valid heading, 0 .. 1.
  double heading_rate_decay = 1.0;
  // The learnt rate is extrapolated over at most this much of the time since the last scan
  // [s], 0 .. inf: over a gap in the data (ACES: 3 s in the middle of a turn) a rate from
  // the scans before it predicts a turn far larger than the robot made, and the heading
  // locks onto the wrong quarter.
  double heading_rate_horizon_s = std::numeric_limits<double>::infinity();
  // Without odometry: the turn since the previous scan from the two scans' surface
  // directions (HeadingParams::track_rotation, target/heading scan_rotation.h) refines the
  // prediction. Never with use_odometry (its yaw change is the better prediction).
  bool track_rotation = false;
  // Without odometry: the displacement since the previous scan from the two scans
  // (target/slam scan_translation.h, laser odometry) is OrthoSlam::step's motion prior on
  // each axis it measures.
  bool scan_odometry = false;
  icam::slam::ScanTranslationParams scan_translation;
  // Which laser odometry (`scan_odometry.method`): the per-axis histograms
  // (scan_translation.h) or point-to-line ICP against a keyframe (scan_icp.h).
  enum class ScanOdometryMethod { kHistogram = 0, kIcp = 1 };
  ScanOdometryMethod scan_odometry_method = ScanOdometryMethod::kHistogram;
  icam::slam::ScanIcpParams scan_icp;
  // ICP starts from the histograms' displacement on each axis they measured
  // (`scan_icp.histogram_guess`, ScanIcpTracker::measure's guess).
  bool scan_icp_histogram_guess = true;
  // ICP's rotation in the heading (`scan_icp.heading`): ICP runs right after the heading
  // estimator, and its rotation refinement against the keyframe gives the yaw chained from
  // keyframe to keyframe (each keyframe turned to the yaw used at its scan:
  // ScanIcpTracker::turn_keyframe); a wall peak's measurement pulls it towards itself by
  // `scan_icp.heading_gain` (0 .. 1; 1: the measurement as it is), and without a peak the
  // chained yaw stands alone: the turn measured between scans (track_rotation) is noisy in
  // sparse scenes and random-walks while the vehicle stands (ACES scans 6120-6320, 30 s:
  // 10-20 degrees). ICP then starts from both the chained yaw and that turn's, beyond its
  // +-3 degree refinement, and keeps the better match. Off: the heading estimator's yaw.
  bool scan_icp_heading = false;
  double scan_icp_heading_gain = 1.0;
  // With `--odometry --odometry-heading-only`, the laser odometry is the position prior
  // (`scan_odometry.with_odometry_heading`; off: the heading prior alone, as the board has it
  // through the wire): the odometry's yaw change stands in for a gyro, so this is the UAV's
  // sensor set, the IMU's yaw and the laser. It measures what the scans' own heading costs.
  bool scan_odometry_with_odometry_heading = false;
  // The map is updated when at least this much log time has passed since its last update
  // [s], 0 .. 5 (0: every scan). The paper's SLAM board: 1 Hz.
  double map_period_s = 1.0;
  // Period of the nominal clock for logs whose clock is unusable [s]; when set, it is used
  // even when the log's clock looks fine.
  std::optional<double> forced_scan_period_s;
  double nominal_scan_period_s = 1.0;
  double max_clock_step_s = 60.0;  // a larger step (or any backwards one) makes the clock unusable
  icam::slam::SlamParams slam;
  icam::heading::HeadingParams heading;
  // The first scan's heading is searched over the whole 90° (any rotation of the building
  // axes); the scans after it need a dominant wall direction with this much support.
  icam::heading::HeadingParams initial_heading = wide_search(icam::heading::HeadingParams{});
  // Scans are skipped until one gives a heading; at most this many [scans].
  std::size_t max_start_scans = 50;

  static icam::heading::HeadingParams wide_search(icam::heading::HeadingParams p) {
    p.max_yaw_change_rad = static_cast<float>(M_PI / 4.0);
    p.track_window_rad = static_cast<float>(M_PI / 4.0);
    return p;
  }
};

struct ScanEstimate {
  std::size_t scan = 0;   // index into the log's scans
  double t_s = 0.0;       // the scan's ipc_timestamp as logged
  uint32_t stamp_ms = 0;  // what the SLAM was given
  Se2 pose;               // world frame (the first scan's frame on the building's axes), as estimated then
  // The same after every loop closure's back-correction (target/slam loop_closure.h): the
  // SLAM's final keyframe chain, interpolated in time between the keyframes around the scan
  // (offline only; through the wire the board sends no keyframes: equal to pose).
  Se2 corrected_pose;
  bool heading_valid = false;
  bool x_constrained = false;
  bool y_constrained = false;
  bool map_updated = false;
};

struct ReplayResult {
  std::vector<ScanEstimate> estimates;  // one per scan from the start scan on
  std::vector<icam::slam::MapLine> map; // the final map (world frame)
  std::size_t scans = 0;                // in the log
  std::size_t start_scan = 0;           // the first scan with a heading (those before: no estimate)
  double initial_yaw_rad = 0.0;         // the first scan's rotation onto the building axes
  bool started = false;                 // no scan within max_start_scans gave a heading
  bool nominal_clock = false;
  double scan_period_s = 0.0;           // the nominal period when nominal_clock
  std::size_t slam_steps = 0;
  std::size_t heading_valid = 0;
  std::size_t x_constrained = 0;
  std::size_t y_constrained = 0;
  std::size_t map_updates = 0;
  std::size_t scratch_full = 0;
  std::size_t lines_dropped_full = 0;
  bool map_full = false;
  std::size_t beams = 0;
  std::size_t beams_no_return = 0;  // at or beyond no_return_m, or below min_range_m
  std::size_t scan_odometry_x = 0;  // scans whose displacement along x the scans measured
  std::size_t scan_odometry_y = 0;
  std::size_t scan_odometry_coasted_x = 0;  // of those, from the last measured velocity (coast_s)
  std::size_t scan_odometry_coasted_y = 0;
  // ICP (scan_odometry.method=1): keyframes taken, scans with too few matches, axis readings
  // refused beyond the speed bound.
  std::size_t scan_icp_keyframes = 0;
  std::size_t scan_icp_too_few_matches = 0;
  std::size_t scan_icp_beyond_bound = 0;
  std::size_t scans_truncated = 0;  // more beams than the firmware's capacity (the rest dropped)
  // Loop closing (target/slam loop_closure.h): loops closed by the wide search, jumps onto
  // old lines spread back, map lines moved, times the keyframe chain was full and thinned.
  bool corrected = false;           // estimates' corrected_pose is the back-corrected trajectory
  std::size_t loops_closed = 0;
  std::size_t backcorrections = 0;
  std::size_t lines_backcorrected = 0;
  std::size_t keyframes = 0;
  std::size_t keyframes_thinned = 0;
  double run_time_s = 0.0;          // wall clock of the SLAM loop
  double step_us_max = 0.0;
};

// Sets one SLAM or heading parameter by its field name ("slam.max_range_used_m",
// "heading.min_quality", ...; angles in degrees for *_rad fields, named *_deg here:
// "heading.max_yaw_change_deg"). Throws std::invalid_argument naming an unknown field.
void set_param(ReplayOptions& options, const std::string& name, double value);
// The names set_param knows.
std::vector<std::string> param_names();
// Offline-only parameters, not passed to the board through the wire: the board has its own
// map period and heading prediction (the vehicle's yaw), no learnt yaw rate and no scan
// odometry. The measured turn between scans is two switches: "track_rotation" is the
// offline replay's (it stands down with odometry), "heading.track_rotation" the board's
// (HeadingParams::track_rotation, off as on the UAV unless given: through the wire on ACES it
// moved 1.241 -> 1.161 m but rot 5.33 -> 6.47 deg, rig/replay/README.md); offline it is
// overridden by "track_rotation". The heading.rotation_* parameters reach both.
bool replay_only_param(const std::string& name);

// The options this replay uses on the real logs by default (README: how they were chosen).
ReplayOptions real_log_options();

ReplayResult replay_offline(const CarmenLog& log, const ReplayOptions& options);

// The replay's clock: each scan's time [s] from the first scan, the log's ipc_timestamp, or
// the nominal period when the log's clock is unusable (or a period is forced).
struct ScanClock {
  std::vector<double> t_s;  // per scan
  bool nominal = false;
  double period_s = 0.0;    // the nominal period (when nominal)
};
ScanClock scan_clock(const CarmenLog& log, const ReplayOptions& options);

// The start: the first scan (within max_start_scans) whose walls give the building's axes,
// searched over the whole 90° (initial_heading), and that rotation. nullopt: none did.
struct ReplayStart {
  std::size_t scan = 0;
  double yaw_rad = 0.0;
};
std::optional<ReplayStart> find_start(const CarmenLog& log, const ReplayOptions& options);

// A logged scan as the firmware's Scan (the offline replay's conversion: ranges to mm, no
// returns to the error code 0, the beam geometry). The buffer owns the ranges.
struct ConvertedScan {
  std::vector<uint16_t> range_mm;
  icam::slam::Scan scan;
  std::size_t no_return = 0;
  bool truncated = false;
};
void convert_scan(const LaserMessage& m, const ReplayOptions& options, ConvertedScan& out);
// The angle of beam 0 and the angle between beams [rad] for a scan of n beams.
double beam_first_angle_rad(const ReplayOptions& options);
double beam_step_rad(std::size_t beams, const ReplayOptions& options);

// The current value of a parameter set_param knows (in its units: degrees for *_deg).
double get_param(const ReplayOptions& options, const std::string& name);

}  // namespace rig::replay
