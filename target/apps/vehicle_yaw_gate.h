// The vehicle's own (IMU/magnetometer) yaw, as the SLAM board gets it in NavState, is a turn
// sensor for the heading prediction: its zero is its own, but its change between two scans is
// the vehicle's turn. It can also jump (a magnetometer re-zeroing, a fused heading reset): a
// change faster than the vehicle can turn is such a jump, counted and kept out of the
// prediction, so it cannot pick the wrong one of the heading histogram's 90° solutions.
// The bound is the turn plus what the reading wanders by on its own between two NavStates:
// the magnetometer's disturbance indoors and the reading's age (NavState carries the latest
// 20 Hz VehicleState, up to 50 ms older than its stamp, and the age differs between two).
// With the defaults a jump of more than 0.3 rad (17°) between scans 200 ms apart is counted,
// less a turn against it; a smaller one is not, and it cannot move the prediction out of the
// histogram's ±45° either. After a jump the new zero is taken as it is: later changes are turns again.
#pragma once
#include <stdint.h>

namespace icam::apps {

struct VehicleYawGateParams {
  // rad/s, range [0.2, 5]: the fastest the vehicle's yaw can really change (the yaw loop's
  // bound gives at most 0.66 rad/s in exp1's turns).
  float max_rate_rps = 1.0f;
  // rad, range [0, 0.3]: how far the reading may change beyond the turn without being a jump.
  // In faults_room_pilot_take_over a turn at 0.6 rad/s (0.12 rad in 200 ms) came with a
  // 0.205 rad change: 0.085 rad of wander (rig/devices/ar100b's disturbance: sd 0.12 rad,
  // correlation 4 s, so about 0.04 rad sd per 200 ms, plus the reading's age in the turn).
  float max_wander_rad = 0.1f;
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
