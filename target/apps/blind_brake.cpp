#include "target/apps/blind_brake.h"

#include <math.h>

namespace icam::apps {

BlindBrake::BlindBrake(const BlindBrakeParams& params) : params_(params) {}

void BlindBrake::start(float vx_mps, float vy_mps) {
  active_ = false;
  if (!(params_.gain_stick_per_mps > 0.0f) || !isfinite(vx_mps) || !isfinite(vy_mps)) return;
  if (sqrtf(vx_mps * vx_mps + vy_mps * vy_mps) < params_.stop_speed_mps) return;  // nothing to stop
  vx_mps_ = vx_mps;
  vy_mps_ = vy_mps;
  elapsed_s_ = 0.0f;
  active_ = true;
  ++brakes_;
}

bool BlindBrake::step(float yaw_rad, float dt_s, float* u_x, float* u_y) {
  if (!active_) return false;
  const float speed = sqrtf(vx_mps_ * vx_mps_ + vy_mps_ * vy_mps_);
  if (speed < params_.stop_speed_mps || elapsed_s_ >= params_.max_brake_s || !(dt_s > 0.0f) || !isfinite(yaw_rad)) {
    active_ = false;
    return false;
  }
  // World-frame stick against the velocity, bounded in magnitude.
  float ax = -params_.gain_stick_per_mps * vx_mps_;
  float ay = -params_.gain_stick_per_mps * vy_mps_;
  const float norm = sqrtf(ax * ax + ay * ay);
  if (norm > params_.max_stick && norm > 0.0f) {
    ax *= params_.max_stick / norm;
    ay *= params_.max_stick / norm;
  }
  // World → body: rotate by −yaw (as the horizontal cascade does).
  const float c = cosf(yaw_rad);
  const float s = sinf(yaw_rad);
  *u_x = c * ax + s * ay;
  *u_y = -s * ax + c * ay;
  // The prediction: this period's tilt decelerates the vehicle; it never reverses it.
  const float nvx = vx_mps_ + params_.accel_mps2_per_stick * ax * dt_s;
  const float nvy = vy_mps_ + params_.accel_mps2_per_stick * ay * dt_s;
  vx_mps_ = nvx * vx_mps_ > 0.0f ? nvx : 0.0f;
  vy_mps_ = nvy * vy_mps_ > 0.0f ? nvy : 0.0f;
  elapsed_s_ += dt_s;
  return true;
}

}  // namespace icam::apps
