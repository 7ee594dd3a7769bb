// The vehicle's own (IMU/magnetometer) yaw, as the SLAM board gets it in NavState, is a turn
// sensor for the heading prediction: its zero is its own, but its change between two scans is
// the vehicle's turn. It can also jump (a magnetometer re-zeroing, a fused heading reset): a
// change faster than the vehicle can turn is such a jump, counted and kept out of the
// prediction, so it cannot pick the wrong one of the heading histogram's 90° solutions.
// After a jump the new zero is taken as it is: later changes are turns again.
#pragma once
#include <stdint.h>

namespace icam::apps {

struct VehicleYawGateParams {
  // rad/s, range [0.2, 5]: the fastest the vehicle's yaw can really change (the yaw loop's
  // bound gives at most 0.66 rad/s in exp1's turns).
  float max_rate_rps = 1.0f;
};

class VehicleYawGate {
 public:
  explicit VehicleYawGate(const VehicleYawGateParams& params = {}) : params_(params) {}

  // One reading: the IMU yaw and the NavState stamp it came with (the nav board's clock,
  // when the yaw was read). Returns the yaw change since the previous reading to add to the
  // prediction, wrapped into [-pi, pi]: 0 for the first reading after reset() and for a jump.
  float on_reading(int16_t yaw_mrad, uint32_t stamp_ms);
  // No fresh reading (NavState stale, prediction off): the next reading starts afresh.
  void reset() { have_previous_ = false; }

  uint32_t jumps() const { return jumps_; }

 private:
  VehicleYawGateParams params_;
  int16_t previous_yaw_mrad_ = 0;
  uint32_t previous_stamp_ms_ = 0;
  bool have_previous_ = false;
  uint32_t jumps_ = 0;
};

}  // namespace icam::apps
