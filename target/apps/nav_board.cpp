#include "target/apps/nav_board.h"

#include <math.h>

namespace icam::apps {

namespace {
// ms: longer than the longest board-link frame takes at 115200 bit/s (106 B: 9.2 ms).
constexpr uint32_t kBoardLinkIdleMs = 20;
}  // namespace

namespace {
float mm_to_m(int32_t mm) { return static_cast<float>(mm) * 0.001f; }
float mrad_to_rad(int16_t mrad) { return static_cast<float>(mrad) * 0.001f; }
uint16_t saturate16(uint32_t v) { return v > 0xFFFFu ? 0xFFFFu : static_cast<uint16_t>(v); }
constexpr uint32_t kMsPerDs = 100;  // NavFaults.pilot_manual_ds is in 0.1 s
constexpr float kMmPerM = 1000.0f;
constexpr float kMaxWireSpeed_mm_s = 5000.0f;  // the NavState velocity fields' range
int16_t speed_mm_s(float mps) {
  const float mm_s = mps * kMmPerM;
  if (!isfinite(mm_s)) return 0;
  if (mm_s < -kMaxWireSpeed_mm_s) return static_cast<int16_t>(-kMaxWireSpeed_mm_s);
  if (mm_s > kMaxWireSpeed_mm_s) return static_cast<int16_t>(kMaxWireSpeed_mm_s);
  return static_cast<int16_t>(lroundf(mm_s));
}

// What the SLAM board is told. It pauses its map update only while the vehicle turns on the
// spot (paper, section 5), i.e. while the follower says `turning`; flying to the left-turn
// point and stopping before a turn are still wall following (the scans then see the very
// walls the mission turns into, which the map must have).
boardlink::FlightPhase to_flight_phase(const nav::NavOutput& out, bool manual) {
  if (manual) return boardlink::FlightPhase::kManual;
  if (out.turning) return boardlink::FlightPhase::kTurnOnSpot;
  switch (out.phase) {
    case nav::MissionPhase::kTakeoff: return boardlink::FlightPhase::kTakeOff;
    case nav::MissionPhase::kFollow:
    case nav::MissionPhase::kTurnRightOnSpot:
    case nav::MissionPhase::kTurnLeftIntoOpening: return boardlink::FlightPhase::kWallFollow;
    case nav::MissionPhase::kDone:
    case nav::MissionPhase::kHold: return boardlink::FlightPhase::kHover;
  }
  return boardlink::FlightPhase::kHover;
}

drivers::QuadLinkClientParams vehicle_link_params(const NavBoardParams& p) {
  drivers::QuadLinkClientParams q;
  q.vehicle_timeout_ms = p.vehicle_timeout_ms;
  q.line_idle_ms = p.vehicle_line_idle_ms;
  return q;
}
}  // namespace

NavBoard::NavBoard(const NavBoardParams& params, hal::Uart& vehicle, hal::Uart& board_link,
                   const hal::Clock& clock)
    : params_(params),
      board_uart_(board_link),
      clock_(clock),
      autopilot_(params.follow, params.control),
      vehicle_(vehicle, clock, vehicle_link_params(params)),
      board_rx_(static_cast<boardlink::Handler&>(*this)),
      board_tx_(board_link, clock, boardlink::make_encoder(boardlink::kSourceNavBoard), kBoardLinkIdleMs),
      control_(params.control_period_ms),
      heartbeat_(boardlink::kHeartbeatPeriodMs),
      faults_(boardlink::kNavFaultsPeriodMs),
      health_(params.health),
      brake_(params.brake),
      sticks_(autopilot_.controller().hover_sticks()) {}

void NavBoard::on_pose(const boardlink::Pose& m) {
  if ((m.flags & boardlink::kPoseValid) == 0) {
    // The SLAM board says its pose is not to be trusted (laser fault): hover from now on,
    // not only once the last valid pose has timed out.
    have_pose_ = false;
    return;
  }
  pose_ = m;
  pose_rx_ms_ = clock_.now_ms();
  have_pose_ = true;
}

void NavBoard::on_walls(const boardlink::Walls& m) {
  walls_ = m;
  walls_rx_ms_ = clock_.now_ms();
  have_walls_ = true;
}

void NavBoard::read_board_link() { board_tx_.poll(board_rx_); }

void NavBoard::step() {
  const uint32_t now_ms = clock_.now_ms();
  if (!booted_) {
    booted_ = true;
    boot_ms_ = now_ms;
  }
  vehicle_.poll();  // vehicle state in, quad link heartbeat out
  check_vehicle_state(now_ms);
  read_board_link();
  if (control_.due(now_ms)) control_period(now_ms);
  if (heartbeat_.due(now_ms)) {
    boardlink::Heartbeat bh;
    bh.uptime_ms = now_ms - boot_ms_;
    board_tx_.send(bh);
  }
  if (faults_.due(now_ms)) send_nav_faults(now_ms);
}

void NavBoard::check_vehicle_state(uint32_t now_ms) {
  // Each VehicleState once: the barometer check counts readings, not periods.
  const uint32_t states = vehicle_.counters().states;
  const quadlink::VehicleState* v = vehicle_.latest_state();
  if (states == states_checked_ || v == nullptr) return;
  states_checked_ = states;
  health_.on_state(v->altitude_mm, v->climb_rate_mm_s, v->battery_mv, now_ms);
  attitude_mean_.add(mrad_to_rad(v->roll_mrad), mrad_to_rad(v->pitch_mrad));
}

void NavBoard::send_nav_faults(uint32_t now_ms) {
  const VehicleHealthCounters& c = health_.counters();
  const framing::DecoderStats& q = vehicle_.frame_stats();
  boardlink::NavFaults f;
  f.stamp_ms = now_ms;
  f.baro_stuck = saturate16(c.baro_stuck);
  f.battery_low = saturate16(c.battery_low);
  f.battery_critical = saturate16(c.battery_critical);
  f.pilot_take_overs = saturate16(c.pilot_take_overs);
  f.pilot_manual_ds = saturate16(c.pilot_manual_ms / kMsPerDs);
  const uint16_t mv = health_.battery_mv();
  f.battery_mv = mv > boardlink::kBatteryMvMax ? boardlink::kBatteryMvMax : mv;
  f.quadlink_crc = saturate16(q.crc_errors);
  f.quadlink_dropped = saturate16(q.bytes_dropped);
  f.quadlink_gaps = saturate16(q.sequence_gaps);
  f.stop_timeouts = saturate16(autopilot_.follower().stop_timeouts());
  f.unmatched_poses = saturate16(autopilot_.controller().horizontal().velocity().unmatched_poses());
  f.flags = static_cast<uint8_t>((health_.baro_stuck() ? boardlink::kNavFaultBaroStuck : 0) |
                                 (health_.battery_low() ? boardlink::kNavFaultBatteryLow : 0) |
                                 (health_.battery_critical() ? boardlink::kNavFaultBatteryCritical : 0) |
                                 (health_.manual() ? boardlink::kNavFaultManual : 0));
  board_tx_.send(f);
}

nav::NavInput NavBoard::nav_input(uint32_t now_ms, bool manual) const {
  const quadlink::VehicleState* v = vehicle_.latest_state();
  nav::NavInput in;
  in.x_m = mm_to_m(pose_.x_mm);
  in.y_m = mm_to_m(pose_.y_mm);
  in.yaw_rad = mrad_to_rad(pose_.yaw_mrad);
  in.z_m = v != nullptr ? mm_to_m(v->altitude_mm) : 0.0f;
  // A frozen barometer: the altitude loop sees no error (it holds its trim) rather than a
  // value that cannot follow the vehicle; the rest of the mission flies on the laser.
  if (health_.baro_stuck() && started_) in.z_m = altitude_ref_m_;
  in.x_measured = (pose_.flags & boardlink::kPoseXMeasured) != 0;
  in.y_measured = (pose_.flags & boardlink::kPoseYMeasured) != 0;
  in.attitude_valid = v != nullptr;
  in.pose_stamp_ms = pose_.stamp_ms;
  in.pose_stamped = true;
  in.pose_age_ms = (now_ms - pose_rx_ms_) + params_.pose_latency_ms;
  in.roll_rad = v != nullptr ? mrad_to_rad(v->roll_mrad) : 0.0f;
  in.pitch_rad = v != nullptr ? mrad_to_rad(v->pitch_mrad) : 0.0f;
  in.manual = manual;
  in.walls_fresh = have_walls_ && (now_ms - walls_rx_ms_) < params_.walls_fresh_ms;
  in.walls.left_valid = (walls_.flags & boardlink::kWallLeftValid) != 0;
  in.walls.front_valid = (walls_.flags & boardlink::kWallFrontValid) != 0;
  in.walls.right_valid = (walls_.flags & boardlink::kWallRightValid) != 0;
  in.walls.opening_left = (walls_.flags & boardlink::kOpeningLeft) != 0;
  in.walls.left_m = mm_to_m(walls_.left_mm);
  in.walls.front_m = mm_to_m(walls_.front_mm);
  in.walls.right_m = mm_to_m(walls_.right_mm);
  in.walls.opening_start_m = mm_to_m(walls_.opening_ahead_mm);
  in.walls.opening_length_m = mm_to_m(walls_.opening_width_mm);
  return in;
}

void NavBoard::control_period(uint32_t now_ms) {
  const float dt_s = static_cast<float>(params_.control_period_ms) * 0.001f;
  const quadlink::VehicleState* v = vehicle_.latest_state();
  const bool vehicle_ok = vehicle_.vehicle_link_ok() && v != nullptr;
  const bool pose_ok = have_pose_ && (now_ms - pose_rx_ms_) < boardlink::kPoseTimeoutMs;
  const bool manual = vehicle_ok && v->transmitter == quadlink::TransmitterState::kOverride;
  nav::NavInput in = nav_input(now_ms, manual);
  // The period's mean attitude rather than its last sample (control/attitude_mean.h).
  if (in.attitude_valid) attitude_mean_.take(&in.roll_rad, &in.pitch_rad);

  if (!started_) {
    // Take off only once the SLAM board gives a pose and the vehicle answers.
    if (vehicle_ok && pose_ok && (now_ms - boot_ms_) >= params_.start_delay_ms && !manual) {
      autopilot_.start(in);
      started_ = true;
    }
  }
  nav::AutopilotOutput out;
  quadlink::ModeRequest request = quadlink::ModeRequest::kKeep;
  health_.on_period(manual, started_, params_.control_period_ms);
  if (started_ && !mission_complete_ && !manual && health_.battery_critical()) {
    // The battery is critical: end the mission here and hold where the vehicle is (the
    // vehicle's own failsafe comes lower, at 9.9 V; landing is left to the pilot).
    autopilot_.end_now(in, nav::MissionEndReason::kAborted);
    mission_aborted_ = true;
  }
  if (started_ && vehicle_ok && pose_ok) {
    out = autopilot_.step(in, dt_s);
    if (out.nav.end_reason != nav::MissionEndReason::kNone || out.nav.phase == nav::MissionPhase::kDone)
      mission_complete_ = true;
    altitude_ref_m_ = out.nav.setpoint.z_m;
    request = out.send_sticks ? quadlink::ModeRequest::kIcam : quadlink::ModeRequest::kKeep;
  } else {
    // A sensor is gone (or no mission yet): hover in place, and once flying keep asking to
    // fly so the vehicle does not fall back to failsafe for link loss while we wait.
    out = autopilot_.hover();
    request = started_ && !manual ? quadlink::ModeRequest::kIcam : quadlink::ModeRequest::kKeep;
    if (started_ && vehicle_ok && !manual) {
      if (pose_was_ok_ && !pose_ok) {
        // Just lost the pose: brake against the velocity the controllers had, then hover.
        const control::HorizontalCascade& h = autopilot_.controller().horizontal();
        brake_.start(h.vx_mps(), h.vy_mps());
        brake_yaw_rad_ = in.yaw_rad;
        brake_imu_yaw_mrad_ = v->yaw_mrad;
      }
      // The laser yaw at the loss, turned by what the IMU says the vehicle turned since.
      const float yaw_rad = brake_yaw_rad_ + mrad_to_rad(static_cast<int16_t>(v->yaw_mrad - brake_imu_yaw_mrad_));
      float u_x = 0.0f;
      float u_y = 0.0f;
      if (brake_.step(yaw_rad, dt_s, &u_x, &u_y)) {
        out.sticks.u_x = u_x;
        out.sticks.u_y = u_y;
      }
    } else {
      brake_.stop();  // the pilot or nobody flies: nothing to brake
    }
  }
  if (pose_ok) brake_.stop();
  pose_was_ok_ = pose_ok;
  sticks_ = out.send_sticks ? out.sticks : autopilot_.controller().hover_sticks();
  vehicle_.send_command(sticks_.u_x, sticks_.u_y, sticks_.u_z, sticks_.u_psi, request);
  send_nav_state(now_ms, out.nav, vehicle_ok, manual);
}

void NavBoard::send_nav_state(uint32_t now_ms, const nav::NavOutput& out, bool vehicle_ok, bool manual) {
  const quadlink::VehicleState* v = vehicle_.latest_state();
  boardlink::NavState ns;
  ns.stamp_ms = now_ms;
  ns.phase = started_ ? to_flight_phase(out, manual) : boardlink::FlightPhase::kOnGround;
  if (vehicle_ok && v->flight_mode == quadlink::FlightMode::kFailsafe) ns.phase = boardlink::FlightPhase::kFailsafe;
  ns.mission = mission_aborted_    ? boardlink::MissionState::kAborted
               : mission_complete_ ? boardlink::MissionState::kComplete
                                   : (started_ ? boardlink::MissionState::kRunning : boardlink::MissionState::kIdle);
  ns.altitude_mm = v != nullptr ? v->altitude_mm : 0;
  ns.vehicle_yaw_mrad = v != nullptr ? v->yaw_mrad : 0;
  // The turn itself is the phase (kTurnOnSpot); the pause flag is for other reasons.
  ns.flags = static_cast<uint8_t>(vehicle_ok ? boardlink::kNavVehicleLinkOk : 0);
  // The controllers' velocity: on an axis the SLAM does not measure it is dead reckoning,
  // which the SLAM board then takes as its motion prior (boardlink README, version 3).
  if (started_) {
    const control::VelocityEstimator& ve = autopilot_.controller().horizontal().velocity();
    ns.vx_mm_s = speed_mm_s(ve.vx_mps());
    ns.vy_mm_s = speed_mm_s(ve.vy_mps());
    ns.flags = static_cast<uint8_t>(ns.flags | boardlink::kNavVelocityValid |
                                    (ve.x_dead_reckoning() || ve.y_dead_reckoning() ? boardlink::kNavDeadReckoning : 0));
  }
  board_tx_.send(ns);
}

}  // namespace icam::apps
