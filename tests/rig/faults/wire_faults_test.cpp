// The fault plan: wire faults per direction, seeded and scheduled, counted; entries refused
// with their file and line; device faults reach the devices; cable pulls reach the rig.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "rig/faults/fault_plan.h"
#include "rig/faults/wire_faults.h"
#include "rig/scenario/scenario_error.h"

namespace rig::faults {
namespace {

using scenario::FaultEntry;

FaultEntry entry(double t_s, std::string target, std::string kind, std::map<std::string, scenario::FaultParam> params = {},
                 std::optional<double> duration_s = std::nullopt) {
  FaultEntry e;
  e.t_s = t_s;
  e.target = std::move(target);
  e.kind = std::move(kind);
  e.params = std::move(params);
  e.duration_s = duration_s;
  e.source = {"s.yaml", 17, "faults[0]"};
  return e;
}

std::vector<uint8_t> ramp(std::size_t n) {
  std::vector<uint8_t> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

TEST(WireFaults, NoRuleLeavesBytesAlone) {
  WireFaults w("laser", 1);
  auto b = ramp(100);
  w.to_board(b, 1.0);
  EXPECT_EQ(b, ramp(100));
}

TEST(WireFaults, DropCountAffectsExactlyThatManyBytesThenStops) {
  WireFaults w("vehicle", 1);
  uint64_t n = 0;
  WireFaultRule r;
  r.kind = WireFaultKind::kDropBytes;
  r.count = 12;
  r.until_s = 1e9;
  r.injected = &n;
  w.add(r);
  auto b = ramp(10);
  w.to_board(b, 0.0);
  EXPECT_TRUE(b.empty());
  b = ramp(10);
  w.to_board(b, 0.1);
  EXPECT_EQ(b.size(), 8u);
  EXPECT_EQ(b.front(), 2);
  b = ramp(10);
  w.to_board(b, 0.2);
  EXPECT_EQ(b, ramp(10));
  EXPECT_EQ(n, 12u);
}

TEST(WireFaults, ByteErrorRateIsNearItsValueAndCounted) {
  WireFaults w("laser", 7);
  uint64_t n = 0;
  WireFaultRule r;
  r.kind = WireFaultKind::kByteErrors;
  r.rate = 1e-2;
  r.until_s = 1e9;
  r.injected = &n;
  w.add(r);
  const std::size_t total = 200000;
  std::size_t changed_len = 0;
  for (std::size_t i = 0; i < total / 1000; ++i) {
    auto b = ramp(1000);
    w.from_board(b, static_cast<double>(i));
    changed_len += b.size();
  }
  EXPECT_NEAR(static_cast<double>(n), 2000.0, 200.0);  // 1e-2 of 200000, within 4.5 sigma
  // Drops and insertions cancel on average: the length stays near the input's.
  EXPECT_NEAR(static_cast<double>(changed_len), static_cast<double>(total), 150.0);
}

TEST(WireFaults, SameSeedSameBytesOtherSeedOther) {
  auto run = [](uint64_t seed) {
    WireFaults w("laser", seed);
    WireFaultRule r;
    r.kind = WireFaultKind::kByteErrors;
    r.rate = 0.05;
    r.until_s = 1e9;
    w.add(r);
    auto b = ramp(250);
    w.to_board(b, 0.0);
    return b;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(WireFaults, DirectionIsRespected) {
  WireFaults w("laser", 1);
  WireFaultRule r;
  r.kind = WireFaultKind::kStall;
  r.to_board = false;
  r.until_s = 1e9;
  w.add(r);
  auto a = ramp(10), b = ramp(10);
  w.to_board(a, 0.0);
  w.from_board(b, 0.0);
  EXPECT_EQ(a.size(), 10u);
  EXPECT_TRUE(b.empty());
}

TEST(WireFaults, StallOnlyInsideItsWindow) {
  WireFaults w("telemetry", 1);
  uint64_t n = 0;
  WireFaultRule r;
  r.kind = WireFaultKind::kStall;
  r.from_s = 1.0;
  r.until_s = 2.0;
  r.injected = &n;
  w.add(r);
  auto b = ramp(5);
  w.to_board(b, 0.99);
  EXPECT_EQ(b.size(), 5u);
  w.to_board(b, 1.0);
  EXPECT_TRUE(b.empty());
  b = ramp(5);
  w.to_board(b, 2.0);
  EXPECT_EQ(b.size(), 5u);
  EXPECT_EQ(n, 5u);
}

TEST(WireFaults, DelayHoldsBytesInOrderAndReleasesThemWithoutNewInput) {
  WireFaults w("vehicle", 1);
  WireFaultRule r;
  r.kind = WireFaultKind::kDelay;
  r.delay_s = 0.1;
  r.jitter_s = 0.02;
  r.until_s = 1e9;
  w.add(r);
  std::vector<uint8_t> got;
  for (int i = 0; i < 300; ++i) {
    std::vector<uint8_t> b;
    if (i < 100) b = {static_cast<uint8_t>(i)};
    w.to_board(b, i * 0.001);
    if (i * 0.001 < 0.1) {
      EXPECT_TRUE(b.empty()) << i;
    }
    got.insert(got.end(), b.begin(), b.end());
  }
  EXPECT_EQ(got, ramp(100));
}

TEST(WireFaults, BitFlipChangesOneBit) {
  WireFaults w("laser", 1);
  WireFaultRule r;
  r.kind = WireFaultKind::kBitFlip;
  r.count = 1;
  r.until_s = 1e9;
  w.add(r);
  std::vector<uint8_t> b = {0x00, 0x00};
  w.to_board(b, 0.0);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(__builtin_popcount(b[0]), 1);
  EXPECT_EQ(b[1], 0);
}

TEST(WireFaults, BitRateMismatchGarbles) {
  WireFaults w("laser", 1);
  WireFaultRule r;
  r.kind = WireFaultKind::kBitRateMismatch;
  r.line_bit_rate = 115200;
  r.receiver_bit_rate = 19200;
  r.until_s = 1e9;
  w.add(r);
  auto b = ramp(600);
  w.to_board(b, 0.0);
  EXPECT_NEAR(static_cast<double>(b.size()), 100.0, 2.0);  // a slower receiver sees fewer frames
}

TEST(FaultPlan, RefusesWithFileLineAndKey) {
  auto message = [](const FaultEntry& e) {
    try {
      validate_faults({e});
    } catch (const scenario::ScenarioError& err) {
      return std::string(err.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(entry(1, "laser", "explode")).find("s.yaml:17"), std::string::npos);
  EXPECT_NE(message(entry(1, "laser", "explode")).find("unknown fault kind 'explode'"), std::string::npos);
  EXPECT_NE(message(entry(1, "vehicle", "stream_stop", {{"after_scans", 3.0}})).find("applies to laser"), std::string::npos);
  EXPECT_NE(message(entry(1, "laser", "byte_errors", {{"rate", 2.0}})).find("params.rate"), std::string::npos);
  EXPECT_NE(message(entry(1, "laser", "byte_errors")).find("needs parameter 'rate'"), std::string::npos);
  EXPECT_NE(message(entry(1, "laser", "drop_bytes", {{"rate", 0.1}, {"count", 3.0}})).find("exactly one"), std::string::npos);
  EXPECT_NE(message(entry(1, "laser", "stall", {{"direction", std::string("up")}})).find("to_board, from_board or both"),
            std::string::npos);
  EXPECT_NE(message(entry(1, "laser", "stall", {{"speed", 1.0}})).find("unknown parameter"), std::string::npos);
  EXPECT_NE(message(entry(1, "moon", "stall")).find("unknown fault target 'moon'"), std::string::npos);
  EXPECT_EQ(message(entry(1, "laser", "error_code", {{"command", std::string("MD")}, {"status", std::string("0E")}})),
            "accepted");
}

TEST(FaultPlan, CablePullCallsBackAtStartAndEndAndCounts) {
  std::vector<std::pair<std::string, bool>> calls;
  std::vector<std::string> events;
  FaultTargets t;
  t.cable = [&](const std::string& w, bool c, double) { calls.push_back({w, c}); };
  t.event = [&](double, const std::string& n, const nlohmann::json&) { events.push_back(n); };
  FaultPlan plan({entry(10, "laser", "cable_pull", {}, 2.0)}, 1, {}, t);
  for (double s = 0; s < 15; s += 0.001) plan.step(s);
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0], (std::pair<std::string, bool>{"laser", false}));
  EXPECT_EQ(calls[1], (std::pair<std::string, bool>{"laser", true}));
  EXPECT_EQ(events, (std::vector<std::string>{"fault_start", "fault_end"}));
  EXPECT_EQ(plan.total_injected(), 1u);
  EXPECT_TRUE(plan.records()[0].ended);
}

TEST(FaultPlan, VehicleSensorFaults) {
  FaultTargets t;
  devices::ar100b::Ar100bDevice vehicle;
  t.vehicle = &vehicle;
  FaultPlan plan({entry(1, "vehicle", "baro_stuck", {}, 1.0), entry(1, "vehicle", "yaw_jump", {{"deg", 90.0}}),
                  entry(1, "vehicle", "battery_sag", {{"drop_v", 1.5}}, 5.0)},
                 1, {}, t);
  devices::ar100b::VehicleSensors s;
  EXPECT_FALSE(vehicle.barometer_stuck());
  plan.step(1.0);
  EXPECT_TRUE(vehicle.barometer_stuck());  // the twin freezes its reading (Ar100b test)
  s.altitude_m = 1.0;
  plan.adjust_vehicle_sensors(s, 1.0);
  EXPECT_DOUBLE_EQ(s.altitude_m, 1.0);  // the truth is left alone: the reading freezes
  EXPECT_NEAR(s.yaw_rad, M_PI / 2, 1e-9);
  EXPECT_NEAR(s.battery_v, 11.1 - 1.5, 1e-9);
  plan.step(1.5);
  EXPECT_TRUE(vehicle.barometer_stuck());
  plan.step(2.5);
  EXPECT_FALSE(vehicle.barometer_stuck());  // the barometer is back
}

}  // namespace
}  // namespace rig::faults
