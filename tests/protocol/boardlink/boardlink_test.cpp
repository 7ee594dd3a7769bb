// Board link: golden frames from the README, round trips, range checks, chunking.
#include <gtest/gtest.h>

#include <vector>

#include "protocol/boardlink/messages.h"
#include "protocol/boardlink/receiver.h"
#include "tests/protocol/framing/frame_test_util.h"

using namespace icam;
using namespace icam::boardlink;

namespace {

struct Recorder final : Handler {
  std::vector<Heartbeat> heartbeats;
  std::vector<Pose> poses;
  std::vector<Walls> walls;
  std::vector<SlamState> slam;
  std::vector<NavState> nav;
  std::vector<SlamCommand> commands;
  std::vector<NavFaults> faults;
  void on_heartbeat(const Heartbeat& m, uint8_t) override { heartbeats.push_back(m); }
  void on_pose(const Pose& m) override { poses.push_back(m); }
  void on_walls(const Walls& m) override { walls.push_back(m); }
  void on_slam_state(const SlamState& m) override { slam.push_back(m); }
  void on_nav_state(const NavState& m) override { nav.push_back(m); }
  void on_slam_command(const SlamCommand& m) override { commands.push_back(m); }
  void on_nav_faults(const NavFaults& m) override { faults.push_back(m); }
  bool operator==(const Recorder& o) const {
    return heartbeats == o.heartbeats && poses == o.poses && walls == o.walls && slam == o.slam && nav == o.nav &&
           commands == o.commands && faults == o.faults;
  }
};

template <typename M>
std::vector<uint8_t> encode(framing::Encoder& enc, const M& m) {
  uint8_t out[framing::kMaxFrame];
  size_t n = enc.encode(m, out, sizeof out);
  EXPECT_GT(n, 0u);
  return std::vector<uint8_t>(out, out + n);
}

Pose golden_pose() {
  Pose p;
  p.stamp_ms = 5000;
  p.x_mm = 2500;
  p.y_mm = -1200;
  p.yaw_mrad = -785;
  p.vx_mm_s = 300;
  p.vy_mm_s = -40;
  p.quality = 87;
  p.flags = kPoseValid | kPoseMapUpdated | kPoseYMeasured;  // x not measured
  return p;
}

NavState golden_nav() {
  NavState n;
  n.stamp_ms = 5200;
  n.phase = FlightPhase::kTurnOnSpot;
  n.mission = MissionState::kRunning;
  n.altitude_mm = 1800;
  n.vehicle_yaw_mrad = 12;
  n.flags = kNavVehicleLinkOk | kNavVelocityValid | kNavDeadReckoning;
  n.vx_mm_s = 250;
  n.vy_mm_s = -30;
  return n;
}

// Version 3 frames from the README (Python struct.pack + binascii.crc_hqx).
const std::vector<uint8_t> kGoldenPose = {0xA5, 0x5A, 0x02, 0x04, 0x02, 0x09, 0x10, 0x14, 0x88, 0x13, 0x00, 0x00, 0xC4, 0x09, 0x00, 0x00, 0x50, 0xFB, 0xFF, 0xFF, 0xEF, 0xFC, 0x2C, 0x01, 0xD8, 0xFF, 0x57, 0x0B, 0x40, 0x46};
const std::vector<uint8_t> kGoldenNav = {0xA5, 0x5A, 0x02, 0x04, 0x03, 0x00, 0x20, 0x11, 0x50, 0x14, 0x00, 0x00, 0x04, 0x01, 0x08, 0x07, 0x00, 0x00, 0x0C, 0x00, 0x0D, 0xFA, 0x00, 0xE2, 0xFF, 0xE8, 0x36};
// Walls with the opening's edge 0.35 m behind the vehicle (opening_ahead_mm = -350).
const std::vector<uint8_t> kGoldenWalls = {0xA5, 0x5A, 0x02, 0x04, 0x02, 0x0A, 0x11, 0x0F, 0x88, 0x13, 0x00, 0x00, 0xC8, 0x05, 0x00, 0x00, 0xA2, 0x08, 0xA0, 0x0F, 0xA2, 0xFE, 0x0D, 0x2B, 0x71};
// NavFaults (README): stamp 41000, baro stuck 1, battery low 2, critical 1, take-overs 1,
// manual 1.2 s, 9874 mV, quad link CRC 3, dropped 17, gaps 2, flags low | critical, stop
// timeouts 3, unmatched poses 5 (version 4).
const std::vector<uint8_t> kGoldenNavFaults = {0xA5, 0x5A, 0x02, 0x04, 0x03, 0x04, 0x22, 0x1B, 0x28, 0xA0, 0x00, 0x00, 0x01, 0x00, 0x02, 0x00, 0x01, 0x00, 0x01, 0x00, 0x0C, 0x00, 0x92, 0x26, 0x03, 0x00, 0x11, 0x00, 0x02, 0x00, 0x06, 0x03, 0x00, 0x05, 0x00, 0x08, 0x4F};
NavFaults golden_nav_faults() {
  NavFaults f;
  f.stamp_ms = 41000;
  f.baro_stuck = 1;
  f.battery_low = 2;
  f.battery_critical = 1;
  f.pilot_take_overs = 1;
  f.pilot_manual_ds = 12;
  f.battery_mv = 9874;
  f.quadlink_crc = 3;
  f.quadlink_dropped = 17;
  f.quadlink_gaps = 2;
  f.flags = kNavFaultBatteryLow | kNavFaultBatteryCritical;
  f.stop_timeouts = 3;
  f.unmatched_poses = 5;
  return f;
}
Walls golden_walls() {
  Walls w;
  w.stamp_ms = 5000;
  w.left_mm = 1480;
  w.front_mm = 0;
  w.right_mm = 2210;
  w.opening_width_mm = 4000;
  w.opening_ahead_mm = -350;
  w.flags = kWallLeftValid | kWallRightValid | kOpeningLeft;
  return w;
}

TEST(BoardLink, PoseEncodesToGoldenFrame) {
  auto enc = make_encoder(kSourceSlamBoard);
  enc.set_next_sequence(9);
  EXPECT_EQ(encode(enc, golden_pose()), kGoldenPose);
}

TEST(BoardLink, NavStateEncodesToGoldenFrame) {
  auto enc = make_encoder(kSourceNavBoard);
  EXPECT_EQ(encode(enc, golden_nav()), kGoldenNav);
}

TEST(BoardLink, WallsWithAnEdgeBehindEncodesToGoldenFrame) {
  auto enc = make_encoder(kSourceSlamBoard);
  enc.set_next_sequence(10);
  EXPECT_EQ(encode(enc, golden_walls()), kGoldenWalls);
  Recorder r;
  Receiver rx(r);
  rx.push(test::view(kGoldenWalls));
  ASSERT_EQ(r.walls.size(), 1u);
  EXPECT_EQ(r.walls[0], golden_walls());
  EXPECT_EQ(r.walls[0].opening_ahead_mm, -350);
}

TEST(BoardLink, NavFaultsEncodesToGoldenFrameAndBack) {
  auto enc = make_encoder(kSourceNavBoard);
  enc.set_next_sequence(4);
  EXPECT_EQ(encode(enc, golden_nav_faults()), kGoldenNavFaults);
  Recorder r;
  Receiver rx(r);
  rx.push(test::view(kGoldenNavFaults));
  ASSERT_EQ(r.faults.size(), 1u);
  EXPECT_EQ(r.faults[0], golden_nav_faults());
  EXPECT_EQ(r.faults[0].stop_timeouts, 3);    // version 4's two counters, after the flags
  EXPECT_EQ(r.faults[0].unmatched_poses, 5);
  EXPECT_EQ(rx.bad_payloads(), 0u);
  // A version-3 NavFaults (23 bytes) is a bad version, not misread.
  std::vector<uint8_t> v3 = kGoldenNavFaults;
  v3[3] = 0x03;
  Receiver rx3(r);
  rx3.push(test::view(v3));
  EXPECT_EQ(r.faults.size(), 1u);
  EXPECT_EQ(rx3.frame_stats().bad_version, 1u);
}

TEST(BoardLink, GoldenFramesDecode) {
  Recorder r;
  Receiver rx(r);
  rx.push(test::view(kGoldenPose));
  rx.push(test::view(kGoldenNav));
  ASSERT_EQ(r.poses.size(), 1u);
  EXPECT_EQ(r.poses[0], golden_pose());
  ASSERT_EQ(r.nav.size(), 1u);
  EXPECT_EQ(r.nav[0], golden_nav());
  EXPECT_TRUE(r.nav[0].slam_should_pause());
}

// The README's vectors, read field by field: which axes the pose measured, and the nav
// board's dead-reckoned velocity (version 3).
TEST(BoardLink, FramesCarryMeasuredAxesAndNavVelocity) {
  Recorder r;
  Receiver rx(r);
  rx.push(test::view(kGoldenPose));
  rx.push(test::view(kGoldenNav));
  ASSERT_EQ(r.poses.size(), 1u);
  ASSERT_EQ(r.nav.size(), 1u);
  EXPECT_EQ(r.poses[0].flags & kPoseXMeasured, 0);
  EXPECT_NE(r.poses[0].flags & kPoseYMeasured, 0);
  EXPECT_NE(r.nav[0].flags & kNavVelocityValid, 0);
  EXPECT_NE(r.nav[0].flags & kNavDeadReckoning, 0);
  EXPECT_EQ(r.nav[0].vx_mm_s, 250);
  EXPECT_EQ(r.nav[0].vy_mm_s, -30);
  EXPECT_EQ(kVersion, 4);
}

TEST(BoardLink, SlamPausesOnlyWhenTurningOrAsked) {
  NavState n = golden_nav();
  n.phase = FlightPhase::kWallFollow;
  EXPECT_FALSE(n.slam_should_pause());
  n.flags |= kNavPauseSlam;
  EXPECT_TRUE(n.slam_should_pause());
}

std::vector<uint8_t> mixed_stream(Recorder& expected) {
  auto slam = make_encoder(kSourceSlamBoard);
  auto nav = make_encoder(kSourceNavBoard);
  std::vector<uint8_t> bytes;
  auto add = [&](std::vector<uint8_t> f) { bytes.insert(bytes.end(), f.begin(), f.end()); };
  for (uint32_t i = 0; i < 25; ++i) {
    Pose p = golden_pose();
    p.stamp_ms = 200 * i;
    p.x_mm = int32_t(i * 100);
    add(encode(slam, p));
    expected.poses.push_back(p);
    Walls w{200 * i, 1500, 3000, 2200, uint16_t(i == 10 ? 1800 : 0), int16_t(i == 10 ? 700 : (i == 11 ? -400 : 0)),
            uint8_t(kWallLeftValid | kWallFrontValid | kWallRightValid | (i == 10 ? kOpeningLeft : 0))};
    add(encode(slam, w));
    expected.walls.push_back(w);
    NavState n = golden_nav();
    n.stamp_ms = 200 * i + 10;
    n.phase = (i % 5 == 4) ? FlightPhase::kTurnOnSpot : FlightPhase::kWallFollow;
    add(encode(nav, n));
    expected.nav.push_back(n);
    if (i % 5 == 0) {
      SlamState s{200 * i, SlamStateCode::kMapping, i / 5, uint16_t(3 * i), 412000, 93, 0};
      add(encode(slam, s));
      expected.slam.push_back(s);
      Heartbeat h{200 * i};
      add(encode(nav, h));
      expected.heartbeats.push_back(h);
    }
  }
  SlamCommand c{SlamCommandCode::kResetMap};
  add(encode(nav, c));
  expected.commands.push_back(c);
  NavFaults f = golden_nav_faults();
  add(encode(nav, f));
  expected.faults.push_back(f);
  return bytes;
}

TEST(BoardLink, EveryMessageRoundTripsWholeByteByByteAndChunked) {
  Recorder expected;
  auto bytes = mixed_stream(expected);
  Recorder whole, single;
  Receiver rw(whole), rs(single);
  rw.push(test::view(bytes));
  for (uint8_t b : bytes) rs.push(b);
  EXPECT_TRUE(whole == expected);
  EXPECT_TRUE(single == expected);
  EXPECT_EQ(rw.frame_stats().errors(), 0u);
  EXPECT_EQ(rw.frame_stats().sequence_gaps, 0u);
  for (uint32_t seed = 1; seed < 10; ++seed) {
    Recorder chunked;
    Receiver rc(chunked);
    test::feed_in_random_chunks(bytes, seed, 64, [&](std::span<const uint8_t> c) {
      rc.push(ByteView(c.data(), c.size()));
    });
    EXPECT_TRUE(chunked == expected) << seed;
  }
}

TEST(BoardLink, OutOfRangeFieldsAreBadPayloads) {
  auto slam = make_encoder(kSourceSlamBoard);
  auto nav = make_encoder(kSourceNavBoard);
  std::vector<std::vector<uint8_t>> frames;
  Pose p = golden_pose();
  p.quality = 101;
  frames.push_back(encode(slam, p));
  Walls w{};
  w.left_mm = 30001;
  frames.push_back(encode(slam, w));
  Walls behind{};
  behind.opening_ahead_mm = -30001;
  frames.push_back(encode(slam, behind));
  Walls ahead{};
  ahead.opening_ahead_mm = 30001;
  frames.push_back(encode(slam, ahead));
  SlamState s{};
  s.state = static_cast<SlamStateCode>(5);
  frames.push_back(encode(slam, s));
  NavState n = golden_nav();
  n.phase = static_cast<FlightPhase>(8);
  frames.push_back(encode(nav, n));
  Pose unknown_flag = golden_pose();
  unknown_flag.flags = 0x10;  // bits above 3 are not defined in version 3
  frames.push_back(encode(slam, unknown_flag));
  NavState fast = golden_nav();
  fast.vx_mm_s = 5001;
  frames.push_back(encode(nav, fast));
  NavState fast_back = golden_nav();
  fast_back.vy_mm_s = -5001;
  frames.push_back(encode(nav, fast_back));
  NavState nav_flag = golden_nav();
  nav_flag.flags = 0x10;
  frames.push_back(encode(nav, nav_flag));
  SlamCommand c{static_cast<SlamCommandCode>(0)};
  frames.push_back(encode(nav, c));
  NavFaults volts = golden_nav_faults();
  volts.battery_mv = 20001;
  frames.push_back(encode(nav, volts));
  NavFaults bits = golden_nav_faults();
  bits.flags = 0x10;
  frames.push_back(encode(nav, bits));
  Recorder r;
  Receiver rx(r);
  for (auto& f : frames) rx.push(test::view(f));
  EXPECT_EQ(rx.bad_payloads(), frames.size());
  EXPECT_EQ(rx.messages(), 0u);
}

TEST(BoardLink, CorruptedFramesCountedAndNeighboursSurvive) {
  Recorder expected;
  auto bytes = mixed_stream(expected);
  // Frames: Pose 0..29, Walls 30..54, NavState 55..77, SlamState 78..104, ...
  bytes[40] ^= 0x10;                        // a bit flip inside the Walls frame
  bytes.insert(bytes.begin() + 100, 0xA5);  // a false start inside the SlamState frame
  Recorder r;
  Receiver rx(r);
  rx.push(test::view(bytes));
  const size_t total = expected.poses.size() + expected.walls.size() + expected.nav.size() + expected.slam.size() +
                       expected.heartbeats.size() + expected.commands.size() + expected.faults.size();
  EXPECT_EQ(rx.messages(), total - 2);
  EXPECT_EQ(r.walls.size(), expected.walls.size() - 1);
  EXPECT_EQ(r.slam.size(), expected.slam.size() - 1);
  EXPECT_EQ(rx.frame_stats().crc_errors, 2u);
  EXPECT_EQ(rx.frame_stats().errors(), 2u);
  EXPECT_EQ(rx.frame_stats().sequence_gaps, 1u);  // the SLAM board's frames 1 and 2
  EXPECT_EQ(rx.frame_stats().frames_lost, 2u);
  EXPECT_EQ(rx.frame_stats().bytes_dropped, 25u + 28u);
}

}  // namespace
