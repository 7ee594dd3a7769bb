// One axis of the decoupled control (paper, section 3: the model is linearised and decoupled,
// and each axis gets a classical linear controller): PI-D with the derivative on the
// measurement, output limits and anti-windup.
//
//   u = kp·e + I − kd·d(measurement)/dt,   I += ki·e·dt   (only when allowed, see below)
//
// Anti-windup by conditional integration (clamping): the integral does not grow while the
// output sits at a limit and the error would push it further into that limit, and the integral
// itself never leaves the output range (or the tighter integral_limit). Chosen over back-calculation because it needs no
// tracking gain to tune and, at 5 Hz with saturation lasting seconds (a 90° turn, a climb),
// it stops the windup at once; the integral still unwinds as soon as the error changes sign.
#pragma once
#include <stdint.h>

#include "target/control/derivative_filter.h"

namespace icam::control {

enum class AntiWindup : uint8_t {
  kConditionalIntegration,  // the default and the only mode for flight
  kOff,                     // plain integration; kept for comparison tests and identification
};

// Parameter table of one axis. Units: "unit" is the axis' measurement (m, rad, m/s), "out"
// the output (a normalised command or a velocity).
struct PidAxisParams {
  float kp = 1.0f;                 // out/unit, range [0, 10]
  float ki_per_s = 0.0f;           // out/(unit·s), range [0, 5]; 0 gives a P-D controller
  float kd_s = 0.0f;               // out·s/unit, range [0, 5]; acts on the measurement only
  float derivative_filter_s = 0.2f;  // s, range [0, 2]: low-pass on the measured rate
  float out_min = -1.0f;           // out, range [-10, 0]
  float out_max = 1.0f;            // out, range [0, 10]
  AntiWindup anti_windup = AntiWindup::kConditionalIntegration;
  // out, range [0, 10]: |integral| bound, below the output range where a trim needs less
  // than full authority (e.g. x/y: air flow needs ~0.1 stick; a vehicle standing on the floor
  // must not store 0.5 stick of tilt for the moment it lifts off).
  float integral_limit = 10.0f;
};

class PidAxis {
 public:
  explicit PidAxis(const PidAxisParams& params = {});

  // One controller period on a linear axis (metres, m/s).
  float step(float setpoint, float measurement, float dt_s);
  // The same with the integral held where it is (the measurement is an estimate that must
  // not teach the trim: a dead-reckoned velocity).
  float step_holding_integral(float setpoint, float measurement, float dt_s);
  // One period on an angular axis: the error and the measured change are taken on the circle.
  float step_angle(float setpoint_rad, float measurement_rad, float dt_s);
  // Keeps the derivative memory current without acting (the pilot flies).
  void observe(float measurement, float dt_s);
  void observe_angle(float measurement_rad, float dt_s);

  // Bumpless transfer: a step() whose error is `error` (setpoint − measurement) returns
  // `output` (the integral absorbs the difference; clamped to the output range).
  void preset(float error, float output);
  void reset();  // integral 0, derivative history forgotten

  float integral() const { return integral_; }
  float last_output() const { return last_output_; }
  bool saturated() const { return saturated_; }
  const PidAxisParams& params() const { return params_; }

 private:
  float step_error(float error, float measured_rate, float dt_s, bool may_integrate = true);
  float integral_min() const;
  float integral_max() const;

  PidAxisParams params_;
  DerivativeFilter rate_;
  float integral_ = 0.0f;
  float last_output_ = 0.0f;
  bool saturated_ = false;
};

}  // namespace icam::control
