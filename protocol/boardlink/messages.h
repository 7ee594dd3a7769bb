// The board link between the SLAM board and the nav board (version 4, kVersion). Spec: README.md here.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/common/bytes.h"
#include "protocol/framing/frame.h"
#include "protocol/framing/wire.h"

namespace icam::boardlink {

constexpr framing::LinkId kLink = framing::LinkId::kBoardLink;
constexpr uint8_t kVersion = 4;  // 2: Walls.opening_ahead_mm is signed; 3: measured axes, nav velocity; 4: NavFaults' flight counters
constexpr uint32_t kBitRate = 115200;  // 8N1: 11520 bytes/s

constexpr uint8_t kSourceSlamBoard = 0x02;
constexpr uint8_t kSourceNavBoard = 0x03;

constexpr uint32_t kPosePeriodMs = 200;       // Pose and Walls at 5 Hz
constexpr uint32_t kSlamStatePeriodMs = 1000; // SlamState at 1 Hz (after each SLAM step)
constexpr uint32_t kNavStatePeriodMs = 200;   // NavState at 5 Hz
constexpr uint32_t kHeartbeatPeriodMs = 1000;
constexpr uint32_t kPoseTimeoutMs = 600;      // nav board: no Pose for this long -> hover

constexpr uint16_t kQualityMax = 100;  // quality fields are percent

enum class SlamStateCode : uint8_t { kInit = 0, kMapping = 1, kPaused = 2, kLost = 3, kFault = 4 };
enum class FlightPhase : uint8_t {
  kOnGround = 0,
  kTakeOff = 1,
  kHover = 2,
  kWallFollow = 3,
  kTurnOnSpot = 4,  // SLAM pauses its map update while the nav board reports this phase
  kLanding = 5,
  kManual = 6,
  kFailsafe = 7,
};
enum class MissionState : uint8_t { kIdle = 0, kRunning = 1, kComplete = 2, kAborted = 3 };
enum class SlamCommandCode : uint8_t { kStart = 1, kStop = 2, kResetMap = 3 };

// Pose.flags
constexpr uint8_t kPoseValid = 0x01;
constexpr uint8_t kPoseMapUpdated = 0x02;  // this pose closed a 1 Hz SLAM step
// The scan measured x (a wall across x within reach); clear: x is the SLAM's prediction, and
// its difference is no velocity. Same for y.
constexpr uint8_t kPoseXMeasured = 0x04;
constexpr uint8_t kPoseYMeasured = 0x08;
constexpr uint8_t kPoseFlagsMask = 0x0F;
// Walls.flags
constexpr uint8_t kWallLeftValid = 0x01;
constexpr uint8_t kWallFrontValid = 0x02;
constexpr uint8_t kWallRightValid = 0x04;
constexpr uint8_t kOpeningLeft = 0x08;
constexpr uint8_t kWallFlagsMask = 0x0F;
// NavState.flags
constexpr uint8_t kNavVehicleLinkOk = 0x01;
constexpr uint8_t kNavPauseSlam = 0x02;  // pause requested for another reason than turning
// NavFaults.flags: what holds now (the counters say how often it began)
constexpr uint8_t kNavFaultBaroStuck = 0x01;        // the barometer's readings are frozen
constexpr uint8_t kNavFaultBatteryLow = 0x02;       // the battery is below its low level
constexpr uint8_t kNavFaultBatteryCritical = 0x04;  // below critical: the mission was ended
constexpr uint8_t kNavFaultManual = 0x08;           // the pilot has the sticks
constexpr uint8_t kNavFaultFlagsMask = 0x0F;
constexpr uint32_t kNavFaultsPeriodMs = 1000;       // NavFaults at 1 Hz
constexpr uint16_t kBatteryMvMax = 20000;           // the quad link's battery_mv range
constexpr uint8_t kNavVelocityValid = 0x04;  // vx/vy hold the nav board's velocity estimate
// At least one axis of that velocity is dead reckoning (the SLAM does not measure it): the
// SLAM board takes velocity · dt as its motion prior, so the map moves with the vehicle.
constexpr uint8_t kNavDeadReckoning = 0x08;
constexpr uint8_t kNavFlagsMask = 0x0F;

struct Heartbeat {  // both ways, 1 Hz
  static constexpr uint8_t kId = 0x01;
  static constexpr uint8_t kMaxLength = 4;
  uint32_t uptime_ms = 0;
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const Heartbeat&) const;
};

struct Pose {  // SLAM -> nav, 5 Hz
  static constexpr uint8_t kId = 0x10;
  static constexpr uint8_t kMaxLength = 20;
  uint32_t stamp_ms = 0;   // SLAM board clock at the scan the pose belongs to
  int32_t x_mm = 0;        // world frame (origin and axes = take-off pose)
  int32_t y_mm = 0;
  int16_t yaw_mrad = 0;    // laser heading, [-3142, 3142]
  int16_t vx_mm_s = 0;     // world-frame velocity estimate, [-5000, 5000]
  int16_t vy_mm_s = 0;
  uint8_t quality = 0;     // percent, [0, 100]
  uint8_t flags = 0;       // kPose* bits
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const Pose&) const;
};

struct Walls {  // SLAM -> nav, 5 Hz, distances in the body frame from the laser
  static constexpr uint8_t kId = 0x11;
  static constexpr uint8_t kMaxLength = 15;
  uint32_t stamp_ms = 0;
  uint16_t left_mm = 0;          // [0, 30000], 0 when not valid
  uint16_t front_mm = 0;
  uint16_t right_mm = 0;
  uint16_t opening_width_mm = 0; // width of the opening in the left wall, 0 when none
  // Body x of the opening's near edge, [-30000, 30000]: negative when the edge is already
  // behind the vehicle (the follower then turns sooner, not at the next report).
  int16_t opening_ahead_mm = 0;
  uint8_t flags = 0;             // kWall* bits
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const Walls&) const;
};

struct SlamState {  // SLAM -> nav, 1 Hz
  static constexpr uint8_t kId = 0x12;
  static constexpr uint8_t kMaxLength = 17;
  uint32_t stamp_ms = 0;
  SlamStateCode state = SlamStateCode::kInit;
  uint32_t step = 0;             // SLAM steps done
  uint16_t map_lines = 0;
  uint32_t cycle_time_us = 0;    // duration of the last SLAM step
  uint8_t heading_quality = 0;   // percent
  uint8_t fault_code = 0;        // 0 none; board-specific otherwise
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const SlamState&) const;
};

struct NavState {  // nav -> SLAM, 5 Hz
  static constexpr uint8_t kId = 0x20;
  static constexpr uint8_t kMaxLength = 17;
  uint32_t stamp_ms = 0;
  FlightPhase phase = FlightPhase::kOnGround;
  MissionState mission = MissionState::kIdle;
  int32_t altitude_mm = 0;         // from the vehicle's barometer, [-10000, 200000]
  int16_t vehicle_yaw_mrad = 0;    // the vehicle's IMU yaw (a cross-check only), [-3142, 3142]
  uint8_t flags = 0;               // kNav* bits
  int16_t vx_mm_s = 0;             // world-frame velocity estimate (kNavVelocityValid), [-5000, 5000]
  int16_t vy_mm_s = 0;
  bool slam_should_pause() const { return phase == FlightPhase::kTurnOnSpot || (flags & kNavPauseSlam) != 0; }
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const NavState&) const;
};

// nav -> SLAM, 1 Hz: what the nav board detected in the vehicle's reports and on its quad
// link, for the SLAM board's telemetry (the WLAN module is on the SLAM board). Counters since
// power-up, each saturating at 65535.
struct NavFaults {
  static constexpr uint8_t kId = 0x22;
  static constexpr uint8_t kMaxLength = 27;
  uint32_t stamp_ms = 0;
  uint16_t baro_stuck = 0;         // episodes of frozen barometer readings
  uint16_t battery_low = 0;        // episodes below the low level
  uint16_t battery_critical = 0;   // times the critical level ended the mission
  uint16_t pilot_take_overs = 0;   // times the pilot took the sticks in flight
  uint16_t pilot_manual_ds = 0;    // 0.1 s: time the pilot flew, summed
  uint16_t battery_mv = 0;         // mV, [0, 20000]: the filtered voltage the checks use
  uint16_t quadlink_crc = 0;       // quad link frames with a bad CRC
  uint16_t quadlink_dropped = 0;   // quad link bytes outside good frames
  uint16_t quadlink_gaps = 0;      // skips of the vehicle's sequence numbers
  uint8_t flags = 0;               // kNavFault* bits
  // version 4: what the nav board's own flight logic counted
  uint16_t stop_timeouts = 0;      // stops before a turn that never settled (the turn started anyway)
  uint16_t unmatched_poses = 0;    // poses older than the velocity estimator's window (not used)
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const NavFaults&) const;
};

struct SlamCommand {  // nav -> SLAM, on event
  static constexpr uint8_t kId = 0x21;
  static constexpr uint8_t kMaxLength = 1;
  SlamCommandCode command = SlamCommandCode::kStart;
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const SlamCommand&) const;
};

extern const framing::MessageSpec kMessages[];
extern const size_t kMessageCount;

}  // namespace icam::boardlink
