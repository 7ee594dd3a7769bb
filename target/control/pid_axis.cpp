#include "target/control/pid_axis.h"

#include "target/control/angle.h"

namespace icam::control {

PidAxis::PidAxis(const PidAxisParams& params) : params_(params), rate_(params.derivative_filter_s) {}

float PidAxis::step(float setpoint, float measurement, float dt_s) {
  const float rate = rate_.update(measurement, dt_s);
  return step_error(setpoint - measurement, rate, dt_s);
}

float PidAxis::step_holding_integral(float setpoint, float measurement, float dt_s) {
  const float rate = rate_.update(measurement, dt_s);
  return step_error(setpoint - measurement, rate, dt_s, false);
}

float PidAxis::step_angle(float setpoint_rad, float measurement_rad, float dt_s) {
  // The last measurement lives in the filter; differencing on the circle needs it back.
  const float rate = rate_.primed()
                         ? rate_.update_delta(measurement_rad, angle_diff(measurement_rad, rate_.last()), dt_s)
                         : rate_.update(measurement_rad, dt_s);
  return step_error(angle_diff(setpoint_rad, measurement_rad), rate, dt_s);
}

void PidAxis::observe(float measurement, float dt_s) { rate_.update(measurement, dt_s); }

void PidAxis::observe_angle(float measurement_rad, float dt_s) {
  if (rate_.primed()) {
    rate_.update_delta(measurement_rad, angle_diff(measurement_rad, rate_.last()), dt_s);
  } else {
    rate_.update(measurement_rad, dt_s);
  }
}

float PidAxis::step_error(float error, float measured_rate, float dt_s, bool may_integrate) {
  const float p = params_.kp * error;
  const float d = -params_.kd_s * measured_rate;
  if (may_integrate && dt_s > 0.0f && params_.ki_per_s > 0.0f) {
    const float increment = params_.ki_per_s * error * dt_s;
    bool integrate = true;
    if (params_.anti_windup == AntiWindup::kConditionalIntegration) {
      // Would the output, with the integral as it stands, already be at a limit in the
      // direction this increment pushes? Then integrating only stores windup.
      const float unclamped = p + integral_ + d;
      if ((unclamped >= params_.out_max && increment > 0.0f) ||
          (unclamped <= params_.out_min && increment < 0.0f)) {
        integrate = false;
      }
    }
    if (integrate) {
      integral_ += increment;
      if (params_.anti_windup == AntiWindup::kConditionalIntegration) {
        integral_ = clampf(integral_, integral_min(), integral_max());
      }
    }
  }
  const float u = p + integral_ + d;
  const float out = clampf(u, params_.out_min, params_.out_max);
  saturated_ = out != u;
  last_output_ = out;
  return out;
}

void PidAxis::preset(float error, float output) {
  // The derivative memory continues from observe(); only the integral is chosen, so that
  // kp·error + I − kd·rate equals the output the vehicle has now.
  const float d = -params_.kd_s * rate_.rate();
  integral_ = clampf(output - params_.kp * error - d, integral_min(), integral_max());
  last_output_ = clampf(output, params_.out_min, params_.out_max);
  saturated_ = false;
}

float PidAxis::integral_min() const {
  return params_.out_min > -params_.integral_limit ? params_.out_min : -params_.integral_limit;
}

float PidAxis::integral_max() const {
  return params_.out_max < params_.integral_limit ? params_.out_max : params_.integral_limit;
}

void PidAxis::reset() {
  integral_ = 0.0f;
  last_output_ = 0.0f;
  saturated_ = false;
  rate_.reset();
}

}  // namespace icam::control
