// The logged scans as the twin's world: which logged scan a sweep shows, which step carries
// which beam, and "no return" everywhere else. A hand-made log on the UTM-30LX's geometry
// (sweeps every 25 ms from power-on, steps 0.25° apart).
#include "rig/replay/log_scan_server.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rig::replay {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kNoReturnM = 49.9;

// Three beams at -1°, 0°, +1° (steps 536, 540, 544), three scans at log times 0, 0.29, 0.5 s.
CarmenLog three_scans() {
  CarmenLog log;
  const double t[] = {100.0, 100.29, 100.5};
  for (int k = 0; k < 3; ++k) {
    LaserMessage m;
    m.ranges_m = {1.0 + k, 2.0 + k, k == 2 ? 50.0 : 3.0 + k};  // scan 2's last beam: the SICK's no return
    m.ipc_timestamp_s = t[k];
    log.scans.push_back(m);
  }
  return log;
}

class LogScanServerTest : public ::testing::Test {
 protected:
  const devices::hokuyo::HokuyoModel& utm = devices::hokuyo::utm_30lx();
  CarmenLog log = three_scans();
  LogScanServer server{log, {0.0, 0.29, 0.5}, 0, map_beams_to_steps(3, -1.0 * kDeg, 1.0 * kDeg, utm), utm, kNoReturnM};
  // The time step `step` of the sweep starting at sweep_start_s is emitted.
  double at(double sweep_start_s, int step) const { return sweep_start_s + step / 1440.0 * utm.period_s(); }
  double angle(int step) const { return utm.step_angle_rad(static_cast<uint16_t>(step)); }
};

TEST_F(LogScanServerTest, NothingIsSeenBeforeTheStart) {
  EXPECT_FALSE(server.sample(at(0.0, 540), angle(540)).hit);
  EXPECT_TRUE(server.served().empty());
}

TEST_F(LogScanServerTest, EachSweepShowsTheLatestLoggedScanAtItsStart) {
  server.start_at(0.1);  // log time 0 at simulated 0.1 s
  const auto s0 = server.sample(at(0.1, 540), angle(540));
  ASSERT_TRUE(s0.hit);
  EXPECT_DOUBLE_EQ(s0.range_m, 2.0);
  // The sweep starting at 0.375 s (log 0.275 s) shows scan 0 to its last step, although that
  // step is emitted at 0.39375 s (log 0.29375 s), after scan 1's time: one block, one scan.
  const auto late = server.sample(at(0.375, 1080), angle(544));
  ASSERT_TRUE(late.hit);
  EXPECT_DOUBLE_EQ(late.range_m, 3.0);
  // The sweep starting at 0.4 s (log 0.3 s) shows scan 1.
  const auto s1 = server.sample(at(0.4, 536), angle(536));
  ASSERT_TRUE(s1.hit);
  EXPECT_DOUBLE_EQ(s1.range_m, 2.0);
  EXPECT_EQ(server.scan_at(0.6), 2u);  // log 0.5 s
  ASSERT_EQ(server.served().size(), 3u);
  EXPECT_EQ(server.served()[0].scan, 0u);
  EXPECT_EQ(server.served()[1].scan, 0u);
  EXPECT_EQ(server.served()[2].scan, 1u);
  EXPECT_DOUBLE_EQ(server.served()[2].start_s, 0.4);
}

TEST_F(LogScanServerTest, StepsWithoutABeamAndTheSicksNoReturnAreNoReturn) {
  server.start_at(0.0);
  EXPECT_FALSE(server.sample(at(0.0, 538), angle(538)).hit);  // between two beams
  EXPECT_FALSE(server.sample(at(0.0, 100), angle(100)).hit);  // outside the SICK's 180°
  // The half-beam-width samples the twin takes for mixed pixels round to the same step.
  EXPECT_TRUE(server.sample(at(0.0, 540), angle(540) + 0.0015).hit);
  const auto nr = server.sample(at(0.5, 544), angle(544));  // scan 2's 50.00 m
  EXPECT_FALSE(nr.hit);
}

TEST_F(LogScanServerTest, TheLogEndsAfterItsLastScan) {
  server.start_at(1.0);
  EXPECT_FALSE(server.finished(1.5));  // log 0.5 s: the last scan's time
  EXPECT_TRUE(server.finished(1.51));
}

}  // namespace
}  // namespace rig::replay
