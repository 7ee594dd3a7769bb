// Telemetry link: golden frames and the map checksum vector from the README, round trips of
// every message, range checks, chunking.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "protocol/telemetry/map_line.h"
#include "protocol/telemetry/messages.h"
#include "protocol/telemetry/receiver.h"
#include "tests/protocol/framing/frame_test_util.h"

using namespace icam;
using namespace icam::telemetry;

namespace {

struct Recorder final : Handler {
  std::vector<Heartbeat> heartbeats;
  std::vector<Pose> poses;
  std::vector<MapLine> lines;
  std::vector<MapLineRemove> removes;
  std::vector<MapChecksum> checksums;
  std::vector<MapSnapshotBegin> snapshots;
  std::vector<SlamStats> stats;
  std::vector<ControllerState> controllers;
  std::vector<MissionStatus> missions;
  std::vector<TextEvent> texts;
  std::vector<FaultCounters> faults;
  std::vector<MapResendRequest> resends;
  std::vector<uint8_t> sources;
  void on_heartbeat(const Heartbeat& m, uint8_t s) override { heartbeats.push_back(m); sources.push_back(s); }
  void on_pose(const Pose& m, uint8_t s) override { poses.push_back(m); sources.push_back(s); }
  void on_map_line(const MapLine& m) override { lines.push_back(m); }
  void on_map_line_remove(const MapLineRemove& m) override { removes.push_back(m); }
  void on_map_checksum(const MapChecksum& m) override { checksums.push_back(m); }
  void on_map_snapshot_begin(const MapSnapshotBegin& m) override { snapshots.push_back(m); }
  void on_slam_stats(const SlamStats& m) override { stats.push_back(m); }
  void on_controller_state(const ControllerState& m) override { controllers.push_back(m); }
  void on_mission_status(const MissionStatus& m) override { missions.push_back(m); }
  void on_text_event(const TextEvent& m, uint8_t s) override { texts.push_back(m); sources.push_back(s); }
  void on_fault_counters(const FaultCounters& m, uint8_t s) override { faults.push_back(m); sources.push_back(s); }
  void on_map_resend_request(const MapResendRequest& m) override { resends.push_back(m); }
  bool operator==(const Recorder& o) const {
    return heartbeats == o.heartbeats && poses == o.poses && lines == o.lines && removes == o.removes &&
           checksums == o.checksums && snapshots == o.snapshots && stats == o.stats && controllers == o.controllers &&
           missions == o.missions && texts == o.texts && faults == o.faults && resends == o.resends &&
           sources == o.sources;
  }
};

template <typename M>
std::vector<uint8_t> encode(framing::Encoder& enc, const M& m) {
  uint8_t out[framing::kMaxFrame];
  size_t n = enc.encode(m, out, sizeof out);
  EXPECT_GT(n, 0u);
  return std::vector<uint8_t>(out, out + n);
}

TEST(TelemetryMap, ChecksumMatchesReadmeVectorWhateverTheOrder) {
  // README "Rebuilding the map" example; the checksum was computed with Python zlib.crc32.
  MapLineData a{3, Axis::kX, 1000, -500, 2500, 12};
  MapLineData b{1, Axis::kY, -2000, 0, 4000, 40};
  MapLineData c{12, Axis::kX, 5200, 100, 300, 2};
  MapLineData unsorted[] = {a, b, c};
  MapLineData sorted[] = {b, a, c};
  MapLineData reversed[] = {c, a, b};
  EXPECT_EQ(map_crc32(unsorted, 3), 0x2AF47F82u);
  EXPECT_EQ(map_crc32(sorted, 3), 0x2AF47F82u);
  EXPECT_EQ(map_crc32(reversed, 3), 0x2AF47F82u);
}

TEST(TelemetryMap, EmptyMapChecksumIsZeroAndAnyFieldChangesIt) {
  EXPECT_EQ(map_crc32(nullptr, 0), 0u);
  MapLineData base[] = {{1, Axis::kY, -2000, 0, 4000, 40}, {3, Axis::kX, 1000, -500, 2500, 12}};
  const uint32_t ref = map_crc32(base, 2);
  for (int field = 0; field < 6; ++field) {
    MapLineData m[2] = {base[0], base[1]};
    switch (field) {
      case 0: m[1].id = 4; break;
      case 1: m[1].axis = Axis::kY; break;
      case 2: m[1].offset_mm += 1; break;
      case 3: m[1].from_mm -= 1; break;
      case 4: m[1].to_mm += 1; break;
      default: m[1].points += 1; break;
    }
    EXPECT_NE(map_crc32(m, 2), ref) << field;
  }
}

TEST(TelemetryMap, LineValidity) {
  EXPECT_TRUE((MapLineData{1, Axis::kX, 0, 0, 0, 2}).valid());
  EXPECT_FALSE((MapLineData{1, Axis::kX, 0, 10, 0, 2}).valid());  // from > to
  EXPECT_FALSE((MapLineData{1, Axis::kX, 0, 0, 10, 1}).valid());  // one point is no line
  EXPECT_FALSE((MapLineData{1, static_cast<Axis>(2), 0, 0, 10, 2}).valid());
  EXPECT_FALSE((MapLineData{1, Axis::kY, kMaxCoordinateMm + 1, 0, 10, 2}).valid());
}

// Version 4 (README "Golden frames", tests/protocol/framing/tools/golden_frames.py).
const std::vector<uint8_t> kGoldenLine = {0xA5, 0x5A, 0x03, 0x04, 0x02, 0x00, 0x20, 0x16, 0x2A, 0x00, 0x00, 0x00, 0x01, 0x07, 0x00, 0x01, 0x30, 0xF8, 0xFF, 0xFF, 0xF4, 0x01, 0x00, 0x00, 0x94, 0x11, 0x00, 0x00, 0x25, 0x00, 0xC7, 0x03};
const std::vector<uint8_t> kGoldenText = {0xA5, 0x5A, 0x03, 0x04, 0x03, 0x01, 0x40, 0x11, 0xD2, 0x04, 0x00, 0x00, 0x02, 0x68, 0x65, 0x61, 0x64, 0x69, 0x6E, 0x67, 0x20, 0x6C, 0x6F, 0x73, 0x74, 0xF9, 0x6C};
const std::vector<uint8_t> kGoldenFaults = {0xA5, 0x5A, 0x03, 0x04, 0x02, 0x05, 0x41, 0x36, 0x60, 0xEA, 0x00, 0x00, 0x13, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x00, 0x14, 0x00, 0x28, 0x00, 0x83, 0x00, 0x01, 0x00, 0x01, 0x00, 0x02, 0x00, 0x01, 0x00, 0x01, 0x00, 0x0C, 0x00, 0x03, 0x00, 0x05, 0x00, 0x02, 0x00, 0x46, 0xA0};

TEST(Telemetry, MapLineEncodesToGoldenFrameAndBack) {
  MapLine m{42, MapOp::kAdd, {7, Axis::kY, -2000, 500, 4500, 37}};
  auto enc = make_encoder(kSourceSlamBoard);
  EXPECT_EQ(encode(enc, m), kGoldenLine);
  Recorder r;
  Receiver rx(r);
  rx.push(test::view(kGoldenLine));
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_EQ(r.lines[0], m);
}

TEST(Telemetry, TextEventEncodesToGoldenFrameAndBack) {
  TextEvent t;
  t.stamp_ms = 1234;
  t.severity = Severity::kWarning;
  ASSERT_TRUE(t.set_text("heading lost"));
  auto enc = make_encoder(kSourceNavBoard);
  enc.set_next_sequence(1);
  EXPECT_EQ(encode(enc, t), kGoldenText);
  Recorder r;
  Receiver rx(r);
  rx.push(test::view(kGoldenText));
  ASSERT_EQ(r.texts.size(), 1u);
  EXPECT_EQ(r.texts[0], t);
  EXPECT_STREQ(r.texts[0].text, "heading lost");
}

TEST(Telemetry, FaultCountersVersion4EncodeToGoldenFrameAndBack) {
  FaultCounters f;
  f.stamp_ms = 60000;
  f[Fault::kLaserErrors] = 19;
  f[Fault::kLaserTimeouts] = 1;
  f[Fault::kLaserStampJumps] = 2;
  f[Fault::kLaserRepeatedStamps] = 20;
  f[Fault::kLaserFrozenScans] = 40;
  f[Fault::kLaserRepairedScans] = 131;
  f[Fault::kVehicleYawJumps] = 1;
  f[Fault::kBaroStuck] = 1;
  f[Fault::kBatteryLow] = 2;
  f[Fault::kBatteryCritical] = 1;
  f[Fault::kPilotTakeOvers] = 1;
  f[Fault::kPilotManualTime] = 12;
  f[Fault::kStopTimeouts] = 3;
  f[Fault::kUnmatchedPoses] = 5;
  f[Fault::kMapSeenThrough] = 2;
  auto enc = make_encoder(kSourceSlamBoard);
  enc.set_next_sequence(5);
  EXPECT_EQ(encode(enc, f), kGoldenFaults);
  Recorder r;
  Receiver rx(r);
  rx.push(test::view(kGoldenFaults));
  ASSERT_EQ(r.faults.size(), 1u);
  EXPECT_EQ(r.faults[0], f);
  // A version-3 frame (22 counters) is refused as a bad version, not misread.
  std::vector<uint8_t> v1 = kGoldenFaults;
  v1[3] = 0x03;
  Receiver rx1(r);
  rx1.push(test::view(v1));
  EXPECT_EQ(r.faults.size(), 1u);
  EXPECT_EQ(rx1.frame_stats().bad_version, 1u);
}

TEST(Telemetry, EveryFaultCounterHasTheReadmesName) {
  // The README's list, in wire order.
  const char* const readme[] = {"laser_errors", "laser_timeouts", "quadlink_crc", "quadlink_dropped", "quadlink_gaps",
                                "boardlink_crc", "boardlink_gaps", "uart_rx_overruns", "uart_tx_overruns",
                                "slam_overruns", "map_full", "watchdog_resets", "laser_stamp_jumps",
                                "laser_repeated_stamps", "laser_frozen_scans", "laser_repaired_scans",
                                "vehicle_yaw_jumps", "baro_stuck", "battery_low", "battery_critical",
                                "pilot_take_overs", "pilot_manual_ds", "stop_timeouts", "unmatched_poses",
                                "map_seen_through"};
  ASSERT_EQ(std::size(readme), kFaultCount);
  for (size_t i = 0; i < kFaultCount; ++i) EXPECT_STREQ(fault_name(static_cast<Fault>(i)), readme[i]) << i;
  EXPECT_EQ(fault_name(Fault::kCount), nullptr);
}

TEST(Telemetry, TextIsCutAt64AndEmptyTextIsAllowed) {
  TextEvent t;
  std::string long_text(80, 'x');
  EXPECT_FALSE(t.set_text(long_text.c_str()));
  EXPECT_EQ(t.length, kMaxTextLength);
  auto enc = make_encoder(kSourceNavBoard);
  auto f = encode(enc, t);
  EXPECT_EQ(f.size(), framing::kOverhead + 5 + kMaxTextLength);
  TextEvent empty;
  ASSERT_TRUE(empty.set_text(""));
  auto g = encode(enc, empty);
  Recorder r;
  Receiver rx(r);
  rx.push(test::view(f));
  rx.push(test::view(g));
  ASSERT_EQ(r.texts.size(), 2u);
  EXPECT_EQ(r.texts[0].length, 64u);
  EXPECT_EQ(r.texts[1].length, 0u);
}

std::vector<uint8_t> every_message(Recorder& expected) {
  auto slam = make_encoder(kSourceSlamBoard);
  auto nav = make_encoder(kSourceNavBoard);
  auto ground = make_encoder(kSourceGroundStation);
  std::vector<uint8_t> bytes;
  auto add = [&](std::vector<uint8_t> f) { bytes.insert(bytes.end(), f.begin(), f.end()); };
  for (uint32_t i = 0; i < 10; ++i) {
    Heartbeat hb{i * 1000};
    add(encode(slam, hb));
    expected.heartbeats.push_back(hb);
    expected.sources.push_back(kSourceSlamBoard);
    Pose p{i * 200, int32_t(i * 300), -int32_t(i * 20), int16_t(i * 100), 1500, uint8_t(90 - i)};
    add(encode(slam, p));
    expected.poses.push_back(p);
    expected.sources.push_back(kSourceSlamBoard);
    MapLine l{i + 1, i == 0 ? MapOp::kAdd : MapOp::kUpdate, {5, Axis::kX, 1000, -100, int32_t(1000 + i), 10}};
    add(encode(slam, l));
    expected.lines.push_back(l);
    MapChecksum c{i + 1, 1, map_crc32(&l.line, 1)};
    add(encode(slam, c));
    expected.checksums.push_back(c);
    SlamStats s{i * 1000, i, 270, 6, 9, 7, 12, 350000 + i};
    add(encode(slam, s));
    expected.stats.push_back(s);
    ControllerState cs{i * 200, boardlink::FlightPhase::kWallFollow, 100, -200, 3000, 0, 1480, 1500, 1950, 2000,
                       -5};
    add(encode(nav, cs));
    expected.controllers.push_back(cs);
  }
  MapLineRemove rm{11, 5};
  add(encode(slam, rm));
  expected.removes.push_back(rm);
  MapSnapshotBegin sb{11, 0};
  add(encode(slam, sb));
  expected.snapshots.push_back(sb);
  MissionStatus ms{9000, boardlink::MissionState::kRunning, boardlink::FlightPhase::kTurnOnSpot,
                   boardlink::SlamStateCode::kPaused, 9000, 12345, 2};
  add(encode(nav, ms));
  expected.missions.push_back(ms);
  TextEvent t;
  t.stamp_ms = 9100;
  t.severity = Severity::kError;
  (void)t.set_text("vehicle link lost");
  add(encode(nav, t));
  expected.texts.push_back(t);
  expected.sources.push_back(kSourceNavBoard);
  FaultCounters fc;
  fc.stamp_ms = 9200;
  for (size_t k = 0; k < kFaultCount; ++k) fc.counters[k] = uint16_t(k * 1000 + 1);
  fc[Fault::kWatchdogResets] = 65535;
  add(encode(nav, fc));
  expected.faults.push_back(fc);
  expected.sources.push_back(kSourceNavBoard);
  MapResendRequest rq{ResendReason::kChecksumMismatch};
  add(encode(ground, rq));
  expected.resends.push_back(rq);
  return bytes;
}

TEST(Telemetry, EveryMessageRoundTripsWholeByteByByteAndChunked) {
  Recorder expected;
  auto bytes = every_message(expected);
  Recorder whole, single;
  Receiver rw(whole), rs(single);
  rw.push(test::view(bytes));
  for (uint8_t b : bytes) rs.push(b);
  EXPECT_TRUE(whole == expected);
  EXPECT_TRUE(single == expected);
  EXPECT_EQ(rw.bad_payloads(), 0u);
  EXPECT_EQ(rw.frame_stats().errors(), 0u);
  EXPECT_EQ(rw.frame_stats().sequence_gaps, 0u);  // three sources, each in order
  for (uint32_t seed = 1; seed < 10; ++seed) {
    Recorder chunked;
    Receiver rc(chunked);
    test::feed_in_random_chunks(bytes, seed, 70, [&](std::span<const uint8_t> c) {
      rc.push(ByteView(c.data(), c.size()));
    });
    EXPECT_TRUE(chunked == expected) << seed;
  }
}

TEST(Telemetry, OutOfRangeFieldsAreBadPayloads) {
  auto slam = make_encoder(kSourceSlamBoard);
  std::vector<std::vector<uint8_t>> frames;
  frames.push_back(encode(slam, MapLine{1, MapOp::kAdd, {1, Axis::kX, 0, 10, 0, 5}}));     // from > to
  frames.push_back(encode(slam, MapLine{1, static_cast<MapOp>(4), {1, Axis::kX, 0, 0, 10, 5}}));
  frames.push_back(encode(slam, Pose{0, 0, 0, 4000, 0, 50}));                              // yaw
  frames.push_back(encode(slam, SlamStats{0, 0, 10, 11, 0, 0, 0, 0}));                     // clusters > points
  frames.push_back(encode(slam, MapResendRequest{static_cast<ResendReason>(3)}));
  TextEvent t;
  (void)t.set_text("bad\x01");
  frames.push_back(encode(slam, t));
  Recorder r;
  Receiver rx(r);
  for (auto& f : frames) rx.push(test::view(f));
  EXPECT_EQ(rx.bad_payloads(), frames.size());
  EXPECT_EQ(rx.messages(), 0u);
}

TEST(Telemetry, GarbageAndCorruptionAreCountedAndSkipped) {
  Recorder expected;
  auto clean = every_message(expected);
  std::vector<uint8_t> bytes = {0x00, 0xA5, 0xA5, 0x5A, 0x03, 0x07};  // garbage, a false header (bad version)
  bytes.insert(bytes.end(), clean.begin(), clean.end());
  Recorder r;
  Receiver rx(r);
  rx.push(test::view(bytes));
  EXPECT_TRUE(r == expected);
  EXPECT_EQ(rx.frame_stats().bytes_dropped, 6u);
  EXPECT_EQ(rx.frame_stats().bad_version, 1u);
}

}  // namespace
