// VehicleYawGate: the IMU yaw's change between scans goes into the heading prediction unless
// it is faster than a turn plus what the sensor wanders by on its own; such a jump is counted
// once and left out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "target/apps/vehicle_yaw_gate.h"

using icam::apps::VehicleYawGate;
using icam::apps::VehicleYawGateParams;

namespace {

constexpr uint32_t kScanPeriodMs = 200;  // 5 Hz scans, one NavState each

int16_t mrad(double rad) { return static_cast<int16_t>(std::lround(rad * 1000.0)); }

}  // namespace

TEST(VehicleYawGate, FirstReadingGivesNoChange) {
  VehicleYawGate g;
  EXPECT_EQ(g.on_reading(mrad(1.0), 1000), 0.0f);
  EXPECT_EQ(g.jumps(), 0u);
}

TEST(VehicleYawGate, ATurnIsPassedOn) {
  VehicleYawGate g;
  g.on_reading(mrad(0.0), 1000);
  // 0.6 rad/s (exp1's turns reach 0.66): 0.12 rad in 200 ms.
  EXPECT_NEAR(g.on_reading(mrad(0.12), 1000 + kScanPeriodMs), 0.12f, 1e-4f);
  EXPECT_NEAR(g.on_reading(mrad(0.24), 1000 + 2 * kScanPeriodMs), 0.12f, 1e-4f);
  EXPECT_EQ(g.jumps(), 0u);
}

TEST(VehicleYawGate, ATurnAcrossPlusMinusPiIsNotAJump) {
  VehicleYawGate g;
  g.on_reading(3100, 1000);
  EXPECT_NEAR(g.on_reading(-3120, 1000 + kScanPeriodMs), 0.063f, 2e-3f);  // +63 mrad across the wrap
  EXPECT_EQ(g.jumps(), 0u);
}

// faults_room_pilot_take_over (seed 3), the turn at 50 s: the vehicle turns at 0.6 rad/s
// (0.12 rad in 200 ms) and the magnetometer's disturbance (rig/devices/ar100b: sd 0.12 rad,
// correlation 4 s) and the reading's age within the 20 Hz VehicleState period add 0.085 rad:
// the NavStates 200 ms apart carried a change of -0.205 rad. That is the sensor, not a jump.
TEST(VehicleYawGate, ATurnWithTheSensorsOwnWanderIsNotAJump) {
  VehicleYawGate g;
  g.on_reading(mrad(-1.950), 50210);
  EXPECT_NEAR(g.on_reading(mrad(-2.155), 50410), -0.205f, 1e-4f);
  EXPECT_EQ(g.jumps(), 0u);
}

// faults_room_yaw_jump: 30 deg at once. Counted once, not added; later changes are turns.
TEST(VehicleYawGate, A30DegreeJumpIsCountedAndLeftOut) {
  VehicleYawGate g;
  g.on_reading(mrad(0.5), 15000);
  EXPECT_EQ(g.on_reading(mrad(0.5 + 30.0 * M_PI / 180.0), 15000 + kScanPeriodMs), 0.0f);
  EXPECT_EQ(g.jumps(), 1u);
  EXPECT_NEAR(g.on_reading(mrad(0.5 + 30.0 * M_PI / 180.0 + 0.1), 15000 + 2 * kScanPeriodMs), 0.1f, 1e-4f);
  EXPECT_EQ(g.jumps(), 1u);
}

// A 30 deg jump against a 0.66 rad/s turn (the fastest exp1 turns) is still counted.
TEST(VehicleYawGate, A30DegreeJumpAgainstATurnIsStillCounted) {
  VehicleYawGate g;
  g.on_reading(mrad(0.0), 15000);
  const double turn_rad = -0.66 * kScanPeriodMs * 1e-3;
  const double change_rad = 30.0 * M_PI / 180.0 + turn_rad;
  EXPECT_EQ(g.on_reading(mrad(change_rad), 15000 + kScanPeriodMs), 0.0f);
  EXPECT_EQ(g.jumps(), 1u);
}

TEST(VehicleYawGate, ResetStartsAfresh) {
  VehicleYawGate g;
  g.on_reading(mrad(0.0), 1000);
  g.reset();  // NavState stale for a while: the yaw moved on meanwhile
  EXPECT_EQ(g.on_reading(mrad(1.5), 5000), 0.0f);
  EXPECT_EQ(g.jumps(), 0u);
  EXPECT_NEAR(g.on_reading(mrad(1.55), 5000 + kScanPeriodMs), 0.05f, 1e-4f);
}

// Two scans on one NavState (same stamp, same yaw): no change, no jump; a different yaw at
// the same stamp is only the wander allowance's worth of a turn.
TEST(VehicleYawGate, SameStampAllowsOnlyTheWander) {
  VehicleYawGate g;
  const VehicleYawGateParams p;
  g.on_reading(mrad(0.2), 1000);
  EXPECT_EQ(g.on_reading(mrad(0.2), 1000), 0.0f);
  EXPECT_EQ(g.jumps(), 0u);
  EXPECT_EQ(g.on_reading(mrad(0.2 + p.max_wander_rad + 0.05), 1000), 0.0f);
  EXPECT_EQ(g.jumps(), 1u);
}
