#include "target/slam/param_check.h"

namespace icam::slam {

using control::check_range;

#define ICAM_RETURN_IF_BAD(expr)      \
  do {                                \
    const ParamIssue issue_ = (expr); \
    if (!issue_.ok()) return issue_;  \
  } while (0)

namespace {
float as_float(uint32_t v) { return static_cast<float>(v); }
}  // namespace

ParamIssue check(const SlamParams& p) {
  ICAM_RETURN_IF_BAD(check_range(p.max_range_used_m, 1.0f, 30.0f, "slam.max_range_used_m"));
  ICAM_RETURN_IF_BAD(check_range(p.cluster_gap_m, 0.1f, 1.0f, "slam.cluster_gap_m"));
  ICAM_RETURN_IF_BAD(check_range(p.breakpoint_incidence_rad, 0.0f, deg_to_rad(80.0f), "slam.breakpoint_incidence_rad"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.cluster_min_points), 1.0f, 20.0f, "slam.cluster_min_points"));
  ICAM_RETURN_IF_BAD(check_range(p.split_threshold_m, 0.01f, 0.2f, "slam.split_threshold_m"));
  ICAM_RETURN_IF_BAD(check_range(p.merge_threshold_m, 0.01f, 0.2f, "slam.merge_threshold_m"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.split_min_points), 2.0f, 10.0f, "slam.split_min_points"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.chord_end_points), 1.0f, 5.0f, "slam.chord_end_points"));
  ICAM_RETURN_IF_BAD(check_range(p.max_beam_offset_error_m, 0.01f, 1.0f, "slam.max_beam_offset_error_m"));
  ICAM_RETURN_IF_BAD(check_range(p.min_incidence_rad, 0.0f, deg_to_rad(30.0f), "slam.min_incidence_rad"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.line_min_points), 3.0f, 50.0f, "slam.line_min_points"));
  ICAM_RETURN_IF_BAD(check_range(p.line_min_length_m, 0.05f, 1.0f, "slam.line_min_length_m"));
  for (uint8_t k = 0; k < kToleranceSteps; ++k) {
    ICAM_RETURN_IF_BAD(check_range(p.tolerance_rad[k], deg_to_rad(0.5f), deg_to_rad(20.0f), "slam.tolerance_rad"));
    // Fig. 7: more points, smaller tolerance.
    if (k > 0 && (p.tolerance_points[k] <= p.tolerance_points[k - 1] ||
                  p.tolerance_rad[k] > p.tolerance_rad[k - 1])) {
      return {ParamError::kInconsistent, "slam.tolerance_points"};
    }
  }
  ICAM_RETURN_IF_BAD(check_range(p.max_speed_mps, 0.1f, 5.0f, "slam.max_speed_mps"));
  ICAM_RETURN_IF_BAD(check_range(p.match_margin_m, 0.05f, 1.0f, "slam.match_margin_m"));
  ICAM_RETURN_IF_BAD(check_range(p.unmeasured_growth_mps, 0.0f, 0.5f, "slam.unmeasured_growth_mps"));
  ICAM_RETURN_IF_BAD(check_range(p.max_search_m, 0.2f, 5.0f, "slam.max_search_m"));
  ICAM_RETURN_IF_BAD(check_range(p.match_min_overlap_m, -1.0f, 1.0f, "slam.match_min_overlap_m"));
  ICAM_RETURN_IF_BAD(check_range(p.mode_window_m, 0.01f, 0.2f, "slam.mode_window_m"));
  ICAM_RETURN_IF_BAD(check_range(p.min_support_m, 0.1f, 5.0f, "slam.min_support_m"));
  ICAM_RETURN_IF_BAD(check_range(p.min_support_unambiguous_m, 0.1f, 5.0f, "slam.min_support_unambiguous_m"));
  ICAM_RETURN_IF_BAD(check_range(p.end_weight_m, 0.0f, 5.0f, "slam.end_weight_m"));
  ICAM_RETURN_IF_BAD(check_range(p.end_offset_tolerance_m, 0.02f, 0.5f, "slam.end_offset_tolerance_m"));
  ICAM_RETURN_IF_BAD(check_range(p.end_max_bearing_gap_rad, deg_to_rad(0.1f), deg_to_rad(10.0f),
                                 "slam.end_max_bearing_gap_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.end_range_margin_m, 0.0f, 5.0f, "slam.end_range_margin_m"));
  ICAM_RETURN_IF_BAD(check_range(p.end_max_spacing_m, 0.01f, 0.5f, "slam.end_max_spacing_m"));
  ICAM_RETURN_IF_BAD(check_range(p.end_merge_m, 0.02f, 0.5f, "slam.end_merge_m"));
  if (p.prediction != Prediction::kZeroMotion && p.prediction != Prediction::kConstantVelocity) {
    return {ParamError::kOutOfRange, "slam.prediction"};
  }
  ICAM_RETURN_IF_BAD(check_range(p.motion_prior_error_per_m, 0.0f, 1.0f, "slam.motion_prior_error_per_m"));
  ICAM_RETURN_IF_BAD(check_range(p.velocity_gain, 0.0f, 1.0f, "slam.velocity_gain"));
  ICAM_RETURN_IF_BAD(check_range(p.max_step_dt_s, 0.2f, 10.0f, "slam.max_step_dt_s"));
  ICAM_RETURN_IF_BAD(check_range(p.map_merge_offset_m, 0.02f, 0.3f, "slam.map_merge_offset_m"));
  ICAM_RETURN_IF_BAD(check_range(p.map_merge_gap_m, 0.0f, 0.5f, "slam.map_merge_gap_m"));
  ICAM_RETURN_IF_BAD(check_range(p.see_through_margin_m, 0.05f, 2.0f, "slam.see_through_margin_m"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.see_through_min_rays), 1.0f, 100.0f, "slam.see_through_min_rays"));
  ICAM_RETURN_IF_BAD(check_range(p.keyframe_measured_growth_mps, 0.0f, 0.5f, "slam.keyframe_measured_growth_mps"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.loop_min_age_keyframes), 2.0f, 1000.0f, "slam.loop_min_age_keyframes"));
  ICAM_RETURN_IF_BAD(check_range(p.loop_search_m, 0.5f, 20.0f, "slam.loop_search_m"));
  ICAM_RETURN_IF_BAD(check_range(p.loop_min_support_m, 0.3f, 20.0f, "slam.loop_min_support_m"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.loop_min_lines), 1.0f, 20.0f, "slam.loop_min_lines"));
  ICAM_RETURN_IF_BAD(check_range(p.loop_max_rival_ratio, 0.0f, 1.0f, "slam.loop_max_rival_ratio"));
  ICAM_RETURN_IF_BAD(check_range(p.loop_min_correction_m, 0.02f, 2.0f, "slam.loop_min_correction_m"));
  ICAM_RETURN_IF_BAD(check_range(p.loop_max_drift_sigmas, 0.0f, 100.0f, "slam.loop_max_drift_sigmas"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.loop_persist_updates), 1.0f, 20.0f, "slam.loop_persist_updates"));
  ICAM_RETURN_IF_BAD(check_range(p.loop_persist_tolerance_m, 0.01f, 1.0f, "slam.loop_persist_tolerance_m"));
  ICAM_RETURN_IF_BAD(check_range(p.backcorrect_min_jump_m, 0.02f, 2.0f, "slam.backcorrect_min_jump_m"));
  // The search must at least cover the margin of a single step.
  if (p.max_search_m < p.match_margin_m) return {ParamError::kInconsistent, "slam.max_search_m"};
  return {};
}

ParamIssue check(const ScanTranslationParams& p) {
  ICAM_RETURN_IF_BAD(check_range(p.bin_width_m, 0.01f, 0.2f, "scan_translation.bin_width_m"));
  // The histogram spans kTranslationBins / 2 bins on either side of the vehicle.
  const float span_m = 0.5f * static_cast<float>(kTranslationBins) * p.bin_width_m;
  ICAM_RETURN_IF_BAD(check_range(p.max_range_m, 1.0f, span_m, "scan_translation.max_range_m"));
  ICAM_RETURN_IF_BAD(check_range(p.max_speed_mps, 0.1f, 5.0f, "scan_translation.max_speed_mps"));
  ICAM_RETURN_IF_BAD(check_range(p.search_margin_m, 0.0f, 1.0f, "scan_translation.search_margin_m"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.neighbour_points), 1.0f, 5.0f, "scan_translation.neighbour_points"));
  ICAM_RETURN_IF_BAD(check_range(p.neighbour_gap_m, 0.05f, 1.0f, "scan_translation.neighbour_gap_m"));
  ICAM_RETURN_IF_BAD(check_range(p.grazing_incidence_rad, deg_to_rad(2.0f), deg_to_rad(30.0f), "scan_translation.grazing_incidence_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.min_facing_rad, deg_to_rad(10.0f), deg_to_rad(80.0f), "scan_translation.min_facing_rad"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.min_points), 3.0f, 500.0f, "scan_translation.min_points"));
  ICAM_RETURN_IF_BAD(check_range(p.min_quality, 0.0f, 1.0f, "scan_translation.min_quality"));
  ICAM_RETURN_IF_BAD(check_range(p.peak_flank_m, 0.05f, 1.0f, "scan_translation.peak_flank_m"));
  ICAM_RETURN_IF_BAD(check_range(p.peak_ratio, 0.0f, 1.0f, "scan_translation.peak_ratio"));
  ICAM_RETURN_IF_BAD(check_range(p.collinear_ratio, 0.0f, 0.2f, "scan_translation.collinear_ratio"));
  ICAM_RETURN_IF_BAD(check_range(p.coast_s, 0.0f, 10.0f, "scan_translation.coast_s"));
  return {};
}

ParamIssue check(const ScanIcpParams& p) {
  ICAM_RETURN_IF_BAD(check_range(p.max_range_m, 1.0f, 80.0f, "scan_icp.max_range_m"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.normal_beams), 1.0f, 5.0f, "scan_icp.normal_beams"));
  ICAM_RETURN_IF_BAD(check_range(p.neighbour_gap_m, 0.05f, 1.0f, "scan_icp.neighbour_gap_m"));
  ICAM_RETURN_IF_BAD(check_range(p.grazing_incidence_rad, deg_to_rad(2.0f), deg_to_rad(30.0f), "scan_icp.grazing_incidence_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.max_line_rms_m, 0.005f, 0.2f, "scan_icp.max_line_rms_m"));
  ICAM_RETURN_IF_BAD(check_range(p.ray_weight, 0.0f, 1.0f, "scan_icp.ray_weight"));
  ICAM_RETURN_IF_BAD(check_range(p.ray_max_incidence_rad, deg_to_rad(5.0f), deg_to_rad(80.0f), "scan_icp.ray_max_incidence_rad"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.search_beams), 1.0f, 10.0f, "scan_icp.search_beams"));
  ICAM_RETURN_IF_BAD(check_range(p.gate_start_m, 0.05f, 2.0f, "scan_icp.gate_start_m"));
  ICAM_RETURN_IF_BAD(check_range(p.gate_end_m, 0.01f, 1.0f, "scan_icp.gate_end_m"));
  ICAM_RETURN_IF_BAD(check_range(p.gate_shrink, 0.1f, 1.0f, "scan_icp.gate_shrink"));
  ICAM_RETURN_IF_BAD(check_range(p.max_pair_m, 0.1f, 5.0f, "scan_icp.max_pair_m"));
  ICAM_RETURN_IF_BAD(check_range(p.max_normal_angle_rad, deg_to_rad(5.0f), deg_to_rad(90.0f), "scan_icp.max_normal_angle_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.robust_scale_m, 0.005f, 0.5f, "scan_icp.robust_scale_m"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.max_iterations), 1.0f, 50.0f, "scan_icp.max_iterations"));
  ICAM_RETURN_IF_BAD(check_range(p.converged_m, 1e-5f, 0.01f, "scan_icp.converged_m"));
  ICAM_RETURN_IF_BAD(check_range(p.converged_rad, 1e-6f, 0.01f, "scan_icp.converged_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.translation_prior_points, 0.0f, 100.0f, "scan_icp.translation_prior_points"));
  ICAM_RETURN_IF_BAD(check_range(p.rotation_prior_points_per_rad2, 0.0f, 1e7f, "scan_icp.rotation_prior_points_per_rad2"));
  ICAM_RETURN_IF_BAD(check_range(p.max_rotation_rad, 0.0f, deg_to_rad(10.0f), "scan_icp.max_rotation_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.min_axis_information, 1.0f, 500.0f, "scan_icp.min_axis_information"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.min_matches), 3.0f, 500.0f, "scan_icp.min_matches"));
  ICAM_RETURN_IF_BAD(check_range(p.min_match_share, 0.0f, 1.0f, "scan_icp.min_match_share"));
  ICAM_RETURN_IF_BAD(check_range(p.max_speed_mps, 0.1f, 5.0f, "scan_icp.max_speed_mps"));
  ICAM_RETURN_IF_BAD(check_range(p.search_margin_m, 0.0f, 1.0f, "scan_icp.search_margin_m"));
  ICAM_RETURN_IF_BAD(check_range(p.keyframe_distance_m, 0.05f, 10.0f, "scan_icp.keyframe_distance_m"));
  ICAM_RETURN_IF_BAD(check_range(p.keyframe_turn_rad, deg_to_rad(1.0f), deg_to_rad(90.0f), "scan_icp.keyframe_turn_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.keyframe_match_share, 0.0f, 1.0f, "scan_icp.keyframe_match_share"));
  ICAM_RETURN_IF_BAD(check_range(p.coast_s, 0.0f, 10.0f, "scan_icp.coast_s"));
  ICAM_RETURN_IF_BAD(check_range(p.velocity_gain, 0.05f, 1.0f, "scan_icp.velocity_gain"));
  // The gate shrinks from its start to its end.
  if (p.gate_end_m > p.gate_start_m) return {ParamError::kInconsistent, "scan_icp.gate_end_m"};
  return {};
}

}  // namespace icam::slam
