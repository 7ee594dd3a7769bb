#include "protocol/boardlink/messages.h"

namespace icam::boardlink {

using framing::Reader;
using framing::Writer;

namespace {
bool in(int32_t v, int32_t lo, int32_t hi) { return v >= lo && v <= hi; }
}  // namespace

const framing::MessageSpec kMessages[] = {
    {Heartbeat::kId, Heartbeat::kMaxLength, Heartbeat::kMaxLength},
    {Pose::kId, Pose::kMaxLength, Pose::kMaxLength},
    {Walls::kId, Walls::kMaxLength, Walls::kMaxLength},
    {SlamState::kId, SlamState::kMaxLength, SlamState::kMaxLength},
    {NavState::kId, NavState::kMaxLength, NavState::kMaxLength},
    {SlamCommand::kId, SlamCommand::kMaxLength, SlamCommand::kMaxLength},
    {NavFaults::kId, NavFaults::kMaxLength, NavFaults::kMaxLength},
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
  w.i16(vx_mm_s);
  w.i16(vy_mm_s);
  w.u8(quality);
  w.u8(flags);
}
bool Pose::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  x_mm = r.i32();
  y_mm = r.i32();
  yaw_mrad = r.i16();
  vx_mm_s = r.i16();
  vy_mm_s = r.i16();
  quality = r.u8();
  flags = r.u8();
  return r.done() && in(yaw_mrad, -3142, 3142) && in(vx_mm_s, -5000, 5000) && in(vy_mm_s, -5000, 5000) &&
         quality <= kQualityMax && (flags & ~kPoseFlagsMask) == 0;
}
bool Pose::operator==(const Pose& o) const {
  return stamp_ms == o.stamp_ms && x_mm == o.x_mm && y_mm == o.y_mm && yaw_mrad == o.yaw_mrad &&
         vx_mm_s == o.vx_mm_s && vy_mm_s == o.vy_mm_s && quality == o.quality && flags == o.flags;
}

void Walls::write(Writer& w) const {
  w.u32(stamp_ms);
  w.u16(left_mm);
  w.u16(front_mm);
  w.u16(right_mm);
  w.u16(opening_width_mm);
  w.i16(opening_ahead_mm);
  w.u8(flags);
}
bool Walls::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  left_mm = r.u16();
  front_mm = r.u16();
  right_mm = r.u16();
  opening_width_mm = r.u16();
  opening_ahead_mm = r.i16();
  flags = r.u8();
  constexpr uint16_t kMaxRange = 30000;
  constexpr int32_t kMaxOffset = 30000;  // int32_t: -kMaxRange would wrap where int is 16 bits
  return r.done() && left_mm <= kMaxRange && front_mm <= kMaxRange && right_mm <= kMaxRange &&
         opening_width_mm <= kMaxRange && in(opening_ahead_mm, -kMaxOffset, kMaxOffset) && (flags & ~kWallFlagsMask) == 0;
}
bool Walls::operator==(const Walls& o) const {
  return stamp_ms == o.stamp_ms && left_mm == o.left_mm && front_mm == o.front_mm && right_mm == o.right_mm &&
         opening_width_mm == o.opening_width_mm && opening_ahead_mm == o.opening_ahead_mm && flags == o.flags;
}

void SlamState::write(Writer& w) const {
  w.u32(stamp_ms);
  w.u8(static_cast<uint8_t>(state));
  w.u32(step);
  w.u16(map_lines);
  w.u32(cycle_time_us);
  w.u8(heading_quality);
  w.u8(fault_code);
}
bool SlamState::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  const uint8_t s = r.u8();
  state = static_cast<SlamStateCode>(s);
  step = r.u32();
  map_lines = r.u16();
  cycle_time_us = r.u32();
  heading_quality = r.u8();
  fault_code = r.u8();
  return r.done() && s <= 4 && heading_quality <= kQualityMax;
}
bool SlamState::operator==(const SlamState& o) const {
  return stamp_ms == o.stamp_ms && state == o.state && step == o.step && map_lines == o.map_lines &&
         cycle_time_us == o.cycle_time_us && heading_quality == o.heading_quality && fault_code == o.fault_code;
}

void NavState::write(Writer& w) const {
  w.u32(stamp_ms);
  w.u8(static_cast<uint8_t>(phase));
  w.u8(static_cast<uint8_t>(mission));
  w.i32(altitude_mm);
  w.i16(vehicle_yaw_mrad);
  w.u8(flags);
  w.i16(vx_mm_s);
  w.i16(vy_mm_s);
}
bool NavState::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  const uint8_t ph = r.u8();
  const uint8_t mi = r.u8();
  phase = static_cast<FlightPhase>(ph);
  mission = static_cast<MissionState>(mi);
  altitude_mm = r.i32();
  vehicle_yaw_mrad = r.i16();
  flags = r.u8();
  vx_mm_s = r.i16();
  vy_mm_s = r.i16();
  return r.done() && ph <= 7 && mi <= 3 && in(altitude_mm, -10000, 200000) && in(vehicle_yaw_mrad, -3142, 3142) &&
         (flags & ~kNavFlagsMask) == 0 && in(vx_mm_s, -5000, 5000) && in(vy_mm_s, -5000, 5000);
}
bool NavState::operator==(const NavState& o) const {
  return stamp_ms == o.stamp_ms && phase == o.phase && mission == o.mission && altitude_mm == o.altitude_mm &&
         vehicle_yaw_mrad == o.vehicle_yaw_mrad && flags == o.flags && vx_mm_s == o.vx_mm_s && vy_mm_s == o.vy_mm_s;
}

void SlamCommand::write(Writer& w) const { w.u8(static_cast<uint8_t>(command)); }
bool SlamCommand::read(ByteView p) {
  Reader r(p);
  const uint8_t c = r.u8();
  command = static_cast<SlamCommandCode>(c);
  return r.done() && c >= 1 && c <= 3;
}
bool SlamCommand::operator==(const SlamCommand& o) const { return command == o.command; }

void NavFaults::write(Writer& w) const {
  w.u32(stamp_ms);
  w.u16(baro_stuck);
  w.u16(battery_low);
  w.u16(battery_critical);
  w.u16(pilot_take_overs);
  w.u16(pilot_manual_ds);
  w.u16(battery_mv);
  w.u16(quadlink_crc);
  w.u16(quadlink_dropped);
  w.u16(quadlink_gaps);
  w.u8(flags);
  w.u16(stop_timeouts);
  w.u16(unmatched_poses);
}
bool NavFaults::read(ByteView p) {
  Reader r(p);
  stamp_ms = r.u32();
  baro_stuck = r.u16();
  battery_low = r.u16();
  battery_critical = r.u16();
  pilot_take_overs = r.u16();
  pilot_manual_ds = r.u16();
  battery_mv = r.u16();
  quadlink_crc = r.u16();
  quadlink_dropped = r.u16();
  quadlink_gaps = r.u16();
  flags = r.u8();
  stop_timeouts = r.u16();
  unmatched_poses = r.u16();
  return r.done() && battery_mv <= kBatteryMvMax && (flags & ~kNavFaultFlagsMask) == 0;
}
bool NavFaults::operator==(const NavFaults& o) const {
  return stamp_ms == o.stamp_ms && baro_stuck == o.baro_stuck && battery_low == o.battery_low &&
         battery_critical == o.battery_critical && pilot_take_overs == o.pilot_take_overs &&
         pilot_manual_ds == o.pilot_manual_ds && battery_mv == o.battery_mv && quadlink_crc == o.quadlink_crc &&
         quadlink_dropped == o.quadlink_dropped && quadlink_gaps == o.quadlink_gaps && flags == o.flags &&
         stop_timeouts == o.stop_timeouts && unmatched_poses == o.unmatched_poses;
}

}  // namespace icam::boardlink
