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

void VelocityEstimator::correct(Axis& a, float position_m, bool measured, bool attitude, bool new_position,
                                float position_dt_s) {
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
  {
    if (!attitude) {
      a.v_mps = differenced;  // nothing to propagate with: the difference alone
    } else {
      const float gap = differenced - a.v_mps;
      a.v_mps = clampf(a.v_mps + params_.pose_velocity_gain * gap, -params_.max_speed_mps, params_.max_speed_mps);
    }
  }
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

  bool new_position = true;
  float position_dt_s = dt_s;
  if (in.stamped) {
    new_position = !have_stamp_ || in.stamp_ms != last_stamp_ms_;
    if (have_stamp_ && new_position) position_dt_s = static_cast<float>(in.stamp_ms - last_stamp_ms_) * kSecondsPerMs;
    last_stamp_ms_ = in.stamp_ms;
    have_stamp_ = true;
  }
  correct(x_, in.x_m, in.x_measured, in.attitude_valid, new_position, position_dt_s);
  correct(y_, in.y_m, in.y_measured, in.attitude_valid, new_position, position_dt_s);
}

void VelocityEstimator::reset() {
  const float filter_s = params_.velocity_filter_s;
  x_ = Axis(filter_s);
  y_ = Axis(filter_s);
  have_stamp_ = false;
}

}  // namespace icam::control
