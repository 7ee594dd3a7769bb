// VehicleHealth: a frozen barometer, a sagging battery and the pilot's take-overs, each
// counted once per episode, against readings like the AR100B's (noise as in
// rig/devices/ar100b/sensor_models.h: 0.08 m on the altitude, 0.05 m/s on the climb rate,
// 0.02 V on the battery; 20 Hz states).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "target/apps/vehicle_health.h"

using icam::apps::VehicleHealth;
using icam::apps::VehicleHealthParams;

namespace {

constexpr uint32_t kStatePeriodMs = 50;  // 20 Hz VehicleState
constexpr uint32_t kControlPeriodMs = 200;
constexpr uint16_t kNominalMv = 11100;   // 3S LiPo, as the rig's vehicle

struct Vehicle {
  std::mt19937 rng{7};
  std::normal_distribution<double> unit{0.0, 1.0};
  uint32_t now_ms = 0;
  double altitude_m = 1.2;
  double battery_v = kNominalMv / 1000.0;

  // One live state: the sensors' noise, rounded to the wire's units.
  void live(VehicleHealth& h) {
    const auto alt = static_cast<int32_t>(std::lround((altitude_m + 0.08 * unit(rng)) * 1000.0));
    const auto climb = static_cast<int16_t>(std::lround(0.05 * unit(rng) * 1000.0));
    h.on_state(alt, climb, volts(), now_ms);
    now_ms += kStatePeriodMs;
  }
  // One state of a frozen barometer: the same altitude and a zero climb rate every time.
  void frozen(VehicleHealth& h, int32_t alt_mm) {
    h.on_state(alt_mm, 0, volts(), now_ms);
    now_ms += kStatePeriodMs;
  }
  uint16_t volts() { return static_cast<uint16_t>(std::lround((battery_v + 0.02 * unit(rng)) * 1000.0)); }
  // Live states for s seconds.
  void fly(VehicleHealth& h, double s) {
    for (int i = 0; i < static_cast<int>(s * 1000.0 / kStatePeriodMs); ++i) live(h);
  }
};

}  // namespace

TEST(VehicleHealth, ANoisyBarometerInLevelFlightIsNeverStuck) {
  VehicleHealth h;
  Vehicle v;
  v.fly(h, 600.0);  // ten minutes of 20 Hz readings
  EXPECT_FALSE(h.baro_stuck());
  EXPECT_EQ(h.counters().baro_stuck, 0u);
}

TEST(VehicleHealth, FrozenReadingsAreStuckAfterTheSetNumberAndCountedOnce) {
  VehicleHealthParams p;
  VehicleHealth h(p);
  Vehicle v;
  v.fly(h, 5.0);
  for (uint16_t i = 0; i + 1 < p.baro_stuck_samples; ++i) {
    v.frozen(h, 1234);
    EXPECT_FALSE(h.baro_stuck()) << i;
  }
  v.frozen(h, 1234);  // the baro_stuck_samples-th state with that reading
  EXPECT_TRUE(h.baro_stuck());
  for (int i = 0; i < 200; ++i) v.frozen(h, 1234);  // 10 s frozen: still one episode
  EXPECT_TRUE(h.baro_stuck());
  EXPECT_EQ(h.counters().baro_stuck, 1u);
  v.live(h);  // one reading that moves ends it
  EXPECT_FALSE(h.baro_stuck());
  v.fly(h, 2.0);
  for (int i = 0; i < 20; ++i) v.frozen(h, 980);
  EXPECT_TRUE(h.baro_stuck());
  EXPECT_EQ(h.counters().baro_stuck, 2u);
}

TEST(VehicleHealth, TheSameAltitudeWithAMovingClimbRateIsNotStuck) {
  VehicleHealth h;
  uint32_t now_ms = 0;
  for (int i = 0; i < 100; ++i, now_ms += kStatePeriodMs)
    h.on_state(1500, static_cast<int16_t>(i % 2 == 0 ? 12 : -7), kNominalMv, now_ms);
  EXPECT_FALSE(h.baro_stuck());
  EXPECT_EQ(h.counters().baro_stuck, 0u);
}

TEST(VehicleHealth, ANominalBatteryIsNeitherLowNorCritical) {
  VehicleHealth h;
  Vehicle v;
  v.fly(h, 300.0);
  EXPECT_FALSE(h.battery_low());
  EXPECT_FALSE(h.battery_critical());
  EXPECT_NEAR(h.battery_mv(), kNominalMv, 30);
}

TEST(VehicleHealth, ASagBelowLowIsReportedOnceAndClearsWithHysteresis) {
  VehicleHealthParams p;
  VehicleHealth h(p);
  Vehicle v;
  v.fly(h, 10.0);
  v.battery_v = 10.35;  // below low (10.5 V), above critical (10.2 V)
  v.fly(h, 0.5);
  EXPECT_FALSE(h.battery_low()) << "the 2 s filter does not follow a step in 0.5 s";
  v.fly(h, 20.0);
  EXPECT_TRUE(h.battery_low());
  EXPECT_FALSE(h.battery_critical());
  EXPECT_EQ(h.counters().battery_low, 1u);
  v.battery_v = 10.6;  // above low, inside the hysteresis: still low
  v.fly(h, 20.0);
  EXPECT_TRUE(h.battery_low());
  v.battery_v = 11.1;
  v.fly(h, 20.0);
  EXPECT_FALSE(h.battery_low());
  v.battery_v = 10.35;
  v.fly(h, 20.0);
  EXPECT_EQ(h.counters().battery_low, 2u);
  EXPECT_EQ(h.counters().battery_critical, 0u);
}

TEST(VehicleHealth, ALoadSpikeBelowCriticalIsNotCritical) {
  VehicleHealth h;
  Vehicle v;
  v.fly(h, 10.0);
  v.battery_v = 9.0;  // 0.5 s spike (a hard climb), filtered out
  v.fly(h, 0.5);
  v.battery_v = 11.1;
  v.fly(h, 10.0);
  EXPECT_FALSE(h.battery_critical());
  EXPECT_EQ(h.counters().battery_critical, 0u);
}

TEST(VehicleHealth, ASustainedSagBelowCriticalIsCriticalAfterTheHoldAndLatched) {
  VehicleHealthParams p;
  VehicleHealth h(p);
  Vehicle v;
  v.fly(h, 10.0);
  v.battery_v = 9.1;  // the rig's faults_room_battery_critical: 2 V low
  // Filter: 11.1 → below 10.2 V after 2 s × ln(2.0 / 1.1) = 1.2 s; then the 2 s hold.
  v.fly(h, 3.0);
  EXPECT_FALSE(h.battery_critical());
  v.fly(h, 0.6);
  EXPECT_TRUE(h.battery_critical());
  EXPECT_TRUE(h.battery_low());
  v.battery_v = 11.1;  // the voltage recovers: critical stays (latched), counted once
  v.fly(h, 30.0);
  EXPECT_TRUE(h.battery_critical());
  EXPECT_FALSE(h.battery_low());
  EXPECT_EQ(h.counters().battery_critical, 1u);
}

TEST(VehicleHealth, TakeOversCountedInFlightOnlyWithTheTimeInManual) {
  VehicleHealth h;
  for (int i = 0; i < 10; ++i) h.on_period(true, false, kControlPeriodMs);  // on the ground: no mission
  EXPECT_EQ(h.counters().pilot_take_overs, 0u);
  EXPECT_EQ(h.counters().pilot_manual_ms, 0u);
  for (int i = 0; i < 10; ++i) h.on_period(false, true, kControlPeriodMs);
  for (int i = 0; i < 5; ++i) h.on_period(true, true, kControlPeriodMs);  // 1 s in manual
  EXPECT_TRUE(h.manual());
  for (int i = 0; i < 10; ++i) h.on_period(false, true, kControlPeriodMs);
  EXPECT_FALSE(h.manual());
  for (int i = 0; i < 3; ++i) h.on_period(true, true, kControlPeriodMs);  // 0.6 s more
  EXPECT_EQ(h.counters().pilot_take_overs, 2u);
  EXPECT_EQ(h.counters().pilot_manual_ms, 1600u);
}
