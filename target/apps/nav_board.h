// The navigation board's application: the quad link to the AR100B, the board link from the
// SLAM board, and nav::Autopilot (left-wall following → controllers → sticks) at 5 Hz. One
// step(now) loop over its HAL, the same on a board and on the host.
//
// Safe states: a Pose flagged not valid (the SLAM board's laser fault: at once), no
// valid pose from the SLAM board for boardlink::kPoseTimeoutMs → in flight, first a brake
// against the velocity the controllers had (BlindBrake), then hover; no vehicle state
// for vehicle_timeout_ms → hover sticks (zero tilt, zero climb, zero turn), commands and
// heartbeats go on (quad link README); the pilot overriding → nothing commanded, estimates
// kept, bumpless resume when given back (both in nav::Autopilot).
//
// Vehicle faults (VehicleHealth, counted and sent to the SLAM board in NavFaults at 1 Hz for
// its telemetry): a frozen barometer → the altitude loop is given its own reference as the
// altitude (zero error: it holds the climb trim it learnt instead of winding up on a value
// that does not move) and the mission goes on on the laser; a low battery → reported; a
// critical battery → the mission ends (MissionState aborted) and the vehicle holds where it
// is; a pilot take-over → counted, with the time in manual.
#pragma once
#include <stdint.h>

#include "protocol/boardlink/receiver.h"
#include "target/apps/blind_brake.h"
#include "target/apps/period.h"
#include "target/apps/vehicle_health.h"
#include "target/drivers/framed_port/framed_port.h"
#include "target/control/flight_controller.h"
#include "target/drivers/quadlink/quadlink_client.h"
#include "target/control/attitude_mean.h"
#include "target/hal/clock.h"
#include "target/hal/uart.h"
#include "target/nav/autopilot.h"

namespace icam::apps {

struct NavBoardParams {
  control::FlightControllerParams control{};
  nav::WallFollowerParams follow{};
  uint32_t control_period_ms = 200;     // ms: the paper's 5 Hz
  uint32_t vehicle_timeout_ms = 500;    // ms: quadlink README "Link loss", ICAM side
  uint32_t walls_fresh_ms = 450;        // ms: a wall report older than this is not fresh
  // ms, range [0, 1000]: from a pose's scan (its stamp, on the SLAM board's clock) to the
  // pose's arrival here; with the time since the arrival it is the pose's age, which the
  // velocity estimator needs to compare the pose's velocity with its own over the same
  // interval (control/velocity_estimator.h). The boards' clocks are not synchronised, so it is
  // a parameter: the scan's transfer plus the SLAM step.
  uint32_t pose_latency_ms = 0;
  uint32_t start_delay_ms = 1000;       // ms: wait for the first pose and state before take-off
  uint32_t vehicle_line_idle_ms = 20;   // ms: > one 106 B frame at 57600 8N1 (18.4 ms)
  VehicleHealthParams health{};         // barometer, battery and pilot checks
  BlindBrakeParams brake{};             // the brake when the pose is lost in flight
};

class NavBoard final : private boardlink::Handler {
 public:
  NavBoard(const NavBoardParams& params, hal::Uart& vehicle, hal::Uart& board_link,
           const hal::Clock& clock);
  NavBoard(const NavBoard&) = delete;
  NavBoard& operator=(const NavBoard&) = delete;

  void step();

  nav::MissionPhase phase() const { return autopilot_.follower().phase(); }
  bool mission_complete() const { return mission_complete_; }
  const control::Sticks& last_sticks() const { return sticks_; }
  const drivers::QuadLinkClient& vehicle_link() const { return vehicle_; }
  const VehicleHealth& health() const { return health_; }
  const BlindBrake& brake() const { return brake_; }
  bool mission_aborted() const { return mission_aborted_; }

 private:
  // boardlink::Handler
  void on_pose(const boardlink::Pose& m) override;
  void on_walls(const boardlink::Walls& m) override;

  void read_board_link();
  void control_period(uint32_t now_ms);
  nav::NavInput nav_input(uint32_t now_ms, bool manual) const;
  void send_nav_state(uint32_t now_ms, const nav::NavOutput& out, bool vehicle_ok, bool manual);
  void check_vehicle_state(uint32_t now_ms);
  void send_nav_faults(uint32_t now_ms);

  NavBoardParams params_;
  hal::Uart& board_uart_;
  const hal::Clock& clock_;
  nav::Autopilot autopilot_;
  drivers::QuadLinkClient vehicle_;
  boardlink::Receiver board_rx_;
  drivers::FramedPort board_tx_;  // the board link: whole frames out, idle line detected in
  Period control_;
  Period heartbeat_;
  Period faults_;
  VehicleHealth health_;
  uint32_t states_checked_ = 0;     // VehicleStates VehicleHealth has seen
  control::AttitudeMean attitude_mean_;  // the attitudes reported since the last control period
  float altitude_ref_m_ = 0.0f;     // the altitude setpoint of the last period
  BlindBrake brake_;
  bool pose_was_ok_ = false;        // the last period had a pose
  float brake_yaw_rad_ = 0.0f;      // the laser yaw when the pose was lost
  int16_t brake_imu_yaw_mrad_ = 0;  // the vehicle's IMU yaw then (its changes turn the brake)

  boardlink::Pose pose_{};
  uint32_t pose_rx_ms_ = 0;
  bool have_pose_ = false;
  boardlink::Walls walls_{};
  uint32_t walls_rx_ms_ = 0;
  bool have_walls_ = false;

  bool started_ = false;
  uint32_t boot_ms_ = 0;
  bool booted_ = false;
  bool mission_complete_ = false;
  bool mission_aborted_ = false;    // ended by the critical battery (a subset of complete_)
  control::Sticks sticks_{};
};

}  // namespace icam::apps
