// The nav board's safe state when the pose is lost in flight: brake, then hover.
//
// Why: the hover sticks are zero tilt, not a brake. At the mission's 0.3 m/s the AR100B's drag
// alone takes many seconds to stop it (faults_room_stuck_ranges_long: 1.6 m coasted in 8 s
// blind), farther than the SLAM's search finds when the scans return, and towards whatever is
// ahead. With no position, the velocity the controllers had at the loss is the best there is:
// tilt against it, as the velocity loop would (the same gain), while a model of the vehicle
// (acceleration per stick) predicts the velocity falling; once the prediction is below
// stop_speed_mps or after max_brake_s, hover. Open loop, so it is bounded in tilt and time:
// a wrong last velocity costs at most max_stick for max_brake_s.
#pragma once
#include <stdint.h>

namespace icam::apps {

struct BlindBrakeParams {
  // stick per m/s, range [0, 2]: the velocity loop's gain (FlightControllerParams velocity
  // kp); 0 disables the brake (hover at once).
  float gain_stick_per_mps = 0.5f;
  float max_stick = 0.3f;             // stick, range [0, 0.5]: bound of |(u_x, u_y)| (0.5 ≈ 9°)
  // m/s² per unit stick, range [0.5, 10]: the AR100B's full stick is about 17.5° of tilt,
  // g·tan(17.5°) = 3.1 m/s²; small tilts are close to linear in the stick.
  float accel_mps2_per_stick = 3.1f;
  float stop_speed_mps = 0.03f;       // m/s, range [0.005, 0.2]: predicted speed that ends it
  float max_brake_s = 3.0f;           // s, range [0, 10]: never longer than this
};

class BlindBrake {
 public:
  explicit BlindBrake(const BlindBrakeParams& params = {});

  // The pose was lost; vx/vy: the world-frame velocity the controllers had (m/s).
  void start(float vx_mps, float vy_mps);
  // One control period of dt_s at the vehicle's yaw_rad: the body-frame tilt sticks against
  // the predicted velocity. Returns false (sticks untouched) when not braking (any more).
  bool step(float yaw_rad, float dt_s, float* u_x, float* u_y);
  void stop() { active_ = false; }
  bool active() const { return active_; }
  uint32_t brakes() const { return brakes_; }  // times a brake started

 private:
  BlindBrakeParams params_;
  float vx_mps_ = 0.0f;  // predicted world-frame velocity
  float vy_mps_ = 0.0f;
  float elapsed_s_ = 0.0f;
  bool active_ = false;
  uint32_t brakes_ = 0;
};

}  // namespace icam::apps
