// When the exploration is over: back at the start after a loop (the paper's experiments end
// when the loop closes), or a time or distance goal from the mission parameters.
// "A loop" means the vehicle first got farther than leave_distance_m from the start, then came
// back within return_radius_m; without the first condition the start itself would end it.
// The distance flown stands in for coverage: in corridors of a known width it is proportional
// to the area seen, and the nav board has no map to measure coverage on.
#pragma once
#include <stdint.h>

namespace icam::nav {

// Parameter table. 0 disables a goal.
struct MissionEndParams {
  float leave_distance_m = 5.0f;   // m, range [1, 100]
  float return_radius_m = 1.0f;    // m, range [0.2, 5]; < leave_distance_m
  float time_limit_s = 0.0f;       // s, range [0, 3600]
  float distance_limit_m = 0.0f;   // m, range [0, 10000]
};

// kAborted: ended from outside the exploration (the nav board's battery check); the others
// are the exploration's own goals.
enum class MissionEndReason : uint8_t { kNone, kLoopClosed, kTimeLimit, kDistanceLimit, kAborted };

class MissionEnd {
 public:
  explicit MissionEnd(const MissionEndParams& params = {}) : params_(params) {}

  void start(float x_m, float y_m);
  // One period; returns the reason the mission ends now (kNone while it goes on). Only the
  // flown periods count (the caller skips the pilot's).
  MissionEndReason update(float x_m, float y_m, float dt_s);

  bool left_start() const { return left_start_; }
  float elapsed_s() const { return static_cast<float>(elapsed_ms_) / 1000.0f; }
  float distance_flown_m() const { return flown_m_; }

 private:
  MissionEndParams params_;
  float start_x_m_ = 0.0f;
  float start_y_m_ = 0.0f;
  float last_x_m_ = 0.0f;
  float last_y_m_ = 0.0f;
  uint32_t elapsed_ms_ = 0;  // integer: 0.2 s added in float drifts off a round limit
  float flown_m_ = 0.0f;
  bool left_start_ = false;
};

}  // namespace icam::nav
