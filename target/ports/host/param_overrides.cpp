#include "target/ports/host/param_overrides.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

namespace icam::host {
namespace {

constexpr float kRadPerDeg = 3.14159265358979f / 180.0f;
constexpr size_t kMaxNameChars = 48;
constexpr float kMaxCount = 65535.0f;

enum class Kind : uint8_t { kMetres, kDegrees, kCount, kFlag, kPrediction, kInitialYaw, kLaserStartStep, kLaserEndStep, kLaserCluster,
                            kFrozenScans, kLoopPersistUpdates };

struct Entry {
  const char* name;
  Kind kind;
  float slam::SlamParams::*slam_float;
  uint16_t slam::SlamParams::*slam_count;
  float heading::HeadingParams::*heading_float;
  bool heading::HeadingParams::*heading_flag;  // kFlag: 0 or 1
  bool slam::SlamParams::*slam_flag;           // kFlag: 0 or 1
};

constexpr Entry slam_f(const char* n, float slam::SlamParams::*f) { return {n, Kind::kMetres, f, nullptr, nullptr, nullptr, nullptr}; }
constexpr Entry slam_deg(const char* n, float slam::SlamParams::*f) { return {n, Kind::kDegrees, f, nullptr, nullptr, nullptr, nullptr}; }
constexpr Entry slam_n(const char* n, uint16_t slam::SlamParams::*f) { return {n, Kind::kCount, nullptr, f, nullptr, nullptr, nullptr}; }
constexpr Entry head_f(const char* n, float heading::HeadingParams::*f) { return {n, Kind::kMetres, nullptr, nullptr, f, nullptr, nullptr}; }
constexpr Entry head_deg(const char* n, float heading::HeadingParams::*f) { return {n, Kind::kDegrees, nullptr, nullptr, f, nullptr, nullptr}; }
constexpr Entry head_flag(const char* n, bool heading::HeadingParams::*f) { return {n, Kind::kFlag, nullptr, nullptr, nullptr, f, nullptr}; }
constexpr Entry slam_flag(const char* n, bool slam::SlamParams::*f) { return {n, Kind::kFlag, nullptr, nullptr, nullptr, nullptr, f}; }
// A parameter with its own rule (the switch in apply_param).
constexpr Entry special(const char* n, Kind k) { return {n, k, nullptr, nullptr, nullptr, nullptr, nullptr}; }

using S = slam::SlamParams;
using H = heading::HeadingParams;
// The same names as the rig's replay (rig/replay/replay.cpp set_param), "kMetres" meaning
// "as given" (metres, m/s, shares).
const Entry kEntries[] = {
    slam_f("slam.max_range_used_m", &S::max_range_used_m),
    slam_f("slam.cluster_gap_m", &S::cluster_gap_m),
    slam_n("slam.cluster_min_points", &S::cluster_min_points),
    slam_f("slam.split_threshold_m", &S::split_threshold_m),
    slam_f("slam.merge_threshold_m", &S::merge_threshold_m),
    slam_n("slam.line_min_points", &S::line_min_points),
    slam_f("slam.line_min_length_m", &S::line_min_length_m),
    slam_f("slam.max_speed_mps", &S::max_speed_mps),
    slam_f("slam.match_margin_m", &S::match_margin_m),
    slam_f("slam.unmeasured_growth_mps", &S::unmeasured_growth_mps),
    slam_f("slam.max_search_m", &S::max_search_m),
    slam_f("slam.match_min_overlap_m", &S::match_min_overlap_m),
    slam_f("slam.mode_window_m", &S::mode_window_m),
    slam_f("slam.min_support_m", &S::min_support_m),
    slam_f("slam.min_support_unambiguous_m", &S::min_support_unambiguous_m),
    slam_f("slam.velocity_gain", &S::velocity_gain),
    slam_f("slam.map_merge_offset_m", &S::map_merge_offset_m),
    slam_f("slam.map_merge_gap_m", &S::map_merge_gap_m),
    slam_f("slam.max_beam_offset_error_m", &S::max_beam_offset_error_m),
    slam_deg("slam.breakpoint_incidence_deg", &S::breakpoint_incidence_rad),
    slam_deg("slam.min_incidence_deg", &S::min_incidence_rad),
    slam_f("slam.end_weight_m", &S::end_weight_m),
    slam_f("slam.motion_prior_error_per_m", &S::motion_prior_error_per_m),
    slam_f("slam.keyframe_measured_growth_mps", &S::keyframe_measured_growth_mps),
    slam_n("slam.loop_min_age_keyframes", &S::loop_min_age_keyframes),
    slam_f("slam.loop_search_m", &S::loop_search_m),
    slam_f("slam.loop_min_support_m", &S::loop_min_support_m),
    slam_n("slam.loop_min_lines", &S::loop_min_lines),
    slam_f("slam.loop_max_rival_ratio", &S::loop_max_rival_ratio),
    slam_f("slam.loop_min_correction_m", &S::loop_min_correction_m),
    slam_f("slam.loop_persist_tolerance_m", &S::loop_persist_tolerance_m),
    slam_f("slam.loop_max_drift_sigmas", &S::loop_max_drift_sigmas),
    slam_f("slam.backcorrect_min_jump_m", &S::backcorrect_min_jump_m),
    // 0 or 1; a count 1..255.
    slam_flag("slam.loop_closing", &S::loop_closing),
    slam_flag("slam.loop_both_sides", &S::loop_both_sides),
    slam_flag("slam.loop_ignore_alias_rivals", &S::loop_ignore_alias_rivals),
    slam_flag("slam.loop_pin_at_last_closure", &S::loop_pin_at_last_closure),
    slam_flag("slam.loop_pin_at_old_lines", &S::loop_pin_at_old_lines),
    special("slam.loop_persist_updates", Kind::kLoopPersistUpdates),
    special("prediction", Kind::kPrediction),
    head_f("heading.fit_radius_m", &H::fit_radius_m),
    head_f("heading.surface_gap_m", &H::surface_gap_m),
    head_f("heading.fit_min_linearity", &H::fit_min_linearity),
    head_f("heading.min_support", &H::min_support),
    head_f("heading.min_quality", &H::min_quality),
    head_deg("heading.max_yaw_change_deg", &H::max_yaw_change_rad),
    head_deg("heading.track_window_deg", &H::track_window_rad),
    head_deg("heading.refine_half_width_deg", &H::refine_half_width_rad),
    head_deg("heading.run_max_deviation_deg", &H::run_max_deviation_rad),
    // The turn between scans from their own surface directions (scan_rotation.h): off on the
    // UAV (its IMU's yaw change is the prediction), on for the real-log replay's board.
    head_flag("heading.track_rotation", &H::track_rotation),
    head_deg("heading.rotation_search_deg", &H::rotation_search_rad),
    head_f("heading.rotation_min_weight", &H::rotation_min_weight),
    head_f("heading.rotation_min_quality", &H::rotation_min_quality),
    special("initial_yaw_deg", Kind::kInitialYaw),
    // The steps the board asks the laser for (scip_client_params.h); the client checks them
    // against the sensor's PP at connection (a range beyond its capacity fails there).
    special("laser.start_step", Kind::kLaserStartStep),
    special("laser.end_step", Kind::kLaserEndStep),
    special("laser.cluster", Kind::kLaserCluster),
    // Copies in a row that are a frozen laser (ScanHealthParams::frozen_scans): a replayed
    // keyframe log at 1 scan/s repeats each keyframe on the board's 5 scans/s by nature.
    special("scan_health.frozen_scans", Kind::kFrozenScans),
};

constexpr float kMaxStep = 9999.0f;   // four decimal digits on the wire
constexpr float kMaxCluster = 99.0f;  // two
constexpr float kMaxPersistUpdates = 255.0f;  // a uint8_t
constexpr float kMinFrozenScans = 1.0f;   // ScanHealthParams::frozen_scans's range
constexpr float kMaxFrozenScans = 50.0f;

}  // namespace

ParamError apply_param(const char* text, apps::SlamBoardParams* p) {
  const char* eq = strchr(text, '=');
  if (eq == nullptr) return ParamError::kNoEquals;
  const size_t len = static_cast<size_t>(eq - text);
  if (len == 0 || len >= kMaxNameChars) return ParamError::kUnknownName;
  const Entry* e = nullptr;
  for (const Entry& c : kEntries)
    if (strlen(c.name) == len && strncmp(c.name, text, len) == 0) e = &c;
  if (e == nullptr) return ParamError::kUnknownName;
  char* end = nullptr;
  errno = 0;
  const float v = strtof(eq + 1, &end);
  if (errno != 0 || end == eq + 1 || *end != '\0' || !isfinite(v)) return ParamError::kBadNumber;
  switch (e->kind) {
    case Kind::kMetres:
      if (e->slam_float) p->slam.*(e->slam_float) = v;
      else p->heading.*(e->heading_float) = v;
      break;
    case Kind::kDegrees:
      if (e->slam_float) p->slam.*(e->slam_float) = v * kRadPerDeg;
      else p->heading.*(e->heading_float) = v * kRadPerDeg;
      break;
    case Kind::kCount:
      if (!(v >= 0.0f && v <= kMaxCount) || v != floorf(v)) return ParamError::kOutOfRange;
      p->slam.*(e->slam_count) = static_cast<uint16_t>(v);
      break;
    case Kind::kFlag:
      if (v != 0.0f && v != 1.0f) return ParamError::kOutOfRange;
      if (e->slam_flag) p->slam.*(e->slam_flag) = v != 0.0f;
      else p->heading.*(e->heading_flag) = v != 0.0f;
      break;
    case Kind::kPrediction:
      if (v != 0.0f && v != 1.0f) return ParamError::kOutOfRange;
      p->slam.prediction = v == 0.0f ? slam::Prediction::kZeroMotion : slam::Prediction::kConstantVelocity;
      break;
    case Kind::kLoopPersistUpdates:
      if (!(v >= 1.0f && v <= kMaxPersistUpdates) || v != floorf(v)) return ParamError::kOutOfRange;
      p->slam.loop_persist_updates = static_cast<uint8_t>(v);
      break;
    case Kind::kInitialYaw:
      p->initial_yaw_rad = v * kRadPerDeg;
      break;
    case Kind::kLaserStartStep:
    case Kind::kLaserEndStep:
      if (!(v >= 0.0f && v <= kMaxStep) || v != floorf(v)) return ParamError::kOutOfRange;
      (e->kind == Kind::kLaserStartStep ? p->laser.start_step : p->laser.end_step) = static_cast<uint16_t>(v);
      break;
    case Kind::kLaserCluster:
      if (!(v >= 1.0f && v <= kMaxCluster) || v != floorf(v)) return ParamError::kOutOfRange;
      p->laser.cluster = static_cast<uint8_t>(v);
      break;
    case Kind::kFrozenScans:
      if (!(v >= kMinFrozenScans && v <= kMaxFrozenScans) || v != floorf(v)) return ParamError::kOutOfRange;
      p->scan_health.frozen_scans = static_cast<uint8_t>(v);
      break;
  }
  return ParamError::kNone;
}

const char* describe(ParamError e) {
  switch (e) {
    case ParamError::kNone: return "ok";
    case ParamError::kNoEquals: return "expected NAME=VALUE";
    case ParamError::kUnknownName: return "unknown parameter name";
    case ParamError::kBadNumber: return "VALUE is not a finite number";
    case ParamError::kOutOfRange: return "VALUE out of range (counts 0..65535, prediction and flags 0 or 1, loop_persist_updates 1..255, laser steps 0..9999, cluster 1..99, frozen scans 1..50)";
  }
  return "?";
}

size_t param_count() { return sizeof kEntries / sizeof kEntries[0]; }
const char* param_name(size_t i) { return i < param_count() ? kEntries[i].name : nullptr; }

}  // namespace icam::host
