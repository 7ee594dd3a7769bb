// A filtered finite difference: the rate of a signal sampled at 5 Hz. Used for the derivative
// term (on the measurement, never on the error, so a setpoint step gives no kick) and for the
// horizontal velocity the cascade needs, which the SLAM board does not report.
//
// Differencing a 5 Hz position with centimetre noise gives ~0.1 m/s of rate noise, so the
// difference passes a first-order low-pass (time constant filter_s; 0 disables it).
#pragma once

namespace icam::control {

class DerivativeFilter {
 public:
  explicit DerivativeFilter(float filter_s = 0.0f) : filter_s_(filter_s) {}

  void set_filter(float filter_s) { filter_s_ = filter_s; }
  // Forgets the history: the next sample only sets the memory and reads a rate of 0.
  void reset() { primed_ = false; rate_ = 0.0f; }
  // Starts afresh from `value` with a known rate (the signal jumped: a jump is not a rate).
  void prime(float value, float rate) { last_ = value; rate_ = rate; primed_ = true; }
  // Feeds one sample taken dt_s after the previous one; returns the filtered rate (unit/s).
  // `delta` overrides value - previous when the caller knows better (angles on the circle).
  float update(float value, float dt_s);
  float update_delta(float value, float delta, float dt_s);
  float rate() const { return rate_; }
  float last() const { return last_; }
  bool primed() const { return primed_; }

 private:
  float filter_s_;
  float last_ = 0.0f;
  float rate_ = 0.0f;
  bool primed_ = false;
};

}  // namespace icam::control
