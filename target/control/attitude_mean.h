// The mean of the attitude samples the vehicle reported since the last control period.
//
// Why: the velocity estimator (velocity_estimator.h) integrates the tilt force over a 0.2 s
// period; the AR100B reports its attitude at 20 Hz, four samples a period, each with its own
// noise (an IMU's few mrad). One sample per period integrates that noise at full weight: at
// 0.3 m/s the sustaining tilt is ~4 mrad, as small as the noise, and along an axis no wall
// measures (the hall) the position drifted by 5 % of the distance flown. The mean of the four
// halves the noise's weight and is the better estimate of the period's integral of the tilt.
// With no sample since the last take(), the caller keeps the latest state.
#pragma once
#include <stdint.h>

namespace icam::control {

class AttitudeMean {
 public:
  // One reported attitude (roll, pitch in radians).
  void add(float roll_rad, float pitch_rad);
  // The mean since the last take() (or since construction), then starts afresh. False (and
  // the outputs untouched) when no sample came.
  bool take(float* roll_rad, float* pitch_rad);
  uint16_t samples() const { return count_; }

 private:
  float roll_sum_rad_ = 0.0f;
  float pitch_sum_rad_ = 0.0f;
  uint16_t count_ = 0;
};

}  // namespace icam::control
