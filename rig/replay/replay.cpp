#include "rig/replay/replay.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "target/heading/heading_estimator.h"
#include "target/slam/ortho_slam.h"

namespace rig::replay {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;
constexpr uint16_t kNoReturn = 0;  // the firmware's error code (below range_min_mm)

// The log's clock is usable when it never runs backwards and never jumps.
bool clock_usable(const CarmenLog& log, double max_step_s) {
  for (std::size_t i = 1; i < log.scans.size(); ++i) {
    const double dt = log.scans[i].ipc_timestamp_s - log.scans[i - 1].ipc_timestamp_s;
    if (!(dt >= 0.0) || dt > max_step_s) return false;
  }
  return true;
}

// The odometry's move from `from` to `to` as a displacement in the SLAM's world frame: the
// move in the robot's frame at `from` (odometry frames drift, the robot's own does not)
// rotated by the SLAM's heading at that scan.
icam::slam::MotionPrior odometry_prior(const LogPose& from, const LogPose& to, float world_yaw_rad) {
  const double dx = to.x_m - from.x_m;
  const double dy = to.y_m - from.y_m;
  const double c0 = std::cos(from.theta_rad), s0 = std::sin(from.theta_rad);
  const double fwd_m = c0 * dx + s0 * dy;    // along the robot's x at `from`
  const double left_m = -s0 * dx + c0 * dy;  // along its y
  const double c = std::cos(world_yaw_rad), s = std::sin(world_yaw_rad);
  return icam::slam::MotionPrior{static_cast<float>(c * fwd_m - s * left_m),
                                 static_cast<float>(s * fwd_m + c * left_m)};
}

// ScanIcpParams by name ("scan_icp.NAME"; *_rad fields as *_deg, in degrees).
struct IcpEntry {
  const char* name;
  float* (*field)(icam::slam::ScanIcpParams&);
  uint16_t* (*count)(icam::slam::ScanIcpParams&);
  uint8_t* (*small)(icam::slam::ScanIcpParams&);
  bool degrees;
};
#define ICAM_ICP_F(f) {"scan_icp." #f, [](icam::slam::ScanIcpParams& p) { return &p.f; }, nullptr, nullptr, false}
#define ICAM_ICP_DEG(n, f) {"scan_icp." n, [](icam::slam::ScanIcpParams& p) { return &p.f; }, nullptr, nullptr, true}
#define ICAM_ICP_N(f) {"scan_icp." #f, nullptr, [](icam::slam::ScanIcpParams& p) { return &p.f; }, nullptr, false}
#define ICAM_ICP_U8(f) {"scan_icp." #f, nullptr, nullptr, [](icam::slam::ScanIcpParams& p) { return &p.f; }, false}
const IcpEntry kIcpParams[] = {
    ICAM_ICP_F(max_range_m), ICAM_ICP_U8(normal_beams), ICAM_ICP_F(neighbour_gap_m),
    ICAM_ICP_DEG("grazing_incidence_deg", grazing_incidence_rad), ICAM_ICP_F(max_line_rms_m), ICAM_ICP_F(ray_weight), ICAM_ICP_DEG("ray_max_incidence_deg", ray_max_incidence_rad),
    ICAM_ICP_U8(search_beams), ICAM_ICP_F(gate_start_m), ICAM_ICP_F(gate_end_m), ICAM_ICP_F(gate_shrink),
    ICAM_ICP_F(max_pair_m), ICAM_ICP_DEG("max_normal_angle_deg", max_normal_angle_rad), ICAM_ICP_F(robust_scale_m),
    ICAM_ICP_U8(max_iterations), ICAM_ICP_F(translation_prior_points), ICAM_ICP_F(rotation_prior_points_per_rad2),
    ICAM_ICP_DEG("max_rotation_deg", max_rotation_rad), ICAM_ICP_F(min_axis_information), ICAM_ICP_N(min_matches),
    ICAM_ICP_F(min_match_share), ICAM_ICP_F(max_speed_mps), ICAM_ICP_F(search_margin_m),
    ICAM_ICP_F(keyframe_distance_m), ICAM_ICP_DEG("keyframe_turn_deg", keyframe_turn_rad),
    ICAM_ICP_F(keyframe_match_share), ICAM_ICP_F(coast_s), ICAM_ICP_F(velocity_gain),
};

struct ParamEntry {
  const char* name;
  float* (*slam_field)(icam::slam::SlamParams&);
  float* (*heading_field)(icam::heading::HeadingParams&);
  uint16_t* (*slam_count)(icam::slam::SlamParams&);
  bool degrees;
};

#define ICAM_SLAM_F(f) {"slam." #f, [](icam::slam::SlamParams& p) { return &p.f; }, nullptr, nullptr, false}
#define ICAM_SLAM_N(f) {"slam." #f, nullptr, nullptr, [](icam::slam::SlamParams& p) { return &p.f; }, false}
#define ICAM_SLAM_DEG(n, f) {"slam." n, [](icam::slam::SlamParams& p) { return &p.f; }, nullptr, nullptr, true}
#define ICAM_HEAD_F(f) {"heading." #f, nullptr, [](icam::heading::HeadingParams& p) { return &p.f; }, nullptr, false}
#define ICAM_HEAD_DEG(n, f) {"heading." n, nullptr, [](icam::heading::HeadingParams& p) { return &p.f; }, nullptr, true}
const ParamEntry kParams[] = {
    ICAM_SLAM_F(max_range_used_m), ICAM_SLAM_F(cluster_gap_m), ICAM_SLAM_N(cluster_min_points),
    ICAM_SLAM_F(split_threshold_m), ICAM_SLAM_F(merge_threshold_m), ICAM_SLAM_N(line_min_points),
    ICAM_SLAM_F(line_min_length_m), ICAM_SLAM_F(max_speed_mps), ICAM_SLAM_F(match_margin_m),
    ICAM_SLAM_F(unmeasured_growth_mps), ICAM_SLAM_F(max_search_m), ICAM_SLAM_F(match_min_overlap_m),
    ICAM_SLAM_F(mode_window_m), ICAM_SLAM_F(min_support_m), ICAM_SLAM_F(min_support_unambiguous_m), ICAM_SLAM_F(velocity_gain),
    ICAM_SLAM_F(map_merge_offset_m), ICAM_SLAM_F(map_merge_gap_m), ICAM_SLAM_F(max_beam_offset_error_m),
    ICAM_SLAM_DEG("breakpoint_incidence_deg", breakpoint_incidence_rad), ICAM_SLAM_DEG("min_incidence_deg", min_incidence_rad),
    ICAM_SLAM_F(end_weight_m), ICAM_SLAM_F(motion_prior_error_per_m),
    ICAM_SLAM_F(keyframe_measured_growth_mps), ICAM_SLAM_N(loop_min_age_keyframes), ICAM_SLAM_F(loop_search_m),
    ICAM_SLAM_F(loop_min_support_m), ICAM_SLAM_N(loop_min_lines), ICAM_SLAM_F(loop_max_rival_ratio),
    ICAM_SLAM_F(loop_min_correction_m), ICAM_SLAM_F(loop_persist_tolerance_m), ICAM_SLAM_F(backcorrect_min_jump_m),
    ICAM_SLAM_F(loop_max_drift_sigmas),
    ICAM_HEAD_F(fit_radius_m), ICAM_HEAD_F(surface_gap_m), ICAM_HEAD_F(fit_min_linearity),
    ICAM_HEAD_F(min_support), ICAM_HEAD_F(min_quality),
    ICAM_HEAD_DEG("max_yaw_change_deg", max_yaw_change_rad), ICAM_HEAD_DEG("track_window_deg", track_window_rad),
    ICAM_HEAD_DEG("refine_half_width_deg", refine_half_width_rad),
    ICAM_HEAD_DEG("run_max_deviation_deg", run_max_deviation_rad),
    ICAM_HEAD_DEG("rotation_search_deg", rotation_search_rad), ICAM_HEAD_F(rotation_min_weight),
    ICAM_HEAD_F(rotation_min_quality),
};
#undef ICAM_SLAM_F
#undef ICAM_SLAM_N
#undef ICAM_HEAD_F
#undef ICAM_HEAD_DEG

}  // namespace

double beam_first_angle_rad(const ReplayOptions& o) { return -o.fov_rad / 2.0; }

double beam_step_rad(std::size_t n, const ReplayOptions& o) {
  const double divisions = o.spacing == BeamSpacing::kFullSpan ? static_cast<double>(n > 1 ? n - 1 : 1)
                                                               : static_cast<double>(n);
  return o.fov_rad / divisions;
}

void convert_scan(const LaserMessage& m, const ReplayOptions& o, ConvertedScan& b) {
  const std::size_t n = m.ranges_m.size();
  const std::size_t kept = std::min<std::size_t>(n, icam::slam::kFullScanPoints);  // the estimators' own capacity
  b.truncated = kept < n;
  b.no_return = 0;
  b.range_mm.resize(kept);
  for (std::size_t i = 0; i < kept; ++i) {
    const double v = m.ranges_m[i];
    const double mm = std::round(v * kMillimetresPerMetre);
    const bool no_return = v >= o.no_return_m || v < o.min_range_m ||
                           mm > static_cast<double>(std::numeric_limits<uint16_t>::max());
    b.range_mm[i] = no_return ? kNoReturn : static_cast<uint16_t>(mm);
    if (no_return) ++b.no_return;
  }
  b.scan.range_mm = b.range_mm.data();
  b.scan.count = static_cast<uint16_t>(kept);
  b.scan.angle_first_rad = static_cast<float>(beam_first_angle_rad(o));
  b.scan.angle_step_rad = static_cast<float>(beam_step_rad(n, o));
  b.scan.range_min_mm = static_cast<uint16_t>(std::max(1.0, std::round(o.min_range_m * kMillimetresPerMetre)));
  b.scan.range_max_mm = static_cast<uint16_t>(
      std::min(65535.0, std::round(o.no_return_m * kMillimetresPerMetre)));
}

void set_param(ReplayOptions& o, const std::string& name, double value) {
  if (name == "heading_rate_gain") {
    o.heading_rate_gain = value;
    return;
  }
  if (name == "heading_rate_decay") {
    o.heading_rate_decay = value;
    return;
  }
  if (name == "track_rotation") {
    o.track_rotation = value != 0.0;
    return;
  }
  if (name == "heading.track_rotation") {
    o.heading.track_rotation = value != 0.0;
    return;
  }
  if (name == "odometry_heading_as_motion") {
    o.odometry_heading_as_motion = value != 0.0;
    return;
  }
  if (name == "scan_odometry") {
    o.scan_odometry = value != 0.0;
    return;
  }
  if (name == "scan_odometry.min_quality") {
    o.scan_translation.min_quality = static_cast<float>(value);
    return;
  }
  if (name == "scan_odometry.max_speed_mps") {
    o.scan_translation.max_speed_mps = static_cast<float>(value);
    return;
  }
  if (name == "scan_odometry.peak_flank_m") {
    o.scan_translation.peak_flank_m = static_cast<float>(value);
    return;
  }
  if (name == "scan_odometry.min_points") {
    o.scan_translation.min_points = static_cast<uint16_t>(std::clamp(value, 0.0, 65535.0));
    return;
  }
  if (name == "scan_odometry.grazing_incidence_deg") {
    o.scan_translation.grazing_incidence_rad = static_cast<float>(value * M_PI / 180.0);
    return;
  }
  if (name == "scan_odometry.neighbour_points") {
    o.scan_translation.neighbour_points = static_cast<uint8_t>(std::clamp(value, 1.0, 5.0));
    return;
  }
  if (name == "scan_odometry.count_isolated") {
    o.scan_translation.count_isolated = value != 0.0;
    return;
  }
  if (name == "scan_odometry.coast_s") {
    o.scan_translation.coast_s = static_cast<float>(value);
    return;
  }
  if (name == "scan_odometry.collinear_ratio") {
    o.scan_translation.collinear_ratio = static_cast<float>(value);
    return;
  }
  if (name == "scan_odometry.peak_ratio") {
    o.scan_translation.peak_ratio = static_cast<float>(value);
    return;
  }
  if (name == "scan_odometry.bin_width_m") {
    o.scan_translation.bin_width_m = static_cast<float>(value);
    return;
  }
  if (name == "scan_odometry.min_facing_deg") {
    o.scan_translation.min_facing_rad = static_cast<float>(value * M_PI / 180.0);
    return;
  }
  if (name == "scan_odometry.max_range_m") {
    o.scan_translation.max_range_m = static_cast<float>(value);
    return;
  }
  if (name == "scan_odometry.method") {
    if (value != 0.0 && value != 1.0)
      throw std::invalid_argument("scan_odometry.method: 0 (histograms) or 1 (ICP), not " + std::to_string(value));
    o.scan_odometry_method = value == 0.0 ? ReplayOptions::ScanOdometryMethod::kHistogram
                                          : ReplayOptions::ScanOdometryMethod::kIcp;
    return;
  }
  if (name == "scan_icp.histogram_guess") {
    o.scan_icp_histogram_guess = value != 0.0;
    return;
  }
  if (name == "scan_icp.heading") {
    o.scan_icp_heading = value != 0.0;
    return;
  }
  if (name == "scan_icp.heading_gain") {
    if (!(value >= 0.0 && value <= 1.0))
      throw std::invalid_argument("scan_icp.heading_gain: 0 .. 1, not " + std::to_string(value));
    o.scan_icp_heading_gain = value;
    return;
  }
  if (name == "scan_odometry.with_odometry_heading") {
    o.scan_odometry_with_odometry_heading = value != 0.0;
    return;
  }
  for (const IcpEntry& e : kIcpParams) {
    if (name != e.name) continue;
    const double v = e.degrees ? value * M_PI / 180.0 : value;
    if (e.field) *e.field(o.scan_icp) = static_cast<float>(v);
    if (e.count) *e.count(o.scan_icp) = static_cast<uint16_t>(std::clamp(v, 0.0, 65535.0));
    if (e.small) *e.small(o.scan_icp) = static_cast<uint8_t>(std::clamp(v, 0.0, 255.0));
    return;
  }
  if (name == "heading_rate_horizon_s") {
    o.heading_rate_horizon_s = value;
    return;
  }
  if (name == "map_period_s") {
    o.map_period_s = value;
    return;
  }
  if (name == "slam.loop_closing") {
    o.slam.loop_closing = value != 0.0;
    return;
  }
  if (name == "slam.loop_both_sides") {
    o.slam.loop_both_sides = value != 0.0;
    return;
  }
  if (name == "slam.loop_ignore_alias_rivals") {
    o.slam.loop_ignore_alias_rivals = value != 0.0;
    return;
  }
  if (name == "slam.loop_pin_at_last_closure") {
    o.slam.loop_pin_at_last_closure = value != 0.0;
    return;
  }
  if (name == "slam.loop_pin_at_old_lines") {
    o.slam.loop_pin_at_old_lines = value != 0.0;
    return;
  }
  if (name == "slam.loop_persist_updates") {
    o.slam.loop_persist_updates = static_cast<uint8_t>(std::clamp(value, 0.0, 255.0));
    return;
  }
  if (name == "prediction") {
    o.slam.prediction = value == 0.0 ? icam::slam::Prediction::kZeroMotion : icam::slam::Prediction::kConstantVelocity;
    return;
  }
  for (const ParamEntry& e : kParams) {
    if (name != e.name) continue;
    const double v = e.degrees ? value * M_PI / 180.0 : value;
    if (e.slam_field) *e.slam_field(o.slam) = static_cast<float>(v);
    if (e.heading_field) *e.heading_field(o.heading) = static_cast<float>(v);
    if (e.slam_count) *e.slam_count(o.slam) = static_cast<uint16_t>(std::clamp(v, 0.0, 65535.0));
    return;
  }
  throw std::invalid_argument("unknown parameter '" + name + "' (known: slam.*, heading.*; see --help)");
}

double get_param(const ReplayOptions& o, const std::string& name) {
  if (name == "heading_rate_gain") return o.heading_rate_gain;
  if (name == "heading_rate_decay") return o.heading_rate_decay;
  if (name == "map_period_s") return o.map_period_s;
  if (name == "slam.loop_closing") return o.slam.loop_closing ? 1.0 : 0.0;
  if (name == "slam.loop_both_sides") return o.slam.loop_both_sides ? 1.0 : 0.0;
  if (name == "slam.loop_persist_updates") return o.slam.loop_persist_updates;
  if (name == "slam.loop_ignore_alias_rivals") return o.slam.loop_ignore_alias_rivals ? 1.0 : 0.0;
  if (name == "slam.loop_pin_at_last_closure") return o.slam.loop_pin_at_last_closure ? 1.0 : 0.0;
  if (name == "slam.loop_pin_at_old_lines") return o.slam.loop_pin_at_old_lines ? 1.0 : 0.0;
  if (name == "odometry_heading_as_motion") return o.odometry_heading_as_motion ? 1.0 : 0.0;
  if (name == "heading.track_rotation") return o.heading.track_rotation ? 1.0 : 0.0;
  if (name == "prediction") return o.slam.prediction == icam::slam::Prediction::kZeroMotion ? 0.0 : 1.0;
  if (name == "scan_odometry.method") return static_cast<double>(o.scan_odometry_method);
  if (name == "scan_icp.histogram_guess") return o.scan_icp_histogram_guess ? 1.0 : 0.0;
  if (name == "scan_odometry.with_odometry_heading") return o.scan_odometry_with_odometry_heading ? 1.0 : 0.0;
  if (name == "scan_icp.heading") return o.scan_icp_heading ? 1.0 : 0.0;
  if (name == "scan_icp.heading_gain") return o.scan_icp_heading_gain;
  ReplayOptions copy = o;  // the tables' accessors take a mutable struct
  for (const IcpEntry& e : kIcpParams) {
    if (name != e.name) continue;
    double v = 0.0;
    if (e.field) v = *e.field(copy.scan_icp);
    if (e.count) v = *e.count(copy.scan_icp);
    if (e.small) v = *e.small(copy.scan_icp);
    return e.degrees ? v * 180.0 / M_PI : v;
  }  // the table's accessors take a mutable struct
  for (const ParamEntry& e : kParams) {
    if (name != e.name) continue;
    double v = 0.0;
    if (e.slam_field) v = *e.slam_field(copy.slam);
    if (e.heading_field) v = *e.heading_field(copy.heading);
    if (e.slam_count) v = *e.slam_count(copy.slam);
    return e.degrees ? v * 180.0 / M_PI : v;
  }
  throw std::invalid_argument("unknown parameter '" + name + "'");
}

std::vector<std::string> param_names() {
  std::vector<std::string> out{"prediction", "slam.loop_closing", "slam.loop_both_sides", "slam.loop_persist_updates", "slam.loop_ignore_alias_rivals", "slam.loop_pin_at_last_closure", "slam.loop_pin_at_old_lines", "heading_rate_gain", "heading_rate_decay", "map_period_s", "track_rotation",
                                "heading_rate_horizon_s", "scan_odometry", "scan_odometry.min_quality",
                                "scan_odometry.peak_ratio", "scan_odometry.peak_flank_m", "scan_odometry.bin_width_m",
                                "scan_odometry.min_facing_deg", "scan_odometry.max_range_m",
                                "scan_odometry.max_speed_mps", "scan_odometry.min_points",
                                "scan_odometry.grazing_incidence_deg", "scan_odometry.neighbour_points",
                                "scan_odometry.count_isolated", "scan_odometry.coast_s",
                                "scan_odometry.collinear_ratio", "odometry_heading_as_motion",
                                "heading.track_rotation", "scan_odometry.method", "scan_icp.histogram_guess",
                                "scan_odometry.with_odometry_heading", "scan_icp.heading", "scan_icp.heading_gain"};
  for (const IcpEntry& e : kIcpParams) out.push_back(e.name);
  for (const ParamEntry& e : kParams) out.push_back(e.name);
  return out;
}

bool replay_only_param(const std::string& name) {
  static const char* const kReplayOnly[] = {"heading_rate_gain", "heading_rate_decay", "map_period_s",
                                            "heading_rate_horizon_s", "track_rotation", "scan_odometry",
                                            "odometry_heading_as_motion"};
  if (name.rfind("scan_odometry.", 0) == 0 || name.rfind("scan_icp.", 0) == 0) return true;
  return std::find(std::begin(kReplayOnly), std::end(kReplayOnly), name) != std::end(kReplayOnly);
}

ReplayOptions real_log_options() {
  ReplayOptions o;
  // Measured on ACES and MIT CSAIL (README, "Tuning"): with the firmware's defaults the map
  // fills its 512 lines with short clutter lines within the first third of ACES and the rest
  // of the building is never mapped; lines of at least 0.5 m and 10 points, merged across
  // 0.5 m gaps (door frames), keep the whole building in about 250 lines.
  o.slam.line_min_length_m = 0.5f;
  o.slam.line_min_points = 10;
  o.slam.map_merge_gap_m = 0.5f;
  o.slam.map_merge_offset_m = 0.15f;
  // The board's defaults for far walls (25 m of range, the adaptive breakpoint, dropping
  // lines whose offset the 1 deg beam width blurs) were tuned on the UAV missions; on ACES's
  // SICK data they cost (measured 2026-12-13): 1.157 -> 1.301 m without odometry, 0.429 ->
  // 0.689 m with. The real logs keep the 12 m reach and every line.
  o.slam.max_range_used_m = 12.0f;
  o.slam.max_beam_offset_error_m = 1.0f;
  o.slam.min_incidence_rad = 0.0f;
  // The board's unambiguous short-line exception (min_support_unambiguous_m, for the UAV's
  // take-off in a corridor) is left out: with lines of 0.5 m and up it only lets 0.5-0.6 m
  // lines measure, which on ACES (measured 2026-12-13) moved 1.157 -> 1.284 m without
  // odometry (median 0.234 -> 0.227 m) and 0.108 -> 0.102 m with.
  o.slam.min_support_unambiguous_m = o.slam.min_support_m;
  // A wheeled robot stops and turns on the spot: the constant-velocity prediction carries it
  // on through every stop (ACES with odometry heading: 1.48 m -> 0.43 m with zero motion).
  o.slam.prediction = icam::slam::Prediction::kZeroMotion;
  // The heading's constant-rate prediction (ACES without odometry: rot 5.6 -> 3.7 deg).
  o.heading_rate_gain = 0.3;
  o.heading_rate_decay = 0.8;
  // The turn between scans from their own directions (target/heading scan_rotation.h) and a
  // rate prediction that does not run away over gaps in the data (README, "Heading"): ACES
  // without odometry 1.157 -> 0.695 m, rot 3.70 -> 1.37 deg, no 90-degree slips left.
  o.track_rotation = true;
  o.heading_rate_horizon_s = 1.5;
  // Laser odometry (target/slam scan_translation.h) as the motion prior where there is no
  // odometry: the axis a corridor does not measure moves with the scans instead of stopping
  // (ACES without odometry 0.695 -> 0.463 m, median 0.237 -> 0.056 m).
  o.scan_odometry = true;
  // By point-to-line ICP against a keyframe (scan_icp.h), from the histograms' move as a
  // second start (README, "Scan odometry by ICP"): on ACES the per-scan move against the
  // logged odometry 2.8 / 3.3 cm rms (x / y) -> 1.0 / 1.0 cm, relations <= 2 s 0.084 ->
  // 0.052 m, the mean 0.320 -> 0.151 m; CSAIL 2.103 -> 2.061 m; the infinite corridor
  // 78.2 -> 87.6 m.
  o.scan_odometry_method = ReplayOptions::ScanOdometryMethod::kIcp;
  // ICP's rotation in the heading, pulled towards a wall peak by half its difference
  // (README, "The heading from ICP's rotation"): ACES rotational error 1.37 -> 1.08 deg
  // (relations <= 2 s 1.10 -> 0.88 deg), relations <= 2 s 0.049 -> 0.046 m, the mean 0.111 ->
  // 0.079 m with loop closing (gains 1 / 0.5 / 0.3 / 0.2 / 0.1: 0.077 / 0.079 / 0.093 /
  // 0.074 / 0.081 m); CSAIL 2.061 -> 1.992 m; the corridor 87.6 -> 87.7 m.
  o.scan_icp_heading = true;
  o.scan_icp_heading_gain = 0.5;
  // Loop closing with back-correction (target/slam loop_closure.h), on here (off on the
  // board): with the corridor's opposite wall read as an alias, the chain pinned where the
  // pose was put on old lines, and the drift gate, it is a gain with odometry on both logs
  // (ACES 0.108 -> 0.066 m, CSAIL 1.496 -> 0.954 m) and on ACES without (ICP's scan odometry:
  // 0.151 -> 0.111 m, 0.103-0.136 over the neighbouring parameters; CSAIL 2.061 either way).
  // The search is 8 m wide: real logs come back farther off than
  // a board's flight (5 m closes no CSAIL loop; 6-8 m close the same two; README "Loop
  // closing" has the landscape). `--param slam.loop_closing=0` for the SLAM without it.
  o.slam.loop_closing = true;
  o.slam.loop_search_m = 8.0f;
  return o;
}

ScanClock scan_clock(const CarmenLog& log, const ReplayOptions& o) {
  ScanClock c;
  c.nominal = o.forced_scan_period_s.has_value() || !clock_usable(log, o.max_clock_step_s);
  c.period_s = o.forced_scan_period_s.value_or(o.nominal_scan_period_s);
  c.t_s.resize(log.scans.size());
  const double t0 = log.scans.empty() ? 0.0 : log.scans.front().ipc_timestamp_s;
  for (std::size_t i = 0; i < log.scans.size(); ++i)
    c.t_s[i] = c.nominal ? static_cast<double>(i) * c.period_s : log.scans[i].ipc_timestamp_s - t0;
  return c;
}

std::optional<ReplayStart> find_start(const CarmenLog& log, const ReplayOptions& o) {
  // Heap: the firmware objects are sized for the board's static RAM (tens of kB each).
  auto initial = std::make_unique<icam::heading::StandaloneHeadingEstimator<>>(o.initial_heading);
  ConvertedScan buf;
  for (std::size_t i = 0; i < log.scans.size() && i < o.max_start_scans; ++i) {
    convert_scan(log.scans[i], o, buf);
    initial->reset(0.0f);
    const auto h = initial->update(buf.scan);
    if (h.valid) return ReplayStart{i, h.yaw_rad};
  }
  return std::nullopt;
}

ReplayResult replay_offline(const CarmenLog& log, const ReplayOptions& o) {
  ReplayResult r;
  r.scans = log.scans.size();
  if (log.scans.empty()) return r;

  const ScanClock clock = scan_clock(log, o);
  r.nominal_clock = clock.nominal;
  r.scan_period_s = clock.period_s;
  auto stamp_ms = [&](std::size_t i) {
    // The firmware's millisecond clock wraps at 2^32 ms (49 days); logs are shorter.
    return static_cast<uint32_t>(static_cast<uint64_t>(std::llround(clock.t_s[i] * kMillimetresPerMetre)));
  };
  auto clock_s = [&](std::size_t i) { return clock.t_s[i]; };

  // The start: the first scan whose walls give the building's axes.
  const std::optional<ReplayStart> start = find_start(log, o);
  if (!start) return r;
  r.started = true;
  r.initial_yaw_rad = start->yaw_rad;
  std::size_t i = start->scan;
  r.start_scan = i;
  // The scans' own turn stands in for odometry and is not used with it (ACES with odometry:
  // 0.108 m without it, 0.291 m with it: the odometry's yaw change is the better prediction).
  icam::heading::HeadingParams heading_params = o.heading;
  heading_params.track_rotation = o.track_rotation && !o.use_odometry;
  auto heading = std::make_unique<icam::heading::StandaloneHeadingEstimator<>>(heading_params);
  auto slam = std::make_unique<icam::slam::StandaloneOrthoSlam<>>(o.slam);
  auto translation = std::make_unique<icam::slam::StandaloneScanTranslationTracker<>>(o.scan_translation);
  auto icp = std::make_unique<icam::slam::StandaloneScanIcpTracker<>>(o.scan_icp);
  const bool use_icp = o.scan_odometry_method == ReplayOptions::ScanOdometryMethod::kIcp;
  // With the odometry's heading only, the laser odometry may still give the position
  // (scan_odometry_with_odometry_heading: the UAV's case, a gyro and the laser).
  const bool scan_odometry =
      o.scan_odometry && (!o.use_odometry || (!o.odometry_position_prior && o.scan_odometry_with_odometry_heading));
  ConvertedScan buf;
  heading->reset(static_cast<float>(r.initial_yaw_rad));
  slam->reset(icam::slam::Pose2{0.0f, 0.0f, static_cast<float>(r.initial_yaw_rad)});

  // Keyframes as created (by seq): their time and pose then (less the corrections applied
  // to the pose so far), to turn the final chain's corrections into a corrected trajectory.
  struct KeyframeAtCreation {
    double t_s;
    double x_m, y_m;
  };
  std::vector<KeyframeAtCreation> created;
  std::vector<long> step_keyframe;  // per estimate: the newest keyframe's seq then (-1: none)
  // The corrections the SLAM applied to its current pose so far (loops and jumps onto old
  // lines), per estimate: the online pose jumps by them at one step, while the chain spreads
  // them smoothly, so the keyframes and scans are matched without them (the uncorrected
  // path) and the final chain's correction is interpolated on that.
  double applied_x_m = 0.0, applied_y_m = 0.0;
  std::vector<std::pair<double, double>> step_applied;
  const bool loop_trace = std::getenv("ICAM_REPLAY_LOOP_TRACE") != nullptr;
  // ICAM_REPLAY_SCAN_ODOMETRY_TRACE=1: each scan's laser odometry beside the logged
  // odometry's move in the same world frame (stderr), to measure it against the odometry.
  const bool odometry_trace = std::getenv("ICAM_REPLAY_SCAN_ODOMETRY_TRACE") != nullptr;

  const auto wall_start = std::chrono::steady_clock::now();
  double last_map_s = -std::numeric_limits<double>::infinity();
  double yaw_rate_radps = 0.0;
  // scan_icp.heading: the yaw used at the previous scan (the heading fused with ICP's
  // rotation), where the next prediction starts.
  // Not with the odometry's heading (scan_odometry_with_odometry_heading measures that heading
  // as it is).
  const bool icp_heading = scan_odometry && use_icp && o.scan_icp_heading && !o.use_odometry;
  float yaw_used = static_cast<float>(r.initial_yaw_rad);
  // One ICP measurement, counted; the histograms' move (in the heading's yaw) as the second
  // start in translation when asked, other_yaw_rad as the second start in rotation.
  auto measure_icp = [&](float yaw_rad, float heading_yaw_rad, const float* other_yaw_rad) {
    const icam::slam::Scan& scan = buf.scan;
    icam::slam::ScanTranslation guess;
    if (o.scan_icp_histogram_guess) guess = translation->measure(scan, heading_yaw_rad, scan.stamp_ms);
    const icam::slam::ScanIcpResult ir =
        icp->measure(scan, yaw_rad, scan.stamp_ms, o.scan_icp_histogram_guess ? &guess : nullptr, other_yaw_rad);
    r.scan_icp_too_few_matches += ir.status == icam::slam::IcpStatus::kTooFewMatches ? 1 : 0;
    r.scan_icp_beyond_bound += (ir.beyond_bound_x ? 1 : 0) + (ir.beyond_bound_y ? 1 : 0);
    return ir;
  };
  for (; i < log.scans.size(); ++i) {
    const LaserMessage& m = log.scans[i];
    convert_scan(m, o, buf);
    r.beams += m.ranges_m.size();
    r.beams_no_return += buf.no_return;
    r.scans_truncated += buf.truncated ? 1 : 0;
    buf.scan.stamp_ms = stamp_ms(i);

    const auto step_start = std::chrono::steady_clock::now();
    icam::heading::HeadingResult h;
    const double now_s = clock_s(i);
    const double dt_s = i > r.start_scan ? now_s - clock_s(i - 1) : 0.0;
    const float yaw_before = icp_heading ? yaw_used : heading->yaw_rad();
    icam::slam::ScanIcpResult icp_first;
    bool icp_done = false;
    if (o.use_odometry && i > r.start_scan) {
      const double dyaw = wrap_pi(m.odom.theta_rad - log.scans[i - 1].odom.theta_rad);
      h = heading->update(buf.scan, yaw_before + static_cast<float>(dyaw),
                          o.odometry_heading_as_motion ? icam::heading::PredictionSource::kVehicleMotion
                                                       : icam::heading::PredictionSource::kContinuity);
    } else if (o.heading_rate_gain > 0.0) {
      // The learnt rate says little about a gap in the data (ACES: 3 s in a turn).
      const double horizon_s = std::min(dt_s, o.heading_rate_horizon_s);
      h = heading->update(buf.scan, yaw_before + static_cast<float>(yaw_rate_radps * horizon_s));
    } else {
      h = heading->update(buf.scan);
    }
    if (icp_heading && i > r.start_scan) {
      // ICP right after the heading; its rotation refinement against the keyframe (whose yaw
      // is the one used at the keyframe's own scan) is the yaw chained from keyframe to
      // keyframe, which the heading's measurement (a wall peak) pulls towards itself by the
      // gain. Without a peak the chained yaw alone; the heading is then the measured turn
      // between scans, noisy in sparse scenes, so ICP starts from the chained yaw (the
      // previous one used) and from the heading's, and keeps the better match.
      const float measured_yaw = h.yaw_rad;
      icp_first = h.valid ? measure_icp(measured_yaw, measured_yaw, nullptr)
                          : measure_icp(yaw_before, measured_yaw, &measured_yaw);
      const float heading_yaw = h.valid ? measured_yaw : icp_first.start_yaw_rad;
      icp_done = true;
      const bool rotation_measured = icp_first.status == icam::slam::IcpStatus::kMatched &&
                                     std::abs(icp_first.rotation_rad) < 0.9f * o.scan_icp.max_rotation_rad;
      if (rotation_measured) {
        const float chained = heading_yaw + icp_first.rotation_rad;
        h.yaw_rad = h.valid ? chained + static_cast<float>(o.scan_icp_heading_gain * wrap_pi(heading_yaw - chained))
                            : chained;
      }
      if (icp_first.keyframe_replaced) icp->turn_keyframe(static_cast<float>(wrap_pi(h.yaw_rad - heading_yaw)));
    }
    yaw_used = h.yaw_rad;
    if (h.valid && dt_s > 0.0)
      yaw_rate_radps += o.heading_rate_gain * ((h.yaw_rad - yaw_before) / dt_s - yaw_rate_radps);
    else if (!h.valid)
      yaw_rate_radps *= o.heading_rate_decay;
    const bool update_map = now_s - last_map_s >= o.map_period_s;
    if (update_map) last_map_s = now_s;
    icam::slam::StepResult s;
    if (o.use_odometry && o.odometry_position_prior && i > r.start_scan) {
      const icam::slam::MotionPrior prior = odometry_prior(log.scans[i - 1].odom, m.odom, yaw_before);
      s = slam->step(buf.scan, h.yaw_rad, buf.scan.stamp_ms, update_map, prior);
    } else if (scan_odometry) {
      icam::slam::ScanTranslation t;
      if (icp_done) {
        t = icp_first.translation;
      } else if (use_icp) {
        t = measure_icp(h.yaw_rad, h.yaw_rad, nullptr).translation;
      } else {
        t = translation->measure(buf.scan, h.yaw_rad, buf.scan.stamp_ms);
      }
      r.scan_odometry_x += t.x.valid ? 1 : 0;
      r.scan_odometry_y += t.y.valid ? 1 : 0;
      r.scan_odometry_coasted_x += t.x.coasted ? 1 : 0;
      r.scan_odometry_coasted_y += t.y.coasted ? 1 : 0;
      icam::slam::MotionPrior prior{t.x.move_m, t.y.move_m, t.x.valid, t.y.valid};
      if (odometry_trace && i > r.start_scan) {
        const icam::slam::MotionPrior odo = odometry_prior(log.scans[i - 1].odom, m.odom, yaw_before);
        std::fprintf(stderr, "odotrace %zu %.3f %d %d %.4f %d %d %.4f %.4f %.4f %.2f %.2f %u\n", i, now_s, t.x.valid,
                     t.x.coasted, t.x.move_m, t.y.valid, t.y.coasted, t.y.move_m, odo.dx_m, odo.dy_m, t.x.quality,
                     t.y.quality, t.x.points);
      }
      s = slam->step(buf.scan, h.yaw_rad, buf.scan.stamp_ms, update_map, prior);
    } else {
      s = slam->step(buf.scan, h.yaw_rad, buf.scan.stamp_ms, update_map);
    }
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - step_start).count();
    r.step_us_max = std::max(r.step_us_max, us);

    ++r.slam_steps;
    r.heading_valid += h.valid ? 1 : 0;
    r.x_constrained += s.x_constrained ? 1 : 0;
    r.y_constrained += s.y_constrained ? 1 : 0;
    r.map_updates += s.map_updated ? 1 : 0;
    r.scratch_full += s.scratch_full ? 1 : 0;
    r.lines_dropped_full += s.lines_dropped_full;
    r.map_full = r.map_full || s.map_full;
    r.lines_backcorrected += s.lines_backcorrected;
    // ICAM_REPLAY_LOOP_TRACE: the wide loop search's outcome at every map update (stderr).
    if (loop_trace && s.map_updated) {
      for (const icam::slam::LoopMatch* lm : {&s.loop_match_x, &s.loop_match_y}) {
        if (lm->candidates == 0) continue;
        std::fprintf(stderr, "scan %zu %c found %d corr %.3f support %.2f lines %u both %d rival %.2f alias %u sigma %.2f%s cands %u full %d anchor %u newest %u%s\n", i,
                     lm == &s.loop_match_x ? 'x' : 'y', lm->found, lm->correction_m, lm->support_m, lm->lines,
                     lm->both_sides, lm->rival_ratio, lm->alias_rivals, lm->drift_sigma_m, lm->beyond_drift ? " BEYOND" : "", lm->candidates, lm->candidates_full, lm->anchor_seq, slam->keyframes().newest_seq(),
                     (lm == &s.loop_match_x ? s.loop_x : s.loop_y) ? " CLOSED" : "");
      }
    }
    if (s.loop_x || s.backcorrected_x) applied_x_m += s.correction_x_m;
    if (s.loop_y || s.backcorrected_y) applied_y_m += s.correction_y_m;
    if (s.map_updated && o.slam.loop_closing && !slam->keyframes().empty() &&
        slam->keyframes().newest_seq() == created.size()) {
      created.push_back({now_s, s.pose.x_m - applied_x_m, s.pose.y_m - applied_y_m});
    }
    step_keyframe.push_back(created.empty() ? -1 : static_cast<long>(created.size()) - 1);
    step_applied.emplace_back(applied_x_m, applied_y_m);

    ScanEstimate e;
    e.scan = i;
    e.t_s = m.ipc_timestamp_s;
    e.stamp_ms = buf.scan.stamp_ms;
    e.pose = {s.pose.x_m, s.pose.y_m, s.pose.yaw_rad};
    e.heading_valid = h.valid;
    e.x_constrained = s.x_constrained;
    e.y_constrained = s.y_constrained;
    e.map_updated = s.map_updated;
    e.corrected_pose = e.pose;
    r.estimates.push_back(e);
  }
  r.scan_icp_keyframes = icp->keyframes();
  r.loops_closed = slam->loops_closed();
  r.backcorrections = slam->backcorrections();
  r.keyframes = slam->keyframes().size();
  r.keyframes_thinned = slam->keyframes().thinned();
  if (o.slam.loop_closing && !created.empty()) {
    // The final chain's correction of every keyframe ever created (those thinned away:
    // interpolated between the kept ones around them, as the SLAM moves their lines).
    const icam::slam::KeyframeChain& chain = slam->keyframes();
    std::vector<double> dx(created.size(), 0.0), dy(created.size(), 0.0);
    for (uint16_t k = 0; k < chain.size(); ++k) {
      const icam::slam::Keyframe& kf = chain[k];
      if (kf.seq >= created.size()) continue;
      dx[kf.seq] = kf.x_m - created[kf.seq].x_m;
      dy[kf.seq] = kf.y_m - created[kf.seq].y_m;
      if (k + 1 < chain.size()) {
        const icam::slam::Keyframe& next = chain[k + 1];
        if (next.seq >= created.size()) continue;
        const double ndx = next.x_m - created[next.seq].x_m, ndy = next.y_m - created[next.seq].y_m;
        for (uint32_t q = kf.seq + 1; q < next.seq; ++q) {
          const double t = static_cast<double>(q - kf.seq) / static_cast<double>(next.seq - kf.seq);
          dx[q] = dx[kf.seq] + t * (ndx - dx[kf.seq]);
          dy[q] = dy[kf.seq] + t * (ndy - dy[kf.seq]);
        }
      }
    }
    // Each scan: the correction interpolated in time between the keyframe before it and the
    // next one (after the newest: the newest's).
    for (std::size_t n = 0; n < r.estimates.size(); ++n) {
      const long a = step_keyframe[n];
      if (a < 0) continue;
      const std::size_t ia = static_cast<std::size_t>(a);
      double cx = dx[ia], cy = dy[ia];
      if (ia + 1 < created.size()) {
        const double span = created[ia + 1].t_s - created[ia].t_s;
        const double t = span > 0.0 ? std::clamp((clock_s(r.estimates[n].scan) - created[ia].t_s) / span, 0.0, 1.0) : 0.0;
        cx += t * (dx[ia + 1] - dx[ia]);
        cy += t * (dy[ia + 1] - dy[ia]);
      }
      r.estimates[n].corrected_pose.x_m += cx - step_applied[n].first;
      r.estimates[n].corrected_pose.y_m += cy - step_applied[n].second;
    }
    r.corrected = true;
  }
  r.run_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.map.assign(slam->map().begin(), slam->map().end());
  return r;
}

}  // namespace rig::replay
