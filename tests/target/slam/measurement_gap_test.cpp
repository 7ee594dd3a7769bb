// An axis measured again after a stretch without any measurement (the office mission's way
// back along its corridor: the position along it is measured only where a room's wall shows
// through a doorway): the first measurement corrects the prediction's error gathered over
// the whole stretch, and the velocity must learn the mean motion over that stretch, not
// take the correction as one step's motion (ortho_slam.cpp, observed_velocity).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "target/slam/ortho_slam.h"
#include "tests/target/slam/sim_world.h"

namespace icam::slam {
namespace {

using test::make_scan;
using test::ScanSpec;
using test::SimScan;
using test::World;

constexpr uint32_t kScanPeriodMs = 200;
constexpr double kScanPeriodS = 0.2;

// A 4 m corridor along x; with `across` the wall across it at x = 6 is in view (it measures
// x), without it only the side walls are (x goes unmeasured: the wall across is hidden).
World corridor(bool across) {
  World w;
  w.add(-10.0, -2.0, 30.0, -2.0);
  w.add(-10.0, 2.0, 30.0, 2.0);
  if (across) w.add(6.0, -2.0, 6.0, 2.0);
  return w;
}

struct Flight {
  StandaloneOrthoSlam<> slam;
  std::mt19937 rng{17};
  double x_m = 0.0;
  uint32_t k = 0;
  StepResult last;

  // One scan after moving at speed_mps for a scan period; the map is updated at 1 Hz.
  void scan(bool across, double speed_mps) {
    x_m += speed_mps * kScanPeriodS;
    ++k;
    SimScan s;
    make_scan(corridor(across), x_m, 0.0, 0.0, ScanSpec::utm30lx(), rng, k * kScanPeriodMs, s);
    last = slam.step(s.scan, 0.0f, k * kScanPeriodMs, k % 5 == 0);
  }
};

TEST(SlamMeasurementGap, VelocityAfterAGapIsTheMeanMotionOverTheGap) {
  Flight f;
  f.slam.reset(Pose2{0.0f, 0.0f, 0.0f});
  SimScan first;
  make_scan(corridor(true), 0.0, 0.0, 0.0, ScanSpec::utm30lx(), f.rng, 0, first);
  f.slam.step(first.scan, 0.0f, 0, true);
  // 3 s at 0.3 m/s with the wall across in view: x measured, the velocity learnt.
  for (int i = 0; i < 15; ++i) f.scan(true, 0.3);
  ASSERT_TRUE(f.last.x_constrained);
  ASSERT_NEAR(f.slam.velocity_x_mps(), 0.3, 0.05);
  // 5 s with it hidden while the vehicle slows to 0.2 m/s: x is predicted at 0.3 m/s and
  // runs about 0.5 m ahead.
  for (int i = 0; i < 25; ++i) {
    f.scan(false, 0.2);
    ASSERT_FALSE(f.last.x_constrained) << "scan " << i;
  }
  const double ahead_m = f.slam.pose().x_m - f.x_m;
  ASSERT_GT(ahead_m, 0.35);
  // In view again: the pose is pulled back onto the wall, and the velocity learns the mean
  // over the 5 s (0.2 m/s), not the 0.5 m correction as the motion of 0.2 s (-2.3 m/s,
  // which the constant-velocity prediction would fly on).
  f.scan(true, 0.2);
  ASSERT_TRUE(f.last.x_constrained);
  EXPECT_NEAR(f.slam.pose().x_m, f.x_m, 0.05);
  EXPECT_GT(f.slam.velocity_x_mps(), 0.15);
  EXPECT_LT(f.slam.velocity_x_mps(), 0.32);
  // Hidden again for 2 s: the prediction stays with the vehicle.
  for (int i = 0; i < 10; ++i) f.scan(false, 0.2);
  EXPECT_FALSE(f.last.x_constrained);
  EXPECT_LT(std::fabs(f.slam.pose().x_m - f.x_m), 0.15) << "x error after the second gap";
}

TEST(SlamMeasurementGap, AStepMeasuredRightAfterAnotherLearnsThatStepsMotion) {
  // No gap: the velocity follows the step's own move, as before (a speed change is learnt
  // within a few steps).
  Flight f;
  f.slam.reset(Pose2{0.0f, 0.0f, 0.0f});
  SimScan first;
  make_scan(corridor(true), 0.0, 0.0, 0.0, ScanSpec::utm30lx(), f.rng, 0, first);
  f.slam.step(first.scan, 0.0f, 0, true);
  for (int i = 0; i < 10; ++i) f.scan(true, 0.3);
  for (int i = 0; i < 8; ++i) f.scan(true, 0.1);
  ASSERT_TRUE(f.last.x_constrained);
  EXPECT_NEAR(f.slam.velocity_x_mps(), 0.1, 0.05);
}

}  // namespace
}  // namespace icam::slam
