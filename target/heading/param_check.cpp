#include "target/heading/param_check.h"

namespace icam::heading {

using control::check_range;
using icam::slam::deg_to_rad;

#define ICAM_RETURN_IF_BAD(expr)      \
  do {                                \
    const ParamIssue issue_ = (expr); \
    if (!issue_.ok()) return issue_;  \
  } while (0)

namespace {
float as_float(uint32_t v) { return static_cast<float>(v); }
}  // namespace

ParamIssue check(const HeadingParams& p) {
  ICAM_RETURN_IF_BAD(check_range(p.fit_radius_m, 0.1f, 1.0f, "heading.fit_radius_m"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.fit_max_neighbours), 2.0f, 40.0f, "heading.fit_max_neighbours"));
  ICAM_RETURN_IF_BAD(check_range(p.surface_gap_m, 0.05f, 1.0f, "heading.surface_gap_m"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.fit_min_points), 3.0f, 20.0f, "heading.fit_min_points"));
  ICAM_RETURN_IF_BAD(check_range(p.fit_min_extent_m, 0.02f, 0.5f, "heading.fit_min_extent_m"));
  ICAM_RETURN_IF_BAD(check_range(p.fit_min_linearity, 0.5f, 0.99f, "heading.fit_min_linearity"));
  ICAM_RETURN_IF_BAD(check_range(p.bin_width_rad, deg_to_rad(0.25f), deg_to_rad(2.0f), "heading.bin_width_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.smooth_half_width_rad, 0.0f, deg_to_rad(3.0f), "heading.smooth_half_width_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.refine_half_width_rad, deg_to_rad(1.0f), deg_to_rad(10.0f), "heading.refine_half_width_rad"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.refine_iterations), 1.0f, 5.0f, "heading.refine_iterations"));
  ICAM_RETURN_IF_BAD(check_range(p.run_class_tolerance_rad, deg_to_rad(5.0f), deg_to_rad(30.0f), "heading.run_class_tolerance_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.run_max_deviation_rad, deg_to_rad(1.0f), deg_to_rad(10.0f), "heading.run_max_deviation_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.run_inlier_rad, deg_to_rad(0.5f), deg_to_rad(4.0f), "heading.run_inlier_rad"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.run_min_points), 3.0f, 50.0f, "heading.run_min_points"));
  ICAM_RETURN_IF_BAD(check_range(p.run_noise_floor_m, 0.001f, 0.02f, "heading.run_noise_floor_m"));
  ICAM_RETURN_IF_BAD(check_range(p.max_yaw_change_rad, deg_to_rad(5.0f), deg_to_rad(45.0f), "heading.max_yaw_change_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.track_window_rad, deg_to_rad(2.0f), deg_to_rad(45.0f), "heading.track_window_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.min_support, 0.1f, 5.0f, "heading.min_support"));
  ICAM_RETURN_IF_BAD(check_range(p.min_quality, 0.0f, 1.0f, "heading.min_quality"));
  ICAM_RETURN_IF_BAD(check_range(p.motion_drift_rate_rps, 0.0f, deg_to_rad(1.0f), "heading.motion_drift_rate_rps"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.far_peak_confirm_scans), 1.0f, 50.0f, "heading.far_peak_confirm_scans"));
  ICAM_RETURN_IF_BAD(check_range(p.far_peak_agreement_rad, deg_to_rad(0.5f), deg_to_rad(5.0f), "heading.far_peak_agreement_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.slanted_min_quality, 0.05f, 1.0f, "heading.slanted_min_quality"));
  ICAM_RETURN_IF_BAD(check_range(p.slanted_agreement_rad, deg_to_rad(0.2f), deg_to_rad(3.0f), "heading.slanted_agreement_rad"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.slanted_min_sightings), 3.0f, 200.0f, "heading.slanted_min_sightings"));
  ICAM_RETURN_IF_BAD(check_range(p.slanted_track_window_rad, deg_to_rad(1.0f), deg_to_rad(20.0f), "heading.slanted_track_window_rad"));
  // A slanted wall must be able to lie farther than both windows from the axes (45 deg is
  // the farthest any direction is from them).
  if (p.learn_slanted_walls && p.track_window_rad + p.slanted_track_window_rad >= deg_to_rad(45.0f)) {
    return {ParamError::kInconsistent, "heading.slanted_track_window_rad"};
  }
  ICAM_RETURN_IF_BAD(check_range(p.rotation_search_rad, deg_to_rad(5.0f), deg_to_rad(89.0f), "heading.rotation_search_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.rotation_min_weight, 0.1f, 20.0f, "heading.rotation_min_weight"));
  ICAM_RETURN_IF_BAD(check_range(p.rotation_min_quality, 0.0f, 1.0f, "heading.rotation_min_quality"));
  // The second refinement pass must be narrower than the first.
  if (p.run_inlier_rad > p.run_max_deviation_rad) return {ParamError::kInconsistent, "heading.run_inlier_rad"};
  return {};
}

}  // namespace icam::heading
