// The exploration strategy of the paper (section 5): follow the wall on the left at a set
// distance and speed; when a wall blocks the way, stop and turn right on the spot; when the
// left wall ends in an opening wide enough, fly past its edge and turn left into it; end when
// back at the start after a loop (or at a time or distance goal). Runs at 5 Hz on the nav
// board and produces the controllers' setpoints.
//
// Geometry: the orthogonal SLAM's world axes are the walls' directions, so the vehicle flies
// along one of four axis yaws (axis_offset_rad + k·90°). In the corridor frame of that axis,
// "along" is the flight direction and "cross" points to the left wall. Following holds a
// world line parallel to the wall, `wall_distance_m` from it: the setpoint is the measured
// along-track position plus a speed feed-forward, and that line across; while the wall is not
// seen (passing an opening, entering one) the line is kept, so the vehicle flies straight.
//
// Override: while the vehicle reports manual, nothing is commanded but the estimates go on;
// when control comes back the nav holds where the vehicle is for resume_hold_s (and flags
// `handover` once, so the app starts the controllers bumpless), then resumes.
#pragma once
#include <stdint.h>

#include "target/control/control_types.h"
#include "target/control/derivative_filter.h"
#include "target/nav/mission_end.h"
#include "target/nav/mission_phase.h"
#include "target/nav/wall_sensing.h"

namespace icam::nav {

// Parameter table (metres, seconds, radians; periods are 5 Hz controller periods).
struct WallFollowerParams {
  float cruise_altitude_m = 1.0f;         // range [0.5, 3]: above furniture, below the ceiling
  float altitude_tolerance_m = 0.15f;     // range [0.05, 0.5]: takeoff is over within it
  float wall_distance_m = 1.75f;          // range [1, 3]: in a 4 m corridor, near its middle
  float speed_mps = 0.3f;                 // range [0.1, 1]
  float max_lateral_correction_m = 0.75f; // range [0.1, 2]: bound of one period's line shift
  float line_filter_s = 0.6f;             // range [0, 5]: smooths the wall distance's noise
  float front_stop_m = 1.75f;             // range [0.8, 3]: < corridor width − wall distance
  float past_edge_m = 1.75f;              // range [0.5, 3]: beyond the edge before turning left
                                          //   (= the distance to the new left wall after it)
  float yaw_tolerance_rad = 0.05f;        // range [0.01, 0.2] (~3°)
  float settle_yaw_rate_rps = 0.05f;      // range [0.01, 0.5]
  float settle_speed_mps = 0.08f;         // range [0.02, 0.5]
  uint16_t settle_periods = 5;            // range [1, 50]: 1 s within the tolerances
  // s, range [2, 60]: the stop before a turn lasts at most this long. A speed that never
  // reads settled (a limit cycle of the velocity loop, a steady draught, a biased estimate)
  // must not hang the mission in a hover (the hall once held 75 s): past it the turn starts
  // anyway, and stop_timeouts() counts it. 10 s is five times a normal stop.
  float max_stop_s = 10.0f;
  uint16_t rearm_periods = 5;             // range [1, 50]: wall seen this long before an
                                          //   opening counts (not the one just turned into)
  float resume_hold_s = 2.0f;             // range [0, 10]: hold after the pilot gives back
  float max_blind_s = 2.0f;               // range [0.2, 10]: no wall report this long → hold
  float rate_filter_s = 0.4f;             // range [0, 2]: low-pass of nav's speed/yaw rate
  float axis_offset_rad = 0.0f;           // range [-pi/4, pi/4]: yaw of the walls' x axis
  MissionEndParams end{};
};

// One 5 Hz input: the pose estimate (SLAM board), the barometric altitude, the latest wall
// report (SLAM board, fresh or not) and whether the pilot has the sticks (quad link).
struct NavInput {
  float x_m = 0.0f;
  float y_m = 0.0f;
  float yaw_rad = 0.0f;
  float z_m = 0.0f;
  WallReport walls{};
  bool walls_fresh = false;
  bool manual = false;
  // For the controllers (control::Measurement): which axes the SLAM measured, and the
  // vehicle's attitude (quad link) to dead-reckon the others.
  bool x_measured = true;
  bool y_measured = true;
  float roll_rad = 0.0f;
  float pitch_rad = 0.0f;
  bool attitude_valid = false;
  uint32_t pose_stamp_ms = 0;  // the SLAM pose's scan stamp (ms, wraps)
  bool pose_stamped = false;
  uint32_t pose_age_ms = 0;    // ms: how long ago that scan was taken (control::Measurement)
  // The controllers' velocity estimate (the autopilot fills it in): the follower's stop test
  // uses it when valid. Its own difference of the pose reads 2v, 0, 2v, 0 when the pose comes
  // every other period (the URG-04LX), and the SLAM's centimetres of noise over 0.2 s: a
  // vehicle at rest never looked settled.
  float vx_mps = 0.0f;
  float vy_mps = 0.0f;
  bool velocity_valid = false;
};

struct NavOutput {
  control::Setpoint setpoint{};
  MissionPhase phase = MissionPhase::kHold;
  bool commanding = false;  // false: the pilot flies; send no sticks
  bool turning = false;     // the SLAM board pauses mapping
  bool handover = false;    // this is the first period after the pilot gave control back
  MissionEndReason end_reason = MissionEndReason::kNone;
};

class WallFollower {
 public:
  explicit WallFollower(const WallFollowerParams& params = {});

  // A new mission from the current pose: take off over it, then follow the wall along the
  // axis nearest to the current yaw. step() calls it on its first period if nobody did.
  void start(const NavInput& in);
  // One 5 Hz period. An input with a non-finite pose or altitude, or dt_s <= 0, changes
  // nothing: the previous output is repeated and the input counted in rejected_inputs().
  NavOutput step(const NavInput& in, float dt_s);
  uint32_t rejected_inputs() const { return rejected_inputs_; }
  // Stops before a turn that had not settled after max_stop_s (the turn started anyway).
  uint32_t stop_timeouts() const { return stop_timeouts_; }
  // Ends the mission now for a reason from outside the exploration (a critical battery):
  // from the next step() on it holds where the vehicle is, as after any other end (kDone),
  // and reports `reason`. A mission already over keeps its reason.
  void end_now(const NavInput& in, MissionEndReason reason);

  MissionPhase phase() const { return phase_; }
  // The yaw of the axis flown along (or turned to): the SLAM board rotates the scan by
  // (yaw − axis_yaw_rad()) before sensing the walls.
  float axis_yaw_rad() const;
  const MissionEnd& mission_end() const { return end_; }

 private:
  enum class Stage : uint8_t { kNone, kToEdge, kStopping, kRotating };

  struct Frame {  // the corridor frame of the current axis
    float ax, ay;  // along unit vector (world)
    float nx, ny;  // left unit vector (world)
  };
  Frame frame() const;
  float along(const NavInput& in) const;
  float cross(const NavInput& in) const;

  void enter_follow(const NavInput& in);
  void enter_hold(const NavInput& in, MissionPhase resume, bool until_walls);
  void begin_turn(const NavInput& in, MissionPhase turn, float hold_along);
  void snap_axis_to(float yaw_rad);
  void update_line(const NavInput& in);
  bool settled_yaw(const NavInput& in);
  bool settled_stop(const NavInput& in);

  NavOutput step_valid(const NavInput& in, float dt_s);
  control::Setpoint follow_setpoint(const NavInput& in) const;
  control::Setpoint hold_setpoint() const;
  void step_follow(const NavInput& in, NavOutput* out);
  void step_turn(const NavInput& in, float dt_s, NavOutput* out);

  WallFollowerParams params_;
  MissionEnd end_;
  control::DerivativeFilter vx_;
  control::DerivativeFilter vy_;
  control::DerivativeFilter yaw_rate_;

  MissionPhase phase_ = MissionPhase::kHold;
  MissionPhase resume_phase_ = MissionPhase::kFollow;
  MissionEndReason end_reason_ = MissionEndReason::kNone;
  Stage stage_ = Stage::kNone;
  int8_t axis_index_ = 0;          // axis yaw = axis_offset + axis_index·90°
  float line_cross_m_ = 0.0f;      // the followed line's cross coordinate (corridor frame)
  float turn_along_m_ = 0.0f;      // along coordinate of the left-turn point
  control::Setpoint hold_{};       // used by hold, done, stopping and rotating
  // Timers in integer milliseconds: 0.2 s periods summed in float miss round limits by an ulp.
  int32_t hold_left_ms_ = 0;
  bool hold_until_walls_ = false;
  uint16_t wall_seen_periods_ = 0;
  bool opening_armed_ = false;
  uint16_t settle_count_ = 0;
  int32_t stop_ms_ = 0;  // time in the stopping stage of this turn
  uint32_t stop_timeouts_ = 0;
  int32_t blind_ms_ = 0;
  bool manual_ = false;
  bool started_ = false;
  NavOutput last_out_{};
  uint32_t rejected_inputs_ = 0;
};

}  // namespace icam::nav
