#include "target/control/param_check.h"

#include <math.h>

namespace icam::control {

namespace {
// The ranges of the tables' comments.
constexpr float kMaxKp = 10.0f;
constexpr float kMaxKi = 5.0f;
constexpr float kMaxKd = 5.0f;
constexpr float kMaxDerivativeFilter_s = 2.0f;
constexpr float kMaxOutputMagnitude = 10.0f;
constexpr float kMaxDeadZoneEdge = 0.5f;
constexpr float kMinSpeed_mps = 0.1f;
constexpr float kMaxSpeed_mps = 2.0f;
constexpr float kMaxVelocityFilter_s = 1.0f;
constexpr float kMinStick = 0.1f;
constexpr float kMinDeadReckoningStick = 0.05f;
constexpr float kMinGravity_mps2 = 9.7f;
constexpr float kMaxGravity_mps2 = 9.9f;
constexpr float kMaxDrag_per_m = 2.0f;
constexpr float kMinDeadReckonedSpeed_mps = 0.5f;
constexpr float kMaxDeadReckonedSpeed_mps = 5.0f;
constexpr float kMinPoseVelocityGain = 0.05f;
constexpr float kMaxStick = 1.0f;
constexpr float kMinMaxDt_s = 0.2f;
constexpr float kMaxMaxDt_s = 5.0f;
constexpr float kMaxBlend_s = 5.0f;
}  // namespace

// The first failing issue wins, so the checks chain.
#define ICAM_RETURN_IF_BAD(expr)      \
  do {                                \
    const ParamIssue issue_ = (expr); \
    if (!issue_.ok()) return issue_;  \
  } while (0)

ParamIssue check_range(float value, float lo, float hi, const char* field) {
  if (!isfinite(value)) return {ParamError::kNotFinite, field};
  if (value < lo || value > hi) return {ParamError::kOutOfRange, field};
  return {};
}

ParamIssue check(const PidAxisParams& p, const char* field) {
  ICAM_RETURN_IF_BAD(check_range(p.kp, 0.0f, kMaxKp, field));
  ICAM_RETURN_IF_BAD(check_range(p.ki_per_s, 0.0f, kMaxKi, field));
  ICAM_RETURN_IF_BAD(check_range(p.kd_s, 0.0f, kMaxKd, field));
  ICAM_RETURN_IF_BAD(check_range(p.derivative_filter_s, 0.0f, kMaxDerivativeFilter_s, field));
  ICAM_RETURN_IF_BAD(check_range(p.out_min, -kMaxOutputMagnitude, 0.0f, field));
  ICAM_RETURN_IF_BAD(check_range(p.out_max, 0.0f, kMaxOutputMagnitude, field));
  ICAM_RETURN_IF_BAD(check_range(p.integral_limit, 0.0f, kMaxOutputMagnitude, field));
  if (!(p.out_min < p.out_max)) return {ParamError::kInconsistent, field};
  return {};
}

ParamIssue check(const DeadZoneParams& p, const char* field) {
  ICAM_RETURN_IF_BAD(check_range(p.lower_edge, -kMaxDeadZoneEdge, kMaxDeadZoneEdge, field));
  ICAM_RETURN_IF_BAD(check_range(p.upper_edge, -kMaxDeadZoneEdge, kMaxDeadZoneEdge, field));
  if (p.lower_edge > p.upper_edge) return {ParamError::kInconsistent, field};
  return {};
}

ParamIssue check(const VelocityEstimatorParams& p) {
  ICAM_RETURN_IF_BAD(check_range(p.velocity_filter_s, 0.0f, kMaxVelocityFilter_s,
                                 "horizontal.velocity_estimate.velocity_filter_s"));
  ICAM_RETURN_IF_BAD(check_range(p.gravity_mps2, kMinGravity_mps2, kMaxGravity_mps2,
                                 "horizontal.velocity_estimate.gravity_mps2"));
  ICAM_RETURN_IF_BAD(check_range(p.drag_per_m, 0.0f, kMaxDrag_per_m, "horizontal.velocity_estimate.drag_per_m"));
  ICAM_RETURN_IF_BAD(check_range(p.max_speed_mps, kMinDeadReckonedSpeed_mps, kMaxDeadReckonedSpeed_mps,
                                 "horizontal.velocity_estimate.max_speed_mps"));
  ICAM_RETURN_IF_BAD(check_range(p.pose_velocity_gain, kMinPoseVelocityGain, 1.0f,
                                 "horizontal.velocity_estimate.pose_velocity_gain"));
  return {};
}

ParamIssue check(const HorizontalCascadeParams& p) {
  ICAM_RETURN_IF_BAD(check(p.position, "horizontal.position"));
  ICAM_RETURN_IF_BAD(check(p.velocity, "horizontal.velocity"));
  ICAM_RETURN_IF_BAD(check_range(p.max_speed_mps, kMinSpeed_mps, kMaxSpeed_mps, "horizontal.max_speed_mps"));
  ICAM_RETURN_IF_BAD(check(p.velocity_estimate));
  ICAM_RETURN_IF_BAD(check_range(p.max_stick, kMinStick, kMaxStick, "horizontal.max_stick"));
  ICAM_RETURN_IF_BAD(check_range(p.dead_reckoning_max_stick, kMinDeadReckoningStick, kMaxStick,
                                 "horizontal.dead_reckoning_max_stick"));
  return {};
}

ParamIssue check(const FlightControllerParams& p) {
  ICAM_RETURN_IF_BAD(check(p.horizontal));
  ICAM_RETURN_IF_BAD(check(p.altitude, "altitude"));
  ICAM_RETURN_IF_BAD(check(p.climb_dead_zone, "climb_dead_zone"));
  ICAM_RETURN_IF_BAD(check(p.yaw, "yaw"));
  ICAM_RETURN_IF_BAD(check(p.yaw_dead_zone, "yaw_dead_zone"));
  ICAM_RETURN_IF_BAD(check_range(p.max_dt_s, kMinMaxDt_s, kMaxMaxDt_s, "max_dt_s"));
  ICAM_RETURN_IF_BAD(check_range(p.handover_blend_s, 0.0f, kMaxBlend_s, "handover_blend_s"));
  return {};
}

}  // namespace icam::control

#undef ICAM_RETURN_IF_BAD
