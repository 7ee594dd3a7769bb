#include "target/nav/autopilot.h"

namespace icam::nav {

Autopilot::Autopilot(const WallFollowerParams& nav, const control::FlightControllerParams& control)
    : follower_(nav), controller_(control), vehicle_sticks_(controller_.hover_sticks()) {}

void Autopilot::start(const NavInput& in) {
  follower_.start(in);
  controller_.reset();
  vehicle_sticks_ = controller_.hover_sticks();
  resume_bumpless_ = false;
  started_ = true;
}

AutopilotOutput Autopilot::step(const NavInput& in_raw, float dt_s, const control::Sticks* pilot_sticks) {
  AutopilotOutput out;
  // The follower's stop test on the controllers' velocity (last period's estimate): smooth
  // where the differenced pose is not.
  NavInput in = in_raw;
  if (started_) {
    in.vx_mps = controller_.horizontal().vx_mps();
    in.vy_mps = controller_.horizontal().vy_mps();
    in.velocity_valid = true;
  }
  out.nav = follower_.step(in, dt_s);
  control::Measurement m{in.x_m, in.y_m, in.z_m, in.yaw_rad};
  m.x_measured = in.x_measured;
  m.y_measured = in.y_measured;
  m.roll_rad = in.roll_rad;
  m.pitch_rad = in.pitch_rad;
  m.attitude_valid = in.attitude_valid;
  m.stamp_ms = in.pose_stamp_ms;
  m.stamped = in.pose_stamped;
  m.pose_age_ms = in.pose_age_ms;
  if (!out.nav.commanding) {
    controller_.observe(m, dt_s);
    vehicle_sticks_ = pilot_sticks != nullptr ? *pilot_sticks : controller_.hover_sticks();
    resume_bumpless_ = false;  // the follower flags the handover itself
    return out;
  }
  if (out.nav.handover || resume_bumpless_) controller_.reset_bumpless(vehicle_sticks_);
  resume_bumpless_ = false;
  vehicle_sticks_ = controller_.step(out.nav.setpoint, m, dt_s);
  out.send_sticks = true;
  out.sticks = vehicle_sticks_;
  return out;
}

AutopilotOutput Autopilot::hover() {
  AutopilotOutput out;
  vehicle_sticks_ = controller_.hover_sticks();
  resume_bumpless_ = true;
  out.send_sticks = true;
  out.sticks = vehicle_sticks_;
  out.nav.phase = MissionPhase::kHold;
  out.nav.commanding = true;
  return out;
}

}  // namespace icam::nav
