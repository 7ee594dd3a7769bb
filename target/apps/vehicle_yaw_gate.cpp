#include "target/apps/vehicle_yaw_gate.h"

#include <math.h>

namespace icam::apps {

namespace {
constexpr float kHalfTurnRad = 3.14159265359f;
constexpr float kRadPerMrad = 0.001f;
constexpr float kSecondsPerMs = 0.001f;
}  // namespace

float VehicleYawGate::on_reading(int16_t yaw_mrad, uint32_t stamp_ms) {
  float accepted_rad = 0.0f;
  if (have_previous_) {
    float delta_rad = static_cast<float>(yaw_mrad - previous_yaw_mrad_) * kRadPerMrad;
    while (delta_rad > kHalfTurnRad) delta_rad -= 2.0f * kHalfTurnRad;
    while (delta_rad < -kHalfTurnRad) delta_rad += 2.0f * kHalfTurnRad;
    // Timed by the NavState stamps, not by the scans: two scans close together may carry
    // yaws a whole NavState period apart.
    const float dt_s = static_cast<float>(stamp_ms - previous_stamp_ms_) * kSecondsPerMs;
    const float max_rad = params_.max_rate_rps * dt_s + params_.max_wander_rad;
    if (fabsf(delta_rad) <= max_rad) {
      accepted_rad = delta_rad;
    } else {
      ++jumps_;
    }
  }
  previous_stamp_ms_ = stamp_ms;
  previous_yaw_mrad_ = yaw_mrad;
  have_previous_ = true;
  return accepted_rad;
}

}  // namespace icam::apps
