// x/y control: a position → velocity → stick cascade in the world frame, rotated into the
// body frame by the estimated yaw.
//
// Why a cascade: from stick to position the AR100B is close to a double integrator at low
// speed (tilt → force → acceleration; the quadratic drag is negligible below 0.5 m/s), which a
// single PID at 5 Hz with a laggy position holds only with little margin. The inner loop makes
// it a velocity servo (the integral there absorbs air flow near walls, which is fixed in the
// world, hence world-frame integrators); the outer P loop turns position error into a bounded
// speed, so a large step never flies faster than max_speed_mps.
// The velocity is the filtered difference of the SLAM position on an axis the SLAM measured,
// dead reckoning from the attitude on one it did not (velocity_estimator.h). On a
// dead-reckoned axis the velocity integral is held (the trim it stores was learnt against
// measurements; an estimate must not rewrite it) and the stick is bounded tighter
// (dead_reckoning_max_stick): the loop still brakes and holds the speed, but an error of the
// estimate cannot tilt the vehicle far.
#pragma once

#include "target/control/control_types.h"
#include "target/control/derivative_filter.h"
#include "target/control/pid_axis.h"
#include "target/control/velocity_estimator.h"

namespace icam::control {

// Parameter table of the cascade (the same gains for world x and world y).
struct HorizontalCascadeParams {
  // Outer loop: position error (m) → velocity correction (m/s). P only: the inner integral
  // already removes steady offsets.
  PidAxisParams position{0.6f, 0.0f, 0.0f, 0.0f, -0.5f, 0.5f, AntiWindup::kConditionalIntegration};
  // Inner loop: velocity error (m/s) → stick. Limits bound the tilt (±0.5 stick ≈ ±9°).
  PidAxisParams velocity{0.5f, 0.15f, 0.0f, 0.0f, -0.5f, 0.5f, AntiWindup::kConditionalIntegration, 0.2f};
  float max_speed_mps = 0.5f;        // m/s, range [0.1, 2]: bound of |velocity setpoint|
  VelocityEstimatorParams velocity_estimate{};
  float max_stick = 0.5f;            // stick, range [0.1, 1]: bound of |(u_x, u_y)|
  // stick, range [0.05, 1]: bound of a dead-reckoned axis' stick. 0.25 (~4.4° of tilt) holds
  // 1.2 m/s against the friction and brakes 0.5 m/s in under 1 s, ample for cruise at
  // 0.3 m/s, while a wrong estimate can do no more than that.
  float dead_reckoning_max_stick = 0.25f;
};

struct BodyStick {
  float u_x = 0.0f;
  float u_y = 0.0f;
};

class HorizontalCascade {
 public:
  explicit HorizontalCascade(const HorizontalCascadeParams& params = {});

  BodyStick step(const Setpoint& sp, const Measurement& m, float dt_s);
  // Keeps the velocity estimate current while the pilot flies.
  void observe(const Measurement& m, float dt_s);
  void reset();

  float vx_mps() const { return velocity_.vx_mps(); }
  float vy_mps() const { return velocity_.vy_mps(); }
  const VelocityEstimator& velocity() const { return velocity_; }

 private:
  void velocity_setpoint(const Setpoint& sp, const Measurement& m, float dt_s, float* vx_sp, float* vy_sp);

  HorizontalCascadeParams params_;

  VelocityEstimator velocity_;
  PidAxis pos_x_;
  PidAxis pos_y_;
  PidAxis vel_x_;
  PidAxis vel_y_;
};

}  // namespace icam::control
