// What goes into and out of the flight controllers, shared with target/nav (which produces
// setpoints) and the nav board app (which sends sticks over the quad link).
#pragma once
#include <stdint.h>

namespace icam::control {

// Stick deflections for the AR100B's own attitude control, each in [-1, 1].
// Body frame: x forward, y left, z up; u_psi > 0 turns counter-clockwise.
struct Sticks {
  float u_x = 0.0f;
  float u_y = 0.0f;
  float u_z = 0.0f;
  float u_psi = 0.0f;
};

// The estimate the controllers act on, at 5 Hz: x/y from the SLAM board, z from the
// barometer, yaw from the laser heading (the magnetometer is unusable indoors).
struct Measurement {
  float x_m = 0.0f;
  float y_m = 0.0f;
  float z_m = 0.0f;
  float yaw_rad = 0.0f;
  // Whether the SLAM measured x / y this period (false: the position is its prediction, see
  // velocity_estimator.h), and the vehicle's attitude for dead reckoning.
  bool x_measured = true;
  bool y_measured = true;
  float roll_rad = 0.0f;
  float pitch_rad = 0.0f;
  bool attitude_valid = false;
  // The SLAM pose's stamp (ms, wraps): the velocity is differenced only on a new pose, over
  // the stamps' interval. stamped false: every period is a new position.
  uint32_t stamp_ms = 0;
  bool stamped = false;
  // How long ago (ms, this board's clock) the pose's scan was taken, as of this period: the
  // velocity estimator compares the pose's velocity with its own estimate over the same
  // interval, not with the current one (velocity_estimator.h). 0: taken now.
  uint32_t pose_age_ms = 0;
};

// World-frame setpoint. The horizontal part is a position plus a velocity feed-forward:
// nav flies "at this speed along the corridor" by setting the along-track position to the
// measured one and the feed-forward to the speed, and "hold here" with a zero feed-forward.
struct Setpoint {
  float x_m = 0.0f;
  float y_m = 0.0f;
  float vx_mps = 0.0f;
  float vy_mps = 0.0f;
  float z_m = 0.0f;
  float yaw_rad = 0.0f;
};

}  // namespace icam::control
