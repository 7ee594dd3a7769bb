#include "target/nav/wall_follower.h"

#include <math.h>

#include "target/control/angle.h"

namespace icam::nav {

using control::angle_diff;
using control::clampf;
using control::kHalfPi;
using control::Setpoint;

namespace {
constexpr int8_t kAxes = 4;  // an orthogonal world has four wall directions
constexpr int8_t kLeftTurn = 1;
constexpr int8_t kRightTurn = -1;
constexpr float kMsPerS = 1000.0f;
int32_t to_ms(float s) { return static_cast<int32_t>(lroundf(s * kMsPerS)); }
}  // namespace

WallFollower::WallFollower(const WallFollowerParams& params)
    : params_(params),
      end_(params.end),
      vx_(params.rate_filter_s),
      vy_(params.rate_filter_s),
      yaw_rate_(params.rate_filter_s) {}

float WallFollower::axis_yaw_rad() const {
  return control::wrap_pi(params_.axis_offset_rad + static_cast<float>(axis_index_) * kHalfPi);
}

WallFollower::Frame WallFollower::frame() const {
  const float yaw = axis_yaw_rad();
  const float c = cosf(yaw);
  const float s = sinf(yaw);
  return Frame{c, s, -s, c};
}

float WallFollower::along(const NavInput& in) const {
  const Frame f = frame();
  return f.ax * in.x_m + f.ay * in.y_m;
}

float WallFollower::cross(const NavInput& in) const {
  const Frame f = frame();
  return f.nx * in.x_m + f.ny * in.y_m;
}

void WallFollower::snap_axis_to(float yaw_rad) {
  const float k = roundf(angle_diff(yaw_rad, params_.axis_offset_rad) / kHalfPi);
  axis_index_ = static_cast<int8_t>(static_cast<int8_t>(k) % kAxes);
}

void WallFollower::start(const NavInput& in) {
  snap_axis_to(in.yaw_rad);
  end_.start(in.x_m, in.y_m);
  end_reason_ = MissionEndReason::kNone;
  hold_ = Setpoint{};
  hold_.x_m = in.x_m;
  hold_.y_m = in.y_m;
  hold_.z_m = params_.cruise_altitude_m;
  hold_.yaw_rad = axis_yaw_rad();
  phase_ = MissionPhase::kTakeoff;
  stage_ = Stage::kNone;
  settle_count_ = 0;
  opening_armed_ = false;
  wall_seen_periods_ = 0;
  blind_ms_ = 0;
  manual_ = in.manual;
  resume_phase_ = MissionPhase::kTakeoff;
  vx_.reset();
  vy_.reset();
  yaw_rate_.reset();
  started_ = true;
}

void WallFollower::enter_follow(const NavInput& in) {
  phase_ = MissionPhase::kFollow;
  stage_ = Stage::kNone;
  // Fly on from where the vehicle is across the corridor until the wall is seen again.
  line_cross_m_ = cross(in);
  opening_armed_ = false;
  wall_seen_periods_ = 0;
  settle_count_ = 0;
}

void WallFollower::enter_hold(const NavInput& in, MissionPhase resume, bool until_walls) {
  phase_ = MissionPhase::kHold;
  stage_ = Stage::kNone;
  resume_phase_ = resume;
  hold_until_walls_ = until_walls;
  hold_left_ms_ = to_ms(params_.resume_hold_s);
  // Where the vehicle is, at its altitude and yaw: nothing the controllers see jumps.
  hold_ = Setpoint{};
  hold_.x_m = in.x_m;
  hold_.y_m = in.y_m;
  hold_.z_m = in.z_m;
  hold_.yaw_rad = in.yaw_rad;
}

void WallFollower::end_now(const NavInput& in, MissionEndReason reason) {
  if (phase_ == MissionPhase::kDone || reason == MissionEndReason::kNone) return;
  end_reason_ = reason;
  enter_hold(in, MissionPhase::kDone, false);
  phase_ = MissionPhase::kDone;
}

void WallFollower::begin_turn(const NavInput& in, MissionPhase turn, float hold_along) {
  phase_ = turn;
  stage_ = Stage::kStopping;
  settle_count_ = 0;
  stop_ms_ = 0;
  const Frame f = frame();
  hold_ = Setpoint{};
  hold_.x_m = f.ax * hold_along + f.nx * line_cross_m_;
  hold_.y_m = f.ay * hold_along + f.ny * line_cross_m_;
  hold_.z_m = params_.cruise_altitude_m;
  hold_.yaw_rad = axis_yaw_rad();
  (void)in;
}

void WallFollower::update_line(const NavInput& in) {
  if (!in.walls_fresh || !in.walls.left_valid) return;
  // Where the line at wall_distance_m from the wall lies, seen from here; bounded so that one
  // bad report cannot throw the vehicle across the corridor.
  const float offset = clampf(in.walls.left_m - params_.wall_distance_m, -params_.max_lateral_correction_m,
                              params_.max_lateral_correction_m);
  const float target = cross(in) + offset;
  if (wall_seen_periods_ == 0) {
    line_cross_m_ = target;  // first sight of this wall: no history to smooth with
  } else {
    const float alpha = params_.line_filter_s > 0.0f ? 0.2f / (params_.line_filter_s + 0.2f) : 1.0f;
    line_cross_m_ += alpha * (target - line_cross_m_);
  }
}

bool WallFollower::settled_yaw(const NavInput& in) {
  const bool inside = fabsf(angle_diff(axis_yaw_rad(), in.yaw_rad)) < params_.yaw_tolerance_rad &&
                      fabsf(yaw_rate_.rate()) < params_.settle_yaw_rate_rps;
  settle_count_ = inside ? static_cast<uint16_t>(settle_count_ + 1) : 0;
  return settle_count_ >= params_.settle_periods;
}

bool WallFollower::settled_stop(const NavInput& in) {
  const float vx = in.velocity_valid ? in.vx_mps : vx_.rate();
  const float vy = in.velocity_valid ? in.vy_mps : vy_.rate();
  const float speed = sqrtf(vx * vx + vy * vy);
  settle_count_ = speed < params_.settle_speed_mps ? static_cast<uint16_t>(settle_count_ + 1) : 0;
  return settle_count_ >= params_.settle_periods;
}

Setpoint WallFollower::follow_setpoint(const NavInput& in) const {
  const Frame f = frame();
  const float s = along(in);
  Setpoint sp;
  sp.x_m = f.ax * s + f.nx * line_cross_m_;
  sp.y_m = f.ay * s + f.ny * line_cross_m_;
  sp.vx_mps = f.ax * params_.speed_mps;
  sp.vy_mps = f.ay * params_.speed_mps;
  sp.z_m = params_.cruise_altitude_m;
  sp.yaw_rad = axis_yaw_rad();
  return sp;
}

Setpoint WallFollower::hold_setpoint() const { return hold_; }

void WallFollower::step_follow(const NavInput& in, NavOutput* out) {
  if (blind_ms_ > to_ms(params_.max_blind_s)) {
    enter_hold(in, MissionPhase::kFollow, true);
    out->setpoint = hold_setpoint();
    return;
  }
  update_line(in);
  if (in.walls_fresh) {
    if (in.walls.left_valid) {
      if (wall_seen_periods_ < params_.rearm_periods) ++wall_seen_periods_;
      if (wall_seen_periods_ >= params_.rearm_periods) opening_armed_ = true;
    }
    if (in.walls.front_valid && in.walls.front_m < params_.front_stop_m) {
      // Blocked: stop where we are (on the line) and turn right.
      begin_turn(in, MissionPhase::kTurnRightOnSpot, along(in));
      out->setpoint = hold_setpoint();
      return;
    }
    if (phase_ == MissionPhase::kFollow && opening_armed_ && in.walls.opening_left) {
      // The walls' frame is the corridor frame, so the edge's along coordinate is ours plus
      // the reported start; the turn point lies past_edge_m beyond it.
      phase_ = MissionPhase::kTurnLeftIntoOpening;
      stage_ = Stage::kToEdge;
      turn_along_m_ = along(in) + in.walls.opening_start_m + params_.past_edge_m;
    }
  }
  if (phase_ == MissionPhase::kTurnLeftIntoOpening && along(in) >= turn_along_m_) {
    begin_turn(in, MissionPhase::kTurnLeftIntoOpening, turn_along_m_);
    out->setpoint = hold_setpoint();
    return;
  }
  out->setpoint = follow_setpoint(in);
}

void WallFollower::step_turn(const NavInput& in, float dt_s, NavOutput* out) {
  bool stopped = false;
  if (stage_ == Stage::kStopping) {
    stop_ms_ += to_ms(dt_s);
    stopped = settled_stop(in);
    if (!stopped && stop_ms_ >= to_ms(params_.max_stop_s)) {
      ++stop_timeouts_;  // never settled: turn anyway rather than hover for good
      stopped = true;
    }
  }
  if (stopped) {
    stage_ = Stage::kRotating;
    settle_count_ = 0;
    const int8_t turn = phase_ == MissionPhase::kTurnRightOnSpot ? kRightTurn : kLeftTurn;
    axis_index_ = static_cast<int8_t>((axis_index_ + turn + kAxes) % kAxes);
    hold_.yaw_rad = axis_yaw_rad();
  } else if (stage_ == Stage::kRotating && settled_yaw(in)) {
    enter_follow(in);
    out->setpoint = follow_setpoint(in);
    return;
  }
  out->turning = stage_ == Stage::kRotating;
  out->setpoint = hold_setpoint();
}

NavOutput WallFollower::step(const NavInput& in, float dt_s) {
  if (!(dt_s > 0.0f) || !isfinite(in.x_m) || !isfinite(in.y_m) || !isfinite(in.yaw_rad) || !isfinite(in.z_m)) {
    ++rejected_inputs_;
    NavOutput again = last_out_;
    again.handover = false;  // a one-period event is not repeated
    return again;
  }
  last_out_ = step_valid(in, dt_s);
  return last_out_;
}

NavOutput WallFollower::step_valid(const NavInput& in, float dt_s) {
  NavOutput out;
  if (!started_) start(in);
  // Estimates go on in every period, the pilot's included: they must be current at handover.
  vx_.update(in.x_m, dt_s);
  vy_.update(in.y_m, dt_s);
  yaw_rate_.update_delta(in.yaw_rad, yaw_rate_.primed() ? angle_diff(in.yaw_rad, yaw_rate_.last()) : 0.0f, dt_s);

  if (in.manual) {
    if (!manual_) {
      manual_ = true;
      // Resume what was interrupted; an interrupted hold resumes what it would have.
      if (phase_ != MissionPhase::kHold) resume_phase_ = phase_;
    }
    phase_ = MissionPhase::kHold;
    hold_.x_m = in.x_m;
    hold_.y_m = in.y_m;
    hold_.z_m = in.z_m;
    hold_.yaw_rad = in.yaw_rad;
    out.setpoint = hold_;
    out.phase = phase_;
    out.commanding = false;
    return out;
  }
  out.commanding = true;
  if (manual_) {
    manual_ = false;
    out.handover = true;
    enter_hold(in, resume_phase_, false);
  }
  blind_ms_ = in.walls_fresh ? 0 : blind_ms_ + to_ms(dt_s);

  if (phase_ != MissionPhase::kDone && phase_ != MissionPhase::kTakeoff) {
    const MissionEndReason r = end_.update(in.x_m, in.y_m, dt_s);
    if (r != MissionEndReason::kNone) {
      end_reason_ = r;
      enter_hold(in, MissionPhase::kDone, false);
      hold_.z_m = params_.cruise_altitude_m;
      hold_.yaw_rad = axis_yaw_rad();
      phase_ = MissionPhase::kDone;
    }
  }

  switch (phase_) {
    case MissionPhase::kTakeoff:
      out.setpoint = hold_setpoint();
      settle_count_ = fabsf(in.z_m - params_.cruise_altitude_m) < params_.altitude_tolerance_m
                          ? static_cast<uint16_t>(settle_count_ + 1)
                          : 0;
      if (settle_count_ >= params_.settle_periods) {
        end_.start(in.x_m, in.y_m);
        enter_follow(in);
        out.setpoint = follow_setpoint(in);
      }
      break;
    case MissionPhase::kFollow:
      step_follow(in, &out);
      break;
    case MissionPhase::kTurnLeftIntoOpening:
      if (stage_ == Stage::kToEdge) {
        step_follow(in, &out);
      } else {
        step_turn(in, dt_s, &out);
      }
      break;
    case MissionPhase::kTurnRightOnSpot:
      step_turn(in, dt_s, &out);
      break;
    case MissionPhase::kDone:
      out.setpoint = hold_setpoint();
      break;
    case MissionPhase::kHold: {
      out.setpoint = hold_setpoint();
      hold_left_ms_ -= to_ms(dt_s);
      const bool walls_back = !hold_until_walls_ || in.walls_fresh;
      if (hold_left_ms_ <= 0 && walls_back) {
        if (resume_phase_ == MissionPhase::kDone) {
          phase_ = MissionPhase::kDone;
        } else if (resume_phase_ == MissionPhase::kTakeoff) {
          phase_ = MissionPhase::kTakeoff;
          settle_count_ = 0;
          hold_.z_m = params_.cruise_altitude_m;
          hold_.yaw_rad = axis_yaw_rad();
        } else {
          // The pilot may have turned the vehicle: fly along the nearest wall axis.
          snap_axis_to(in.yaw_rad);
          enter_follow(in);
          out.setpoint = follow_setpoint(in);
        }
      }
      break;
    }
  }
  out.phase = phase_;
  out.end_reason = end_reason_;
  if (fabsf(angle_diff(out.setpoint.yaw_rad, in.yaw_rad)) > params_.yaw_tolerance_rad) out.turning = true;
  return out;
}

}  // namespace icam::nav
