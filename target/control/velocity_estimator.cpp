#include "target/control/velocity_estimator.h"

#include <math.h>

#include "target/control/angle.h"

namespace icam::control {

namespace {
constexpr float kSecondsPerMs = 0.001f;
}  // namespace

VelocityEstimator::VelocityEstimator(const VelocityEstimatorParams& params)
    : params_(params), x_(params.velocity_filter_s), y_(params.velocity_filter_s) {}

void VelocityEstimator::propagate(Axis& a, float accel_mps2, float dt_s) {
  a.v_mps = clampf(a.v_mps + accel_mps2 * dt_s, -params_.max_speed_mps, params_.max_speed_mps);
}

float VelocityEstimator::estimate_over(const Axis& a, const float* ring_mps, uint32_t t0_ms, uint32_t t1_ms,
                                       bool* matched) const {
  *matched = true;
  if (!params_.match_pose_window) return a.v_mps;
  // The mean over [t0, t1] of the estimates joined by straight lines between the periods
  // (the pose's difference is the mean of the true velocity over its interval, not a sample).
  // Times relative to t0, signed: the clock may wrap.
  const int32_t window_ms = static_cast<int32_t>(t1_ms - t0_ms);
  float integral_m_ms = 0.0f;  // m/s · ms
  int32_t covered_ms = 0;
  for (uint8_t i = 1; i < history_.count; ++i) {  // oldest to newest pairs
    const uint8_t kb = static_cast<uint8_t>((history_.next + kHistoryPeriods - history_.count + i) % kHistoryPeriods);
    const uint8_t ka = static_cast<uint8_t>((kb + kHistoryPeriods - 1) % kHistoryPeriods);
    const int32_t ta = static_cast<int32_t>(history_.t_ms[ka] - t0_ms);
    const int32_t tb = static_cast<int32_t>(history_.t_ms[kb] - t0_ms);
    if (tb <= ta) continue;
    const int32_t lo = ta > 0 ? ta : 0;
    const int32_t hi = tb < window_ms ? tb : window_ms;
    if (hi <= lo) continue;
    const float span = static_cast<float>(tb - ta);
    const float v_lo = ring_mps[ka] + (ring_mps[kb] - ring_mps[ka]) * static_cast<float>(lo - ta) / span;
    const float v_hi = ring_mps[ka] + (ring_mps[kb] - ring_mps[ka]) * static_cast<float>(hi - ta) / span;
    integral_m_ms += 0.5f * (v_lo + v_hi) * static_cast<float>(hi - lo);
    covered_ms += hi - lo;
  }
  // Less than half the interval on record (older than the ring, or the first periods): the
  // current estimate is all there is.
  if (window_ms <= 0 || 2 * covered_ms < window_ms) {
    *matched = false;
    return a.v_mps;
  }
  return integral_m_ms / static_cast<float>(covered_ms);
}

void VelocityEstimator::correct(Axis& a, float* ring_mps, float position_m, bool measured, bool attitude,
                                bool new_position, float position_dt_s, uint32_t t0_ms, uint32_t t1_ms) {
  const bool was_measured = a.measured;
  a.measured = measured;
  if (!new_position) return;
  // A pose's difference is a velocity only when both poses measured the axis: the first
  // measured pose after dead reckoning carries the SLAM's correction, a jump, not a speed.
  const bool usable = measured && was_measured && a.last_pose_measured && a.diff.primed();
  a.last_pose_measured = measured;
  if (!usable) {
    a.diff.prime(position_m, a.v_mps);
    return;
  }
  const float differenced = a.diff.update(position_m, position_dt_s);
  if (!attitude) {
    a.v_mps = differenced;  // nothing to propagate with: the difference alone
    return;
  }
  bool matched = true;
  const float estimated = estimate_over(a, ring_mps, t0_ms, t1_ms, &matched);
  if (!matched) ++unmatched_poses_;
  const float before = a.v_mps;
  a.v_mps = clampf(a.v_mps + params_.pose_velocity_gain * (differenced - estimated), -params_.max_speed_mps,
                   params_.max_speed_mps);
  // The past estimates take the same correction: the next pose's interval overlaps periods
  // before this one, which must not count the gap again.
  const float shift_mps = a.v_mps - before;
  for (uint8_t k = 0; k < kHistoryPeriods; ++k) ring_mps[k] += shift_mps;
}

void VelocityEstimator::record() {
  history_.t_ms[history_.next] = clock_ms_;
  history_.vx_mps[history_.next] = x_.v_mps;
  history_.vy_mps[history_.next] = y_.v_mps;
  history_.next = static_cast<uint8_t>((history_.next + 1) % kHistoryPeriods);
  if (history_.count < kHistoryPeriods) ++history_.count;
}

void VelocityEstimator::update(const VelocityInput& in, float dt_s) {
  // The model's acceleration at the last velocity: tilt force in the world frame minus friction.
  float ax = 0.0f;
  float ay = 0.0f;
  if (in.attitude_valid) {
    const float body_x = params_.gravity_mps2 * tanf(in.pitch_rad);
    const float body_y = -params_.gravity_mps2 * tanf(in.roll_rad);
    const float c = cosf(in.yaw_rad);
    const float s = sinf(in.yaw_rad);
    ax = c * body_x - s * body_y;
    ay = s * body_x + c * body_y;
  }
  const float speed = sqrtf(x_.v_mps * x_.v_mps + y_.v_mps * y_.v_mps);
  ax -= params_.drag_per_m * speed * x_.v_mps;
  ay -= params_.drag_per_m * speed * y_.v_mps;
  // Without the attitude a measured axis holds its differenced pose between poses (friction
  // alone is no model of a vehicle that is being flown); an unmeasured one decays by it.
  if (in.attitude_valid || !in.x_measured) propagate(x_, ax, dt_s);
  if (in.attitude_valid || !in.y_measured) propagate(y_, ay, dt_s);

  clock_ms_ += static_cast<uint32_t>(lroundf(dt_s / kSecondsPerMs));
  record();

  bool new_position = true;
  uint32_t position_dt_ms = static_cast<uint32_t>(lroundf(dt_s / kSecondsPerMs));
  if (in.stamped) {
    new_position = !have_stamp_ || in.stamp_ms != last_stamp_ms_;
    if (have_stamp_ && new_position) position_dt_ms = in.stamp_ms - last_stamp_ms_;
    last_stamp_ms_ = in.stamp_ms;
    have_stamp_ = true;
  }
  const float position_dt_s = static_cast<float>(position_dt_ms) * kSecondsPerMs;
  // The pose's interval on this estimator's clock: it ended pose_age_ms ago.
  const uint32_t t1_ms = clock_ms_ - in.pose_age_ms;
  const uint32_t t0_ms = t1_ms - position_dt_ms;
  correct(x_, history_.vx_mps, in.x_m, in.x_measured, in.attitude_valid, new_position, position_dt_s, t0_ms, t1_ms);
  correct(y_, history_.vy_mps, in.y_m, in.y_measured, in.attitude_valid, new_position, position_dt_s, t0_ms, t1_ms);
}

void VelocityEstimator::reset() {
  const float filter_s = params_.velocity_filter_s;
  x_ = Axis(filter_s);
  y_ = Axis(filter_s);
  have_stamp_ = false;
  history_ = History{};
  clock_ms_ = 0;
}

}  // namespace icam::control
