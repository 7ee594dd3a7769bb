// The byte path on a log made here: a robot standing still in a 6 m x 4 m room, 40 scans
// 0.25 s apart (slower than the board's 5 scans/s, so every scan reaches it), through the
// Hokuyo twin and icam-host. Whatever the wire does to the data (steps, 1° clusters, mm,
// SCIP's encoding), the board must see the room it was shown: its pose stays where it
// started and every logged scan is used once.
#include "rig/replay/through_wire.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace rig::replay {
namespace {

constexpr double kHalfX_m = 3.0, kHalfY_m = 2.0;     // the room, centred on the origin
constexpr double kRobotX_m = 1.0, kRobotY_m = 0.5;  // where the robot stands
constexpr double kRobotYaw_rad = 10.0 * M_PI / 180.0;
constexpr std::size_t kScans = 40, kBeams = 180;
constexpr double kScanPeriod_s = 0.25;

// Range from the robot along a beam at `bearing` (robot frame) to the room's walls.
double range_to_walls(double bearing) {
  const double a = kRobotYaw_rad + bearing, dx = std::cos(a), dy = std::sin(a);
  double best = std::numeric_limits<double>::infinity();
  if (dx > 1e-12) best = std::min(best, (kHalfX_m - kRobotX_m) / dx);
  if (dx < -1e-12) best = std::min(best, (-kHalfX_m - kRobotX_m) / dx);
  if (dy > 1e-12) best = std::min(best, (kHalfY_m - kRobotY_m) / dy);
  if (dy < -1e-12) best = std::min(best, (-kHalfY_m - kRobotY_m) / dy);
  return best;
}

CarmenLog standing_in_a_room() {
  CarmenLog log;
  for (std::size_t k = 0; k < kScans; ++k) {
    LaserMessage m;
    for (std::size_t i = 0; i < kBeams; ++i) {
      const double bearing = -M_PI / 2.0 + static_cast<double>(i) * M_PI / static_cast<double>(kBeams - 1);
      // A millimetre or two of deterministic "noise", different in every scan: a real
      // sensor never repeats a scan exactly, and the board drops exact copies.
      const double noise_m = static_cast<double>(static_cast<int>((i * 7 + k * 13) % 5) - 2) * 0.001;
      m.ranges_m.push_back(std::round((range_to_walls(bearing) + noise_m) * 1000.0) / 1000.0);
    }
    m.ipc_timestamp_s = 1000.0 + static_cast<double>(k) * kScanPeriod_s;
    log.scans.push_back(m);
  }
  return log;
}

TEST(ReplayThroughWireRoom, TheBoardSeesTheRoomItWasShown) {
  const CarmenLog log = standing_in_a_room();
  WireOptions w;
  w.icam_host = std::filesystem::path(ICAM_BINARY_DIR) / "target/ports/host/icam-host";
  w.ports_dir = std::filesystem::path(ICAM_BINARY_DIR) / "replay_wire_room_ports";
  nlohmann::ordered_json report;
  const ReplayResult r = replay_through_wire(log, real_log_options(), w, &report);
  ASSERT_TRUE(r.started);
  EXPECT_EQ(r.start_scan, 0u);
  EXPECT_EQ(report.at("logged_scans_never_shown"), 0);
  EXPECT_EQ(report.at("poses_unmatched"), 0);
  // Every scan used once: the copies (a 0.25 s scan shown on two 0.2 s sweeps) are dropped.
  EXPECT_EQ(r.estimates.size(), kScans);
  for (const ScanEstimate& e : r.estimates) {
    EXPECT_NEAR(e.pose.x_m, 0.0, 0.02) << "scan " << e.scan;
    EXPECT_NEAR(e.pose.y_m, 0.0, 0.02) << "scan " << e.scan;
    EXPECT_NEAR(wrap_pi(e.pose.yaw_rad - r.initial_yaw_rad), 0.0, 0.5 * M_PI / 180.0) << "scan " << e.scan;
  }
  // The start heading is the robot's yaw on the room's axes, so the board's world frame is
  // the room's, moved to where the robot stands.
  EXPECT_NEAR(r.initial_yaw_rad, kRobotYaw_rad, 0.5 * M_PI / 180.0);
  // The three walls in the SICK's 180° (ahead, left, right) are the board's map, one line
  // each, where they are (a mirrored or shifted beam geometry would move them); the wall
  // behind is never seen.
  ASSERT_EQ(r.map.size(), 3u);
  int found = 0;
  for (const icam::slam::MapLine& l : r.map) {
    if (l.axis == icam::slam::Axis::kY && std::abs(l.offset_m - (kHalfX_m - kRobotX_m)) < 0.03) ++found;    // ahead
    if (l.axis == icam::slam::Axis::kX && std::abs(l.offset_m - (kHalfY_m - kRobotY_m)) < 0.03) ++found;    // left
    if (l.axis == icam::slam::Axis::kX && std::abs(l.offset_m - (-kHalfY_m - kRobotY_m)) < 0.03) ++found;   // right
  }
  EXPECT_EQ(found, 3);
}

// A keyframe log (the Radish corrected logs): no usable clock, replayed on the nominal
// 1 s a scan. The board's 5 scans/s show each keyframe on 5 sweeps; it must ignore the
// copies without taking the laser for frozen (before: every pose after the first had quality
// 0 and the map was never updated), and use each keyframe once.
TEST(ReplayThroughWireRoom, AKeyframeLogIsNotAFrozenLaser) {
  constexpr std::size_t kKeyframes = 12;
  CarmenLog log = standing_in_a_room();
  log.scans.resize(kKeyframes);
  for (std::size_t k = 4; k < kKeyframes; ++k) log.scans[k].ipc_timestamp_s = 4.29497e9 + static_cast<double>(k);
  WireOptions w;
  w.icam_host = std::filesystem::path(ICAM_BINARY_DIR) / "target/ports/host/icam-host";
  w.ports_dir = std::filesystem::path(ICAM_BINARY_DIR) / "replay_wire_keyframe_ports";
  nlohmann::ordered_json report;
  const ReplayResult r = replay_through_wire(log, real_log_options(), w, &report);
  ASSERT_TRUE(r.started);
  EXPECT_TRUE(r.nominal_clock);
  EXPECT_EQ(report.value("board_frozen_scans", 0), 6);  // 5 sweeps a keyframe: 4 copies in a row, and 1 to spare
  EXPECT_FALSE(report.contains("warning"));
  EXPECT_GE(report.at("sweeps_showing_previous_scan").get<std::size_t>(), 3 * kKeyframes);  // the copies are there
  EXPECT_EQ(report.at("logged_scans_never_shown"), 0);
  EXPECT_EQ(r.estimates.size(), kKeyframes);  // each keyframe used once
  EXPECT_EQ(report.at("poses_quality_zero"), 0);
  EXPECT_GE(r.map_updates, kKeyframes - 1);
  for (const ScanEstimate& e : r.estimates) {
    EXPECT_NEAR(e.pose.x_m, 0.0, 0.02) << "scan " << e.scan;
    EXPECT_NEAR(e.pose.y_m, 0.0, 0.02) << "scan " << e.scan;
  }
}

}  // namespace
}  // namespace rig::replay
