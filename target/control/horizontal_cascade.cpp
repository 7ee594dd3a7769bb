#include "target/control/horizontal_cascade.h"

#include <math.h>

#include "target/control/angle.h"


namespace icam::control {

namespace {
// Scales (a, b) down to length `limit` when longer; keeps the direction (a diagonal command
// must not become faster or steeper than an axis-aligned one).
void limit_norm(float* a, float* b, float limit) {
  const float n = sqrtf(*a * *a + *b * *b);
  if (n > limit && n > 0.0f) {
    const float s = limit / n;
    *a *= s;
    *b *= s;
  }
}
}  // namespace

HorizontalCascade::HorizontalCascade(const HorizontalCascadeParams& params)
    : params_(params),
      velocity_(params.velocity_estimate),
      pos_x_(params.position),
      pos_y_(params.position),
      vel_x_(params.velocity),
      vel_y_(params.velocity) {}

void HorizontalCascade::velocity_setpoint(const Setpoint& sp, const Measurement& m, float dt_s, float* vx_sp,
                                          float* vy_sp) {
  *vx_sp = sp.vx_mps + pos_x_.step(sp.x_m, m.x_m, dt_s);
  *vy_sp = sp.vy_mps + pos_y_.step(sp.y_m, m.y_m, dt_s);
  limit_norm(vx_sp, vy_sp, params_.max_speed_mps);
}

BodyStick HorizontalCascade::step(const Setpoint& sp, const Measurement& m, float dt_s) {
  float vx_sp = 0.0f;
  float vy_sp = 0.0f;
  velocity_setpoint(sp, m, dt_s, &vx_sp, &vy_sp);
  velocity_.update(m, dt_s);
  const float vx = velocity_.vx_mps();
  const float vy = velocity_.vy_mps();
  float ax = 0.0f;
  float ay = 0.0f;
  if (velocity_.x_dead_reckoning()) {
    ax = clampf(vel_x_.step_holding_integral(vx_sp, vx, dt_s), -params_.dead_reckoning_max_stick,
                params_.dead_reckoning_max_stick);
  } else {
    ax = vel_x_.step(vx_sp, vx, dt_s);
  }
  if (velocity_.y_dead_reckoning()) {
    ay = clampf(vel_y_.step_holding_integral(vy_sp, vy, dt_s), -params_.dead_reckoning_max_stick,
                params_.dead_reckoning_max_stick);
  } else {
    ay = vel_y_.step(vy_sp, vy, dt_s);
  }
  limit_norm(&ax, &ay, params_.max_stick);
  // World → body: rotate by −yaw.
  const float c = cosf(m.yaw_rad);
  const float s = sinf(m.yaw_rad);
  return BodyStick{c * ax + s * ay, -s * ax + c * ay};
}

void HorizontalCascade::observe(const Measurement& m, float dt_s) {
  velocity_.update(m, dt_s);
  pos_x_.observe(m.x_m, dt_s);
  pos_y_.observe(m.y_m, dt_s);
  vel_x_.observe(velocity_.vx_mps(), dt_s);
  vel_y_.observe(velocity_.vy_mps(), dt_s);
}

void HorizontalCascade::reset() {
  velocity_.reset();
  pos_x_.reset();
  pos_y_.reset();
  vel_x_.reset();
  vel_y_.reset();
}

}  // namespace icam::control
