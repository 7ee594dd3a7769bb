#include "target/apps/slam_board.h"

#include <math.h>

namespace icam::apps {

namespace {
// ms: longer than the longest board-link frame takes at 115200 bit/s (106 B: 9.2 ms).
constexpr uint32_t kBoardLinkIdleMs = 20;
}  // namespace

namespace {
constexpr float kQuarterTurnRad = 1.57079632679f;
constexpr float kHalfTurnRad = 3.14159265359f;
constexpr float kSecondsPerMs = 0.001f;
constexpr float kMetresPerMm = 0.001f;

int32_t metres_to_mm(float m) { return static_cast<int32_t>(lroundf(m * 1000.0f)); }
int16_t rad_to_mrad(float rad) {
  // wrap into [-pi, pi] first: the wire's range is +-3142 mrad
  while (rad > kHalfTurnRad) rad -= 2.0f * kHalfTurnRad;
  while (rad < -kHalfTurnRad) rad += 2.0f * kHalfTurnRad;
  long v = lroundf(rad * 1000.0f);
  if (v > 3142) v = 3142;
  if (v < -3142) v = -3142;
  return static_cast<int16_t>(v);
}
uint16_t metres_to_mm_u16(float m) {
  if (!(m > 0.0f)) return 0;
  const long v = lroundf(m * 1000.0f);
  return static_cast<uint16_t>(v > 30000 ? 30000 : v);
}
int16_t metres_to_mm_i16(float m) {
  if (!isfinite(m)) return 0;
  long v = lroundf(m * 1000.0f);
  if (v > 30000) v = 30000;
  if (v < -30000) v = -30000;
  return static_cast<int16_t>(v);
}
int16_t clamp_speed_mm_s(float mps) {
  long v = lroundf(mps * 1000.0f);
  if (v > 5000) v = 5000;
  if (v < -5000) v = -5000;
  return static_cast<int16_t>(v);
}
uint8_t percent(float q) {
  if (!(q > 0.0f)) return 0;
  if (q >= 1.0f) return 100;
  return static_cast<uint8_t>(lroundf(q * 100.0f));
}
uint16_t saturate16(uint32_t v) { return v > 0xFFFFu ? 0xFFFFu : static_cast<uint16_t>(v); }
}  // namespace

namespace {
// The laser's turn period (scip2.md "Real sensors' values": SCAN 2400 rpm and 600 rpm).
uint32_t turn_period_ms(drivers::ScipModel model) {
  return model == drivers::ScipModel::kUrg04lx ? 100u : 25u;
}
constexpr uint8_t kMaxScipInterval = 9;  // MD's interval field is one digit

// MD's interval for about scan_period_ms between scans (0: keep the configured one).
drivers::ScipClientParams laser_params(const SlamBoardParams& p) {
  drivers::ScipClientParams l = p.laser;
  if (p.scan_period_ms == 0) return l;
  const uint32_t turn = turn_period_ms(l.model);
  uint32_t turns = (p.scan_period_ms + turn / 2) / turn;  // nearest whole number of turns
  if (turns < 1) turns = 1;
  if (turns > kMaxScipInterval + 1u) turns = kMaxScipInterval + 1u;
  l.interval = static_cast<uint8_t>(turns - 1u);
  return l;
}
}  // namespace

SlamBoard::SlamBoard(const SlamBoardParams& params, hal::Uart& laser, hal::Uart& board_link,
                     hal::Uart& telemetry_uart, const hal::Clock& clock)
    : params_(params),
      board_uart_(board_link),
      telemetry_uart_(telemetry_uart),
      clock_(clock),
      laser_(laser_params(params), laser, clock),
      scan_health_(params.scan_health),
      heading_(scan_scratch_.scratch(), params.heading),
      slam_(scan_scratch_.scratch().points, params.slam),
      wall_sensor_(params.walls),
      board_rx_(static_cast<boardlink::Handler&>(*this)),
      board_tx_(board_link, clock, boardlink::make_encoder(boardlink::kSourceSlamBoard), kBoardLinkIdleMs),
      telemetry_(telemetry_uart, clock, telemetry::kSourceSlamBoard, params.telemetry),
      heartbeat_(boardlink::kHeartbeatPeriodMs),
      stats_(params.stats_period_ms),
      vehicle_yaw_(params.vehicle_yaw) {
  heading_.reset(params.initial_yaw_rad);
  slam_.reset(slam::Pose2{0.0f, 0.0f, params.initial_yaw_rad});
  map_publisher_.request_snapshot();  // the ground station has nothing at start-up
}

void SlamBoard::on_nav_state(const boardlink::NavState& m) {
  nav_ = m;
  nav_rx_ms_ = clock_.now_ms();
  have_nav_ = true;
}

void SlamBoard::read_board_link() { board_tx_.poll(board_rx_); }

void SlamBoard::step() {
  const uint32_t now_ms = clock_.now_ms();
  if (!started_) {
    started_ = true;
    last_map_ms_ = now_ms;
  }
  read_board_link();
  telemetry_.poll();  // resend requests and heartbeats in, our heartbeat out
  if (telemetry_.take_resend_request(nullptr)) map_publisher_.request_snapshot();
  laser_.step();
  if (laser_.scan_ready()) {
    // A copy of the previous scan is not used at all; while the laser is in a fault (frozen
    // ranges, stamps that do not advance) the pose goes out flagged invalid, so the nav
    // board hovers, and the map is not updated.
    const drivers::ScanView& view = laser_.latest_scan();
    if (scan_health_.on_scan(view.ranges_mm, view.count, laser_.counters().scans_dropped_repeated_stamp)) {
      process_scan(now_ms);
    } else {
      send_invalid_pose(view.board_stamp_ms);
    }
    laser_.release();
  }
  map_publisher_.service(telemetry_.port());  // a snapshot goes out over as many steps as it needs
  send_periodic(now_ms);
}

float SlamBoard::predicted_yaw_rad(bool nav_fresh) {
  // The previous heading plus the vehicle's own yaw change since the previous scan.
  const float previous_rad = heading_.yaw_rad();
  if (!params_.predict_heading_from_vehicle || !nav_fresh) {
    vehicle_yaw_.reset();
    return previous_rad;
  }
  return previous_rad + vehicle_yaw_.on_reading(nav_.vehicle_yaw_mrad, nav_.stamp_ms);
}

void SlamBoard::process_scan(uint32_t now_ms) {
  const drivers::ScanView& view = laser_.latest_scan();
  slam::Scan scan;
  scan.range_mm = view.ranges_mm;
  scan.count = view.count;
  scan.angle_first_rad = view.first_angle_rad;
  scan.angle_step_rad = view.step_angle_rad;
  scan.stamp_ms = view.board_stamp_ms;
  scan.range_min_mm = view.dmin_mm;
  scan.range_max_mm = view.dmax_mm;

  const bool nav_fresh = have_nav_ && (now_ms - nav_rx_ms_) < params_.nav_state_timeout_ms;
  const uint32_t t0_us = clock_.profile_us();
  const heading::HeadingResult heading = heading_.update(scan, predicted_yaw_rad(nav_fresh));
  heading_quality_ = percent(heading.quality);
  const float yaw_rad = heading_.yaw_rad();

  const bool at_flight_altitude = nav_fresh && nav_.phase != boardlink::FlightPhase::kOnGround &&
                                  nav_.phase != boardlink::FlightPhase::kTakeOff &&
                                  nav_.phase != boardlink::FlightPhase::kLanding;
  if (params_.confirm_map_at_flight_altitude && at_flight_altitude && !flight_map_confirmed_) {
    slam_.confirm_map_at_next_update();  // at the next regular map update
    flight_map_confirmed_ = true;
  }

  // Mapping pauses while the vehicle turns on the spot (paper, section 5), and only runs
  // at the map period; the pose is estimated on every scan for the controllers.
  const bool turning = nav_fresh && nav_.slam_should_pause();
  const bool map_due = !mapped_once_ || (now_ms - last_map_ms_) >= params_.map_period_ms;
  const bool laser_ok = scan_health_.healthy();
  const bool update_map = map_due && !turning && laser_ok;
  // While the nav board dead-reckons an axis the scan does not measure, its velocity is the
  // motion prior: otherwise that axis' position is the SLAM's own constant-velocity guess,
  // which has never seen the motion (boardlink README, "Measured axes").
  const bool dead_reckoning = nav_fresh && (nav_.flags & boardlink::kNavVelocityValid) != 0 &&
                              (nav_.flags & boardlink::kNavDeadReckoning) != 0 && have_scan_stamp_;
  slam::StepResult result;
  if (dead_reckoning) {
    const float dt_s = static_cast<float>(view.board_stamp_ms - last_scan_stamp_ms_) * kSecondsPerMs;
    slam::MotionPrior prior;
    prior.dx_m = static_cast<float>(nav_.vx_mm_s) * kMetresPerMm * dt_s;
    prior.dy_m = static_cast<float>(nav_.vy_mm_s) * kMetresPerMm * dt_s;
    result = slam_.step(scan, yaw_rad, view.board_stamp_ms, update_map, prior);
  } else {
    result = slam_.step(scan, yaw_rad, view.board_stamp_ms, update_map);
  }
  last_scan_stamp_ms_ = view.board_stamp_ms;
  have_scan_stamp_ = true;
  const uint32_t t1_us = clock_.profile_us();
  ++scans_used_;
  lines_seen_through_ += result.lines_pruned;
  if (result.map_updated) {
    mapped_once_ = true;
    last_map_ms_ = now_ms;
    ++slam_steps_;
    last_cycle_us_ = t1_us - t0_us;
    publish_map();
    telemetry::SlamStats stats;
    stats.stamp_ms = now_ms;
    stats.step = slam_steps_;
    stats.points = result.valid_points;
    stats.clusters = result.clusters;
    stats.lines_extracted = result.lines_extracted;
    stats.lines_orthogonal = result.lines_orthogonal;
    stats.map_lines = result.map_lines;
    stats.cycle_time_us = last_cycle_us_;
    telemetry_.send(stats);
  }

  // Walls in the body frame, turned so that they are measured across the corridor axis.
  // The points go into the scan scratch, which the heading and the SLAM are done with.
  nav::ScanPoint* body = body_points();
  const uint16_t count = view.count < kScanCapacity ? view.count : kScanCapacity;
  uint16_t n = 0;
  for (uint16_t i = 0; i < count; ++i) {
    if (!slam::scan_value_valid(scan, i)) continue;
    const float a = view.first_angle_rad + view.step_angle_rad * static_cast<float>(i);
    const float r = static_cast<float>(view.ranges_mm[i]) * 0.001f;
    body[n].x_m = r * cosf(a);
    body[n].y_m = r * sinf(a);
    ++n;
  }
  const float axis_rad = kQuarterTurnRad * roundf(yaw_rad / kQuarterTurnRad);
  const nav::WallReport walls = wall_sensor_.sense(body, n, yaw_rad - axis_rad);

  const slam::Pose2& pose = slam_.pose();
  boardlink::Pose bp;
  bp.stamp_ms = view.board_stamp_ms;
  bp.x_mm = metres_to_mm(pose.x_m);
  bp.y_mm = metres_to_mm(pose.y_m);
  bp.yaw_mrad = rad_to_mrad(pose.yaw_rad);
  bp.vx_mm_s = clamp_speed_mm_s(slam_.velocity_x_mps());
  bp.vy_mm_s = clamp_speed_mm_s(slam_.velocity_y_mps());
  bp.quality = heading.valid && laser_ok ? heading_quality_ : 0;
  bp.flags = static_cast<uint8_t>((laser_ok ? boardlink::kPoseValid : 0) |
                                  (result.map_updated ? boardlink::kPoseMapUpdated : 0) |
                                  (result.x_constrained ? boardlink::kPoseXMeasured : 0) |
                                  (result.y_constrained ? boardlink::kPoseYMeasured : 0));
  board_tx_.send(bp);

  boardlink::Walls bw;
  bw.stamp_ms = view.board_stamp_ms;
  bw.left_mm = walls.left_valid ? metres_to_mm_u16(walls.left_m) : 0;
  bw.front_mm = walls.front_valid ? metres_to_mm_u16(walls.front_m) : 0;
  bw.right_mm = walls.right_valid ? metres_to_mm_u16(walls.right_m) : 0;
  bw.opening_width_mm = walls.opening_left ? metres_to_mm_u16(walls.opening_length_m) : 0;
  // Signed: an edge already behind the vehicle (the scan sees it from behind) is reported
  // as negative, so the follower's turn point is not pushed forward.
  bw.opening_ahead_mm = walls.opening_left ? metres_to_mm_i16(walls.opening_start_m) : 0;
  bw.flags = static_cast<uint8_t>((walls.left_valid ? boardlink::kWallLeftValid : 0) |
                                  (walls.front_valid ? boardlink::kWallFrontValid : 0) |
                                  (walls.right_valid ? boardlink::kWallRightValid : 0) |
                                  (walls.opening_left ? boardlink::kOpeningLeft : 0));
  board_tx_.send(bw);

  telemetry::Pose tp;
  tp.stamp_ms = view.board_stamp_ms;
  tp.x_mm = bp.x_mm;
  tp.y_mm = bp.y_mm;
  tp.yaw_mrad = bp.yaw_mrad;
  tp.altitude_mm = nav_fresh ? nav_.altitude_mm : 0;
  tp.quality = bp.quality;
  telemetry_.send(tp);
}

void SlamBoard::send_invalid_pose(uint32_t stamp_ms) {
  // The nav board hovers at once on a pose flagged invalid, rather than flying on the last
  // valid one until the pose time-out (600 ms, 0.2 m at cruise speed).
  boardlink::Pose bp;
  bp.stamp_ms = stamp_ms;
  const slam::Pose2& pose = slam_.pose();
  bp.x_mm = metres_to_mm(pose.x_m);
  bp.y_mm = metres_to_mm(pose.y_m);
  bp.yaw_mrad = rad_to_mrad(pose.yaw_rad);
  bp.quality = 0;
  bp.flags = 0;
  board_tx_.send(bp);
}

telemetry::MapLineData SlamBoard::to_wire(const slam::MapLine& line) {
  telemetry::MapLineData d;
  d.id = line.id;
  d.axis = line.axis == slam::Axis::kX ? telemetry::Axis::kX : telemetry::Axis::kY;
  d.offset_mm = metres_to_mm(line.offset_m);
  d.from_mm = metres_to_mm(line.from_m);
  d.to_mm = metres_to_mm(line.to_m);
  if (d.to_mm < d.from_mm) d.to_mm = d.from_mm;
  d.points = line.points < telemetry::kMinLinePoints ? telemetry::kMinLinePoints : line.points;
  return d;
}

void SlamBoard::publish_map() {
  // The publisher compares with what it sent before and sends the differences (or, when
  // they do not fit on the line now, a snapshot later), then the map checksum. It reads the
  // map line by line in its wire form: no copy of the map here.
  const slam::LineMap& map = slam_.map();
  map_publisher_.publish_from([&map](size_t i) { return to_wire(map[static_cast<uint16_t>(i)]); },
                         map.size(), telemetry_.port());
}

void SlamBoard::send_periodic(uint32_t now_ms) {
  if (heartbeat_.due(now_ms)) {
    boardlink::Heartbeat hb;
    hb.uptime_ms = now_ms;
    board_tx_.send(hb);
  }
  if (stats_.due(now_ms)) {
    const bool nav_fresh = have_nav_ && (now_ms - nav_rx_ms_) < params_.nav_state_timeout_ms;
    boardlink::SlamState st;
    st.stamp_ms = now_ms;
    st.state = laser_.state() == drivers::ScipClientState::kStreaming && scan_health_.healthy()
                   ? (nav_fresh && nav_.slam_should_pause() ? boardlink::SlamStateCode::kPaused
                                                            : boardlink::SlamStateCode::kMapping)
                   : boardlink::SlamStateCode::kLost;
    st.step = slam_steps_;
    st.map_lines = slam_.map().size();
    st.cycle_time_us = last_cycle_us_;
    st.heading_quality = heading_quality_;
    board_tx_.send(st);

    telemetry::MissionStatus ms;
    ms.stamp_ms = now_ms;
    ms.mission = nav_fresh ? nav_.mission : boardlink::MissionState::kIdle;
    ms.phase = nav_fresh ? nav_.phase : boardlink::FlightPhase::kOnGround;
    ms.slam = st.state;
    ms.elapsed_ms = now_ms;
    telemetry_.send(ms);

    const drivers::ScipClientCounters& c = laser_.counters();
    telemetry::FaultCounters fc;
    fc.stamp_ms = now_ms;
    fc[telemetry::Fault::kLaserErrors] = saturate16(c.unexpected_statuses + c.scans_dropped_checksum + c.scans_dropped_malformed);
    fc[telemetry::Fault::kLaserTimeouts] = saturate16(c.timeouts + c.stalls);
    fc[telemetry::Fault::kBoardlinkCrc] = saturate16(board_rx_.frame_stats().crc_errors);
    fc[telemetry::Fault::kBoardlinkGaps] = saturate16(board_rx_.frame_stats().sequence_gaps);
    fc[telemetry::Fault::kUartRxOverruns] = saturate16(board_uart_.rx_overruns() + telemetry_uart_.rx_overruns());
    fc[telemetry::Fault::kUartTxOverruns] = saturate16(board_uart_.tx_overruns() + telemetry_uart_.tx_overruns() +
                                                       board_tx_.counters().frames_deferred +
                                                       telemetry_.port().counters().frames_deferred);
    fc[telemetry::Fault::kMapFull] = saturate16(slam_.map().dropped_full());
    fc[telemetry::Fault::kLaserStampJumps] = saturate16(c.stamp_jumps);
    fc[telemetry::Fault::kLaserRepeatedStamps] = saturate16(c.scans_dropped_repeated_stamp);
    fc[telemetry::Fault::kLaserFrozenScans] = saturate16(scan_health_.counters().frozen_scans);
    fc[telemetry::Fault::kLaserRepairedScans] = saturate16(c.scans_repaired);
    fc[telemetry::Fault::kVehicleYawJumps] = saturate16(vehicle_yaw_.jumps());
    // The nav board's own (board link NavFaults): its quad link and the vehicle's reports.
    fc[telemetry::Fault::kQuadlinkCrc] = nav_faults_.quadlink_crc;
    fc[telemetry::Fault::kQuadlinkDropped] = nav_faults_.quadlink_dropped;
    fc[telemetry::Fault::kQuadlinkGaps] = nav_faults_.quadlink_gaps;
    fc[telemetry::Fault::kBaroStuck] = nav_faults_.baro_stuck;
    fc[telemetry::Fault::kBatteryLow] = nav_faults_.battery_low;
    fc[telemetry::Fault::kBatteryCritical] = nav_faults_.battery_critical;
    fc[telemetry::Fault::kPilotTakeOvers] = nav_faults_.pilot_take_overs;
    fc[telemetry::Fault::kPilotManualTime] = nav_faults_.pilot_manual_ds;
    fc[telemetry::Fault::kStopTimeouts] = nav_faults_.stop_timeouts;
    fc[telemetry::Fault::kUnmatchedPoses] = nav_faults_.unmatched_poses;
    fc[telemetry::Fault::kMapSeenThrough] = saturate16(lines_seen_through_);
    telemetry_.send(fc);
  }
}

}  // namespace icam::apps
