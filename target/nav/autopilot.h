// The nav board's 5 Hz cycle in one place: wall follower → controllers → sticks, with the
// pilot-override rules that are easy to get wrong when wired by hand:
//   - while the vehicle reports manual, no sticks are sent, but the controllers keep their
//     estimates current (observe) so nothing is stale when control comes back;
//   - on the first autonomous period after an override the controllers start from the sticks
//     the vehicle has (the pilot's, when the quad link reports them; else the hover sticks);
//   - while a sensor is missing (no pose, no vehicle state) the vehicle is given the hover
//     sticks (hover()); when the sensors come back the controllers start bumpless from them.
#pragma once

#include "target/control/control_types.h"
#include "target/control/flight_controller.h"
#include "target/nav/wall_follower.h"

namespace icam::nav {

struct AutopilotOutput {
  bool send_sticks = false;  // false: the pilot flies; leave the link alone
  control::Sticks sticks{};  // valid when send_sticks
  NavOutput nav{};           // phase, setpoint, turning (for the SLAM board and telemetry)
};

class Autopilot {
 public:
  explicit Autopilot(const WallFollowerParams& nav = {}, const control::FlightControllerParams& control = {});

  // A new mission from the current pose (take-off over it); the controllers start cold.
  void start(const NavInput& in);
  // One period. pilot_sticks: what the pilot commands, when the quad link reports it
  // (nullptr when unknown).
  AutopilotOutput step(const NavInput& in, float dt_s, const control::Sticks* pilot_sticks = nullptr);
  // A period without the inputs a step needs (pose or vehicle state lost): the hover sticks
  // (zero tilt, zero climb, zero turn) for the vehicle; the next step() starts bumpless from
  // them. The mission logic does not advance.
  AutopilotOutput hover();
  // Ends the mission now (WallFollower::end_now): the following steps hold where it is.
  void end_now(const NavInput& in, MissionEndReason reason) { follower_.end_now(in, reason); }

  const WallFollower& follower() const { return follower_; }
  const control::FlightController& controller() const { return controller_; }

 private:
  WallFollower follower_;
  control::FlightController controller_;
  control::Sticks vehicle_sticks_;  // what the vehicle flies with now (ours or the pilot's)
  bool resume_bumpless_ = false;    // the sticks were not the controllers' last period
};

}  // namespace icam::nav
