// The telemetry link to the ground station (version 4, kVersion). Specification: README.md here.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/boardlink/messages.h"
#include "protocol/common/bytes.h"
#include "protocol/framing/frame.h"
#include "protocol/framing/wire.h"
#include "protocol/telemetry/map_line.h"

namespace icam::telemetry {

constexpr framing::LinkId kLink = framing::LinkId::kTelemetry;
constexpr uint8_t kVersion = 4;  // 4: FaultCounters has 25 counters (3: 22, 2: 17, 1: 12)
constexpr uint32_t kBitRate = 115200;  // 8N1 to the WLAN module's serial bridge

constexpr uint8_t kSourceSlamBoard = 0x02;
constexpr uint8_t kSourceNavBoard = 0x03;
constexpr uint8_t kSourceGroundStation = 0x04;

constexpr uint32_t kPosePeriodMs = 200;
constexpr uint32_t kMapChecksumPeriodMs = 1000;
constexpr uint32_t kStatsPeriodMs = 1000;
constexpr size_t kMaxTextLength = 64;

using boardlink::FlightPhase;
using boardlink::MissionState;
using boardlink::SlamStateCode;

enum class MapOp : uint8_t { kAdd = 1, kUpdate = 2, kSnapshot = 3 };
enum class Severity : uint8_t { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3 };
enum class ResendReason : uint8_t { kStartUp = 0, kChecksumMismatch = 1, kRevisionGap = 2 };

// FaultCounters.counters[] indices.
enum class Fault : uint8_t {
  kLaserErrors = 0,     // SCIP replies with an error status
  kLaserTimeouts,       // no scan within its period
  kQuadlinkCrc,
  kQuadlinkDropped,     // bytes dropped, saturating at 65535
  kQuadlinkGaps,
  kBoardlinkCrc,
  kBoardlinkGaps,
  kUartRxOverruns,
  kUartTxOverruns,
  kSlamOverruns,        // SLAM steps longer than their 1 s period
  kMapFull,             // lines refused because the map was full
  kWatchdogResets,
  // version 2: what the SLAM board detects in a well-formed laser stream and the IMU yaw
  kLaserStampJumps,     // sensor stamp did not follow the board clock (scan kept)
  kLaserRepeatedStamps, // scans dropped because their stamp did not advance
  kLaserFrozenScans,    // scans bit-identical to the one before (not used)
  kLaserRepairedScans,  // scans kept with damaged data lines (those values dropped)
  kVehicleYawJumps,     // IMU yaw changes between scans too fast for a turn (not used)
  // version 3: what the nav board detects in the vehicle's reports (via the board link)
  kBaroStuck,           // episodes of frozen barometer readings
  kBatteryLow,          // episodes of the battery below its low level
  kBatteryCritical,     // times the critical battery level ended the mission
  kPilotTakeOvers,      // times the pilot took the sticks during a mission
  kPilotManualTime,     // 0.1 s: time the pilot flew, summed
  // version 4: what the boards' own flight and mapping logic counted
  kStopTimeouts,        // nav: stops before a turn that never settled (turned anyway)
  kUnmatchedPoses,      // nav: poses older than the velocity estimator's window (not used)
  kMapSeenThrough,      // SLAM: map lines removed because the laser saw through them at altitude
  kCount
};
constexpr size_t kFaultCount = static_cast<size_t>(Fault::kCount);
// The counter's name in reports (snake case, as in the README's list); nullptr out of range.
const char* fault_name(Fault f);

struct Heartbeat {
  static constexpr uint8_t kId = 0x01;
  static constexpr uint8_t kMaxLength = 4;
  uint32_t uptime_ms = 0;
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const Heartbeat&) const;
};

struct Pose {  // 5 Hz
  static constexpr uint8_t kId = 0x10;
  static constexpr uint8_t kMaxLength = 19;
  uint32_t stamp_ms = 0;
  int32_t x_mm = 0;
  int32_t y_mm = 0;
  int16_t yaw_mrad = 0;     // [-3142, 3142]
  int32_t altitude_mm = 0;  // [-10000, 200000]
  uint8_t quality = 0;      // percent
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const Pose&) const;
};

struct MapLine {  // on change (add/update) or as part of a snapshot
  static constexpr uint8_t kId = 0x20;
  static constexpr uint8_t kMaxLength = 5 + MapLineData::kWireSize;
  uint32_t revision = 0;  // map revision after this change (snapshot: the snapshot's revision)
  MapOp op = MapOp::kAdd;
  MapLineData line;
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const MapLine&) const;
};

struct MapLineRemove {
  static constexpr uint8_t kId = 0x21;
  static constexpr uint8_t kMaxLength = 6;
  uint32_t revision = 0;
  uint16_t id = 0;
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const MapLineRemove&) const;
};

struct MapChecksum {  // 1 Hz, after each SLAM step, and after a snapshot
  static constexpr uint8_t kId = 0x22;
  static constexpr uint8_t kMaxLength = 10;
  uint32_t revision = 0;
  uint16_t line_count = 0;
  uint32_t crc32 = 0;  // map_crc32() of the board's map at this revision
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const MapChecksum&) const;
};

struct MapSnapshotBegin {  // the board re-sends its whole map: clear yours
  static constexpr uint8_t kId = 0x23;
  static constexpr uint8_t kMaxLength = 6;
  uint32_t revision = 0;
  uint16_t line_count = 0;  // MapLine(kSnapshot) messages that follow
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const MapSnapshotBegin&) const;
};

struct SlamStats {  // 1 Hz, after each SLAM step
  static constexpr uint8_t kId = 0x30;
  static constexpr uint8_t kMaxLength = 22;
  uint32_t stamp_ms = 0;
  uint32_t step = 0;
  uint16_t points = 0;            // valid scan points after preprocessing
  uint16_t clusters = 0;
  uint16_t lines_extracted = 0;   // split-and-merge output
  uint16_t lines_orthogonal = 0;  // passed the orthogonal fit
  uint16_t map_lines = 0;
  uint32_t cycle_time_us = 0;
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const SlamStats&) const;
};

struct ControllerState {  // 5 Hz, nav board
  static constexpr uint8_t kId = 0x31;
  static constexpr uint8_t kMaxLength = 27;
  uint32_t stamp_ms = 0;
  FlightPhase phase = FlightPhase::kOnGround;
  int16_t u_x = 0, u_y = 0, u_z = 0, u_psi = 0;  // sticks sent, x32767 as on the quad link
  int32_t altitude_mm = 0;
  int32_t altitude_ref_mm = 0;
  uint16_t wall_left_mm = 0;
  uint16_t wall_left_ref_mm = 0;
  int16_t yaw_ref_mrad = 0;  // [-3142, 3142]
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const ControllerState&) const;
};

struct MissionStatus {  // 1 Hz, nav board
  static constexpr uint8_t kId = 0x32;
  static constexpr uint8_t kMaxLength = 17;
  uint32_t stamp_ms = 0;
  MissionState mission = MissionState::kIdle;
  FlightPhase phase = FlightPhase::kOnGround;
  SlamStateCode slam = SlamStateCode::kInit;
  uint32_t elapsed_ms = 0;
  uint32_t distance_mm = 0;
  uint16_t turns = 0;
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const MissionStatus&) const;
};

struct TextEvent {  // on event
  static constexpr uint8_t kId = 0x40;
  static constexpr uint8_t kMinLength = 5;
  static constexpr uint8_t kMaxLength = 5 + kMaxTextLength;
  uint32_t stamp_ms = 0;
  Severity severity = Severity::kInfo;
  uint8_t length = 0;                       // bytes of text, 0..64
  char text[kMaxTextLength + 1] = {};       // printable ASCII, NUL-terminated here, not on the wire
  // Copies up to 64 bytes of s; returns false when it had to cut.
  bool set_text(const char* s);
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const TextEvent&) const;
};

struct FaultCounters {  // 1 Hz, each board
  static constexpr uint8_t kId = 0x41;
  static constexpr uint8_t kMaxLength = 4 + 2 * kFaultCount;
  uint32_t stamp_ms = 0;
  uint16_t counters[kFaultCount] = {};  // saturate at 65535
  uint16_t& operator[](Fault f) { return counters[static_cast<size_t>(f)]; }
  uint16_t operator[](Fault f) const { return counters[static_cast<size_t>(f)]; }
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const FaultCounters&) const;
};

struct MapResendRequest {  // ground station -> board
  static constexpr uint8_t kId = 0x50;
  static constexpr uint8_t kMaxLength = 1;
  ResendReason reason = ResendReason::kStartUp;
  void write(framing::Writer& w) const;
  bool read(ByteView payload);
  bool operator==(const MapResendRequest&) const;
};

extern const framing::MessageSpec kMessages[];
extern const size_t kMessageCount;

}  // namespace icam::telemetry
