#include "target/nav/param_check.h"

#include "target/control/angle.h"

namespace icam::nav {

using control::check_range;

#define ICAM_RETURN_IF_BAD(expr)      \
  do {                                \
    const ParamIssue issue_ = (expr); \
    if (!issue_.ok()) return issue_;  \
  } while (0)

namespace {
float as_float(uint16_t v) { return static_cast<float>(v); }
}  // namespace

ParamIssue check(const WallSensingParams& p) {
  ICAM_RETURN_IF_BAD(check_range(p.min_range_m, 0.0f, 0.5f, "walls.min_range_m"));
  ICAM_RETURN_IF_BAD(check_range(p.side_half_length_m, 0.2f, 3.0f, "walls.side_half_length_m"));
  ICAM_RETURN_IF_BAD(check_range(p.side_max_m, 1.0f, 10.0f, "walls.side_max_m"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.min_side_points), 1.0f, 200.0f, "walls.min_side_points"));
  ICAM_RETURN_IF_BAD(check_range(p.side_reference_quantile, 0.0f, 0.5f, "walls.side_reference_quantile"));
  ICAM_RETURN_IF_BAD(check_range(p.side_band_m, 0.05f, 0.5f, "walls.side_band_m"));
  ICAM_RETURN_IF_BAD(check_range(p.front_half_width_m, 0.3f, 2.0f, "walls.front_half_width_m"));
  ICAM_RETURN_IF_BAD(check_range(p.front_max_m, 1.0f, 30.0f, "walls.front_max_m"));
  ICAM_RETURN_IF_BAD(check_range(p.front_quantile, 0.0f, 0.5f, "walls.front_quantile"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.min_front_points), 1.0f, 100.0f, "walls.min_front_points"));
  ICAM_RETURN_IF_BAD(check_range(p.opening_depth_m, 1.0f, 10.0f, "walls.opening_depth_m"));
  ICAM_RETURN_IF_BAD(check_range(p.opening_from_m, -2.0f, 0.0f, "walls.opening_from_m"));
  ICAM_RETURN_IF_BAD(check_range(p.opening_to_m, 1.0f, 10.0f, "walls.opening_to_m"));
  ICAM_RETURN_IF_BAD(check_range(p.opening_bin_m, 0.02f, 0.5f, "walls.opening_bin_m"));
  ICAM_RETURN_IF_BAD(check_range(p.opening_min_width_m, 1.0f, 10.0f, "walls.opening_min_width_m"));
  ICAM_RETURN_IF_BAD(check_range(p.opening_min_seen_free, 0.0f, 1.0f, "walls.opening_min_seen_free"));
  ICAM_RETURN_IF_BAD(check_range(p.opening_edge_fit_m, 0.2f, 3.0f, "walls.opening_edge_fit_m"));
  ICAM_RETURN_IF_BAD(
      check_range(as_float(p.opening_edge_min_points), 2.0f, 200.0f, "walls.opening_edge_min_points"));
  ICAM_RETURN_IF_BAD(check_range(p.opening_check_m, 0.1f, 5.0f, "walls.opening_check_m"));
  ICAM_RETURN_IF_BAD(check_range(p.opening_continuation_tol_m, 0.02f, 1.0f, "walls.opening_continuation_tol_m"));
  ICAM_RETURN_IF_BAD(check_range(p.opening_max_continuation, 0.0f, 1.0f, "walls.opening_max_continuation"));
  if (p.opening_min_width_m > p.opening_to_m - p.opening_from_m) {
    return {ParamError::kInconsistent, "walls.opening_min_width_m"};  // could never be seen
  }
  return {};
}

ParamIssue check(const MissionEndParams& p) {
  ICAM_RETURN_IF_BAD(check_range(p.leave_distance_m, 1.0f, 100.0f, "end.leave_distance_m"));
  ICAM_RETURN_IF_BAD(check_range(p.return_radius_m, 0.2f, 5.0f, "end.return_radius_m"));
  ICAM_RETURN_IF_BAD(check_range(p.time_limit_s, 0.0f, 3600.0f, "end.time_limit_s"));
  ICAM_RETURN_IF_BAD(check_range(p.distance_limit_m, 0.0f, 10000.0f, "end.distance_limit_m"));
  if (p.return_radius_m >= p.leave_distance_m) return {ParamError::kInconsistent, "end.return_radius_m"};
  return {};
}

ParamIssue check(const WallFollowerParams& p) {
  ICAM_RETURN_IF_BAD(check_range(p.cruise_altitude_m, 0.5f, 3.0f, "nav.cruise_altitude_m"));
  ICAM_RETURN_IF_BAD(check_range(p.altitude_tolerance_m, 0.05f, 0.5f, "nav.altitude_tolerance_m"));
  ICAM_RETURN_IF_BAD(check_range(p.wall_distance_m, 1.0f, 3.0f, "nav.wall_distance_m"));
  ICAM_RETURN_IF_BAD(check_range(p.speed_mps, 0.1f, 1.0f, "nav.speed_mps"));
  ICAM_RETURN_IF_BAD(check_range(p.max_lateral_correction_m, 0.1f, 2.0f, "nav.max_lateral_correction_m"));
  ICAM_RETURN_IF_BAD(check_range(p.line_filter_s, 0.0f, 5.0f, "nav.line_filter_s"));
  ICAM_RETURN_IF_BAD(check_range(p.front_stop_m, 0.8f, 3.0f, "nav.front_stop_m"));
  ICAM_RETURN_IF_BAD(check_range(p.past_edge_m, 0.5f, 3.0f, "nav.past_edge_m"));
  ICAM_RETURN_IF_BAD(check_range(p.yaw_tolerance_rad, 0.01f, 0.2f, "nav.yaw_tolerance_rad"));
  ICAM_RETURN_IF_BAD(check_range(p.settle_yaw_rate_rps, 0.01f, 0.5f, "nav.settle_yaw_rate_rps"));
  ICAM_RETURN_IF_BAD(check_range(p.settle_speed_mps, 0.02f, 0.5f, "nav.settle_speed_mps"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.settle_periods), 1.0f, 50.0f, "nav.settle_periods"));
  ICAM_RETURN_IF_BAD(check_range(p.max_stop_s, 2.0f, 60.0f, "nav.max_stop_s"));
  ICAM_RETURN_IF_BAD(check_range(as_float(p.rearm_periods), 1.0f, 50.0f, "nav.rearm_periods"));
  ICAM_RETURN_IF_BAD(check_range(p.resume_hold_s, 0.0f, 10.0f, "nav.resume_hold_s"));
  ICAM_RETURN_IF_BAD(check_range(p.max_blind_s, 0.2f, 10.0f, "nav.max_blind_s"));
  ICAM_RETURN_IF_BAD(check_range(p.rate_filter_s, 0.0f, 2.0f, "nav.rate_filter_s"));
  ICAM_RETURN_IF_BAD(check_range(p.axis_offset_rad, -0.25f * control::kPi, 0.25f * control::kPi,
                                 "nav.axis_offset_rad"));
  ICAM_RETURN_IF_BAD(check(p.end));
  return {};
}

#undef ICAM_RETURN_IF_BAD

}  // namespace icam::nav
