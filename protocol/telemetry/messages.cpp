#include "protocol/telemetry/messages.h"

namespace icam::telemetry {

using framing::Reader;
using framing::Writer;

namespace {
bool in(int32_t v, int32_t lo, int32_t hi) { return v >= lo && v <= hi; }
bool yaw_ok(int16_t v) { return in(v, -3142, 3142); }
bool altitude_ok(int32_t v) { return in(v, -10000, 200000); }
bool stick_ok(int16_t v) { return v != INT16_MIN; }
}  // namespace

const framing::MessageSpec kMessages[] = {
    {Heartbeat::kId, Heartbeat::kMaxLength, Heartbeat::kMaxLength},
    {Pose::kId, Pose::kMaxLength, Pose::kMaxLength},
    {MapLine::kId, MapLine::kMaxLength, MapLine::kMaxLength},
    {MapLineRemove::kId, MapLineRemove::kMaxLength, MapLineRemove::kMaxLength},
    {MapChecksum::kId, MapChecksum::kMaxLength, MapChecksum::kMaxLength},
    {MapSnapshotBegin::kId, MapSnapshotBegin::kMaxLength, MapSnapshotBegin::kMaxLength},
    {SlamStats::kId, SlamStats::kMaxLength, SlamStats::kMaxLength},
    {ControllerState::kId, ControllerState::kMaxLength, ControllerState::kMaxLength},
    {MissionStatus::kId, MissionStatus::kMaxLength, MissionStatus::kMaxLength},
    {TextEvent::kId, TextEvent::kMinLength, TextEvent::kMaxLength},
    {FaultCounters::kId, FaultCounters::kMaxLength, FaultCounters::kMaxLength},
    {MapResendRequest::kId, MapResendRequest::kMaxLength, MapResendRequest::kMaxLength},
};
const size_t kMessageCount = sizeof(kMessages) / sizeof(kMessages[0]);

void Heartbeat::write(Writer& w) const { w.u32(uptime_ms); }
bool Heartbeat::read(ByteView p) {
  Reader r(p);
  uptime_ms = r.u32();
  return r.done();
}
bool Heartbeat::operator==(const Heartbeat& o) const { return uptime_ms == o.uptime_ms; }

void Pose::write(Writer& w) const {
  w.u32(stamp_ms);
  w.i32(x_mm);
  w.i32(y_mm);
  w.i16(yaw_mrad);
  w.i32(altitude_mm);
  w.u8(quality);
}
bool Pose::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  x_mm = r.i32();
  y_mm = r.i32();
  yaw_mrad = r.i16();
  altitude_mm = r.i32();
  quality = r.u8();
  return r.done() && yaw_ok(yaw_mrad) && altitude_ok(altitude_mm) && quality <= 100;
}
bool Pose::operator==(const Pose& o) const {
  return stamp_ms == o.stamp_ms && x_mm == o.x_mm && y_mm == o.y_mm && yaw_mrad == o.yaw_mrad &&
         altitude_mm == o.altitude_mm && quality == o.quality;
}

void MapLine::write(Writer& w) const {
  w.u32(revision);
  w.u8(static_cast<uint8_t>(op));
  line.write(w);
}
bool MapLine::read(ByteView p) {
  Reader r(p);
  revision = r.u32();
  const uint8_t o = r.u8();
  op = static_cast<MapOp>(o);
  line.read(r);
  return r.done() && o >= 1 && o <= 3 && line.valid();
}
bool MapLine::operator==(const MapLine& o) const { return revision == o.revision && op == o.op && line == o.line; }

void MapLineRemove::write(Writer& w) const {
  w.u32(revision);
  w.u16(id);
}
bool MapLineRemove::read(ByteView p) {
  Reader r(p);
  revision = r.u32();
  id = r.u16();
  return r.done();
}
bool MapLineRemove::operator==(const MapLineRemove& o) const { return revision == o.revision && id == o.id; }

void MapChecksum::write(Writer& w) const {
  w.u32(revision);
  w.u16(line_count);
  w.u32(crc32);
}
bool MapChecksum::read(ByteView p) {
  Reader r(p);
  revision = r.u32();
  line_count = r.u16();
  crc32 = r.u32();
  return r.done();
}
bool MapChecksum::operator==(const MapChecksum& o) const {
  return revision == o.revision && line_count == o.line_count && crc32 == o.crc32;
}

void MapSnapshotBegin::write(Writer& w) const {
  w.u32(revision);
  w.u16(line_count);
}
bool MapSnapshotBegin::read(ByteView p) {
  Reader r(p);
  revision = r.u32();
  line_count = r.u16();
  return r.done();
}
bool MapSnapshotBegin::operator==(const MapSnapshotBegin& o) const {
  return revision == o.revision && line_count == o.line_count;
}

void SlamStats::write(Writer& w) const {
  w.u32(stamp_ms);
  w.u32(step);
  w.u16(points);
  w.u16(clusters);
  w.u16(lines_extracted);
  w.u16(lines_orthogonal);
  w.u16(map_lines);
  w.u32(cycle_time_us);
}
bool SlamStats::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  step = r.u32();
  points = r.u16();
  clusters = r.u16();
  lines_extracted = r.u16();
  lines_orthogonal = r.u16();
  map_lines = r.u16();
  cycle_time_us = r.u32();
  return r.done() && clusters <= points && lines_orthogonal <= lines_extracted;
}
bool SlamStats::operator==(const SlamStats& o) const {
  return stamp_ms == o.stamp_ms && step == o.step && points == o.points && clusters == o.clusters &&
         lines_extracted == o.lines_extracted && lines_orthogonal == o.lines_orthogonal && map_lines == o.map_lines &&
         cycle_time_us == o.cycle_time_us;
}

void ControllerState::write(Writer& w) const {
  w.u32(stamp_ms);
  w.u8(static_cast<uint8_t>(phase));
  w.i16(u_x);
  w.i16(u_y);
  w.i16(u_z);
  w.i16(u_psi);
  w.i32(altitude_mm);
  w.i32(altitude_ref_mm);
  w.u16(wall_left_mm);
  w.u16(wall_left_ref_mm);
  w.i16(yaw_ref_mrad);
}
bool ControllerState::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  const uint8_t ph = r.u8();
  phase = static_cast<FlightPhase>(ph);
  u_x = r.i16();
  u_y = r.i16();
  u_z = r.i16();
  u_psi = r.i16();
  altitude_mm = r.i32();
  altitude_ref_mm = r.i32();
  wall_left_mm = r.u16();
  wall_left_ref_mm = r.u16();
  yaw_ref_mrad = r.i16();
  return r.done() && ph <= 7 && stick_ok(u_x) && stick_ok(u_y) && stick_ok(u_z) && stick_ok(u_psi) &&
         altitude_ok(altitude_mm) && altitude_ok(altitude_ref_mm) && wall_left_mm <= 30000 &&
         wall_left_ref_mm <= 30000 && yaw_ok(yaw_ref_mrad);
}
bool ControllerState::operator==(const ControllerState& o) const {
  return stamp_ms == o.stamp_ms && phase == o.phase && u_x == o.u_x && u_y == o.u_y && u_z == o.u_z &&
         u_psi == o.u_psi && altitude_mm == o.altitude_mm && altitude_ref_mm == o.altitude_ref_mm &&
         wall_left_mm == o.wall_left_mm && wall_left_ref_mm == o.wall_left_ref_mm && yaw_ref_mrad == o.yaw_ref_mrad;
}

void MissionStatus::write(Writer& w) const {
  w.u32(stamp_ms);
  w.u8(static_cast<uint8_t>(mission));
  w.u8(static_cast<uint8_t>(phase));
  w.u8(static_cast<uint8_t>(slam));
  w.u32(elapsed_ms);
  w.u32(distance_mm);
  w.u16(turns);
}
bool MissionStatus::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  const uint8_t m = r.u8();
  const uint8_t ph = r.u8();
  const uint8_t s = r.u8();
  mission = static_cast<MissionState>(m);
  phase = static_cast<FlightPhase>(ph);
  slam = static_cast<SlamStateCode>(s);
  elapsed_ms = r.u32();
  distance_mm = r.u32();
  turns = r.u16();
  return r.done() && m <= 3 && ph <= 7 && s <= 4;
}
bool MissionStatus::operator==(const MissionStatus& o) const {
  return stamp_ms == o.stamp_ms && mission == o.mission && phase == o.phase && slam == o.slam &&
         elapsed_ms == o.elapsed_ms && distance_mm == o.distance_mm && turns == o.turns;
}

bool TextEvent::set_text(const char* s) {
  size_t n = 0;
  while (s[n] != '\0' && n < kMaxTextLength) {
    text[n] = s[n];
    ++n;
  }
  text[n] = '\0';
  length = static_cast<uint8_t>(n);
  return s[n] == '\0';
}
void TextEvent::write(Writer& w) const {
  w.u32(stamp_ms);
  w.u8(static_cast<uint8_t>(severity));
  if (length > kMaxTextLength) {
    w.fail();
    return;
  }
  w.bytes(reinterpret_cast<const uint8_t*>(text), length);
}
bool TextEvent::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  const uint8_t s = r.u8();
  severity = static_cast<Severity>(s);
  const size_t n = r.remaining();
  if (!r.ok() || n > kMaxTextLength) return false;
  r.bytes(reinterpret_cast<uint8_t*>(text), n);
  text[n] = '\0';
  length = static_cast<uint8_t>(n);
  for (size_t i = 0; i < n; ++i) {
    if (text[i] < 0x20 || text[i] > 0x7E) return false;  // printable ASCII only
  }
  return r.done() && s <= 3;
}
bool TextEvent::operator==(const TextEvent& o) const {
  if (stamp_ms != o.stamp_ms || severity != o.severity || length != o.length) return false;
  for (size_t i = 0; i < length && i < kMaxTextLength; ++i) {
    if (text[i] != o.text[i]) return false;
  }
  return true;
}

namespace {
const char* const kFaultNames[kFaultCount] = {
    "laser_errors",       "laser_timeouts",        "quadlink_crc",       "quadlink_dropped",
    "quadlink_gaps",      "boardlink_crc",         "boardlink_gaps",     "uart_rx_overruns",
    "uart_tx_overruns",   "slam_overruns",         "map_full",           "watchdog_resets",
    "laser_stamp_jumps",  "laser_repeated_stamps", "laser_frozen_scans", "laser_repaired_scans",
    "vehicle_yaw_jumps",  "baro_stuck",            "battery_low",        "battery_critical",
    "pilot_take_overs",   "pilot_manual_ds",       "stop_timeouts",      "unmatched_poses",
    "map_seen_through",
};
}  // namespace

const char* fault_name(Fault f) {
  const size_t i = static_cast<size_t>(f);
  return i < kFaultCount ? kFaultNames[i] : nullptr;
}

void FaultCounters::write(Writer& w) const {
  w.u32(stamp_ms);
  for (uint16_t c : counters) w.u16(c);
}
bool FaultCounters::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  for (uint16_t& c : counters) c = r.u16();
  return r.done();
}
bool FaultCounters::operator==(const FaultCounters& o) const {
  if (stamp_ms != o.stamp_ms) return false;
  for (size_t i = 0; i < kFaultCount; ++i) {
    if (counters[i] != o.counters[i]) return false;
  }
  return true;
}

void MapResendRequest::write(Writer& w) const { w.u8(static_cast<uint8_t>(reason)); }
bool MapResendRequest::read(ByteView p) {
  Reader r(p);
  const uint8_t v = r.u8();
  reason = static_cast<ResendReason>(v);
  return r.done() && v <= 2;
}
bool MapResendRequest::operator==(const MapResendRequest& o) const { return reason == o.reason; }

}  // namespace icam::telemetry
