#include "target/control/attitude_mean.h"

#include <limits>

namespace icam::control {

void AttitudeMean::add(float roll_rad, float pitch_rad) {
  // A caller that never takes: the count saturates and the mean stays a mean.
  if (count_ == std::numeric_limits<uint16_t>::max()) return;
  roll_sum_rad_ += roll_rad;
  pitch_sum_rad_ += pitch_rad;
  ++count_;
}

bool AttitudeMean::take(float* roll_rad, float* pitch_rad) {
  if (count_ == 0) return false;
  const float n = static_cast<float>(count_);
  *roll_rad = roll_sum_rad_ / n;
  *pitch_rad = pitch_sum_rad_ / n;
  roll_sum_rad_ = 0.0f;
  pitch_sum_rad_ = 0.0f;
  count_ = 0;
  return true;
}

}  // namespace icam::control
