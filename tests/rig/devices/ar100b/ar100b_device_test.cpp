// The AR100B twin: rates, sensor models, modes, link loss, pilot override, bit-rate mismatch.
// The ICAM's side is played with the quad link codec; expected values come from the quad
// link README (rates, scaling, 500 ms link loss), not from the device.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "protocol/quadlink/messages.h"
#include "protocol/quadlink/receiver.h"
#include "rig/devices/ar100b/ar100b_device.h"
#include "rig/devices/ar100b/sensor_models.h"

using namespace rig::devices::ar100b;
namespace ql = icam::quadlink;

namespace {

struct IcamSide final : ql::Handler {
  std::vector<ql::VehicleState> states;
  std::vector<ql::VehicleStatus> statuses;
  std::vector<ql::Heartbeat> heartbeats;
  ql::Receiver rx{*this};
  icam::framing::Encoder enc = ql::make_encoder(ql::kSourceIcam);
  void on_vehicle_state(const ql::VehicleState& m) override { states.push_back(m); }
  void on_vehicle_status(const ql::VehicleStatus& m) override { statuses.push_back(m); }
  void on_heartbeat(const ql::Heartbeat& m, uint8_t) override { heartbeats.push_back(m); }
  void take(const std::vector<uint8_t>& bytes) { rx.push(icam::ByteView(bytes.data(), bytes.size())); }
  std::vector<uint8_t> command(double ux, double uy, double uz, double upsi, ql::ModeRequest req, uint32_t stamp = 0) {
    ql::StickCommand c;
    c.stamp_ms = stamp;
    c.u_x = ql::stick_to_wire(float(ux));
    c.u_y = ql::stick_to_wire(float(uy));
    c.u_z = ql::stick_to_wire(float(uz));
    c.u_psi = ql::stick_to_wire(float(upsi));
    c.mode_request = req;
    uint8_t buf[icam::framing::kMaxFrame];
    size_t n = enc.encode(c, buf, sizeof buf);
    return std::vector<uint8_t>(buf, buf + n);
  }
};

Ar100bOptions quiet_options() {
  Ar100bOptions o;
  o.barometer = {0.0, 0.0, 0.0, 0.0, 0.0};
  o.yaw = {0.0, 0.0, 0.0, 4.0, 0.0};
  o.attitude = {0.0, 0.0};
  return o;
}

// Runs the device from its current time to t_end in steps of dt_s, sending a command with
// `req` every cmd_period_s (0: none), and feeding its output to the ICAM side.
struct Bench {
  Ar100bDevice dev;
  IcamSide icam;
  double t = 0.0;
  explicit Bench(const Ar100bOptions& o) : dev(o) {}
  void run_to(double t_end, double cmd_period_s = 0.0, ql::ModeRequest req = ql::ModeRequest::kIcam,
              double dt_s = 0.01) {
    double next_cmd = t;
    const double t0 = t;
    const int n = std::max(1, int(std::lround((t_end - t0) / dt_s)));
    for (int k = 1; k <= n; ++k) {
      t = (k == n) ? t_end : t0 + k * (t_end - t0) / n;  // no accumulated rounding
      if (cmd_period_s > 0.0 && t >= next_cmd - 1e-9) {
        auto c = icam.command(0.25, -0.5, 0.3, 0.1, req);
        dev.receive(c, t);
        next_cmd += cmd_period_s;
      }
      std::vector<uint8_t> out;
      dev.advance(t, out);
      icam.take(out);
    }
  }
};

TEST(Ar100b, SendsStateAt20HzStatusAndHeartbeatAt1Hz) {
  Bench b(quiet_options());
  b.run_to(10.0);
  // States at 0, 0.05, ..., 10.0; heartbeats at 0..10; statuses at 0.5..9.5.
  EXPECT_EQ(b.icam.states.size(), 201u);
  EXPECT_EQ(b.icam.heartbeats.size(), 11u);
  EXPECT_EQ(b.icam.statuses.size(), 10u);
  ASSERT_GE(b.icam.states.size(), 3u);
  EXPECT_EQ(b.icam.states[1].stamp_ms - b.icam.states[0].stamp_ms, 50u);
  EXPECT_EQ(b.icam.states.back().stamp_ms, 10000u);
  EXPECT_EQ(b.icam.rx.frame_stats().errors(), 0u);
  EXPECT_EQ(b.icam.rx.frame_stats().sequence_gaps, 0u);
  EXPECT_EQ(b.icam.rx.bad_payloads(), 0u);
}

TEST(Ar100b, LineLoadFitsTheBitRate) {
  Ar100bDevice dev(quiet_options());
  std::vector<uint8_t> out;
  dev.advance(10.0, out);
  const double bytes_per_s = out.size() / 10.0;
  EXPECT_LT(bytes_per_s, 0.2 * ql::kBitRate / 10.0);  // README: about 12 % of the line
  EXPECT_GT(bytes_per_s, 600.0);
}

TEST(Ar100b, StateCarriesTheTruthWithoutNoise) {
  Bench b(quiet_options());
  VehicleSensors s;
  s.altitude_m = 1.2345;
  s.climb_rate_mps = -0.25;
  s.yaw_rad = 3.0 * std::numbers::pi / 2.0;  // wraps to -pi/2
  s.roll_rad = 0.05;
  s.pitch_rad = -0.1;
  s.battery_v = 11.4;
  b.dev.set_sensors(s);
  b.run_to(0.05);
  ASSERT_FALSE(b.icam.states.empty());
  const auto& st = b.icam.states.back();
  EXPECT_EQ(st.altitude_mm, 1235);  // rounded to the mm (1234.5 -> 1235)
  EXPECT_EQ(st.climb_rate_mm_s, -250);
  EXPECT_EQ(st.yaw_mrad, -1571);
  EXPECT_EQ(st.roll_mrad, 50);
  EXPECT_EQ(st.pitch_mrad, -100);
  EXPECT_EQ(st.battery_mv, 11400);
  EXPECT_EQ(st.flight_mode, ql::FlightMode::kManual);
  EXPECT_EQ(st.transmitter, ql::TransmitterState::kIdle);
  EXPECT_EQ(st.flags, ql::kFlagAltitudeValid | ql::kFlagYawValid);  // no commands yet
}

TEST(Ar100b, OutOfRangeTruthIsClampedToTheWireRange) {
  Bench b(quiet_options());
  VehicleSensors s;
  s.altitude_m = 500.0;
  s.climb_rate_mps = -40.0;
  s.roll_rad = 2.0;
  b.dev.set_sensors(s);
  b.run_to(0.05);
  const auto& st = b.icam.states.back();
  EXPECT_EQ(st.altitude_mm, 200000);
  EXPECT_EQ(st.climb_rate_mm_s, -10000);
  EXPECT_EQ(st.roll_mrad, 1571);
  EXPECT_EQ(b.icam.rx.bad_payloads(), 0u);
}

TEST(Ar100b, BarometerDriftsAtItsRate) {
  Ar100bOptions o = quiet_options();
  o.barometer.drift_rate_mps = 0.01;
  Bench b(o);
  VehicleSensors s;
  s.altitude_m = 2.0;
  b.dev.set_sensors(s);
  b.run_to(10.0);
  EXPECT_EQ(b.icam.states.front().altitude_mm, 2000);
  EXPECT_NEAR(b.icam.states.back().altitude_mm, 2100, 1);  // 10 s * 1 cm/s
}

TEST(Ar100b, BarometerNoiseHasItsStandardDeviation) {
  BarometerOptions o{0.08, 0.0, 0.0, 0.0, 0.0};
  Barometer baro(o, 7);
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double e = baro.sample_altitude_m(0.0, 0.05);
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.08, 0.004);
}

TEST(Ar100b, YawDisturbanceIsCorrelatedWithItsStationarySpread) {
  YawOptions o{0.0, 0.0, 0.12, 4.0, 0.0};
  YawSensor yaw(o, 11);
  double sum2 = 0.0, lag_sum = 0.0, prev = 0.0;
  const int n = 200000;  // 10000 s at 20 Hz
  for (int i = 0; i < n; ++i) {
    const double e = yaw.sample_yaw_rad(0.0, 0.05, 0.0);
    sum2 += e * e;
    lag_sum += e * prev;
    prev = e;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.12, 0.015);
  // One-sample autocorrelation of a Gauss-Markov process: exp(-dt/tau) = 0.9876.
  EXPECT_NEAR(lag_sum / sum2, std::exp(-0.05 / 4.0), 0.005);
}

TEST(Ar100b, ExternalMagneticDisturbanceShiftsTheReportedYaw) {
  Bench b(quiet_options());
  VehicleSensors s;
  s.yaw_rad = 0.5;
  s.magnetic_disturbance_rad = 0.3;
  b.dev.set_sensors(s);
  b.run_to(0.05);
  EXPECT_EQ(b.icam.states.back().yaw_mrad, 800);
}

TEST(Ar100b, SameSeedSameBytesOtherSeedOtherBytes) {
  auto run = [](uint64_t seed) {
    Ar100bOptions o;
    o.seed = seed;
    Ar100bDevice dev(o);
    VehicleSensors s;
    s.altitude_m = 1.5;
    s.yaw_rad = 0.2;
    dev.set_sensors(s);
    std::vector<uint8_t> out;
    for (int i = 1; i <= 300; ++i) dev.advance(i * 0.01, out);
    return out;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(Ar100b, SameBytesWhateverTheAdvanceStep) {
  // ArduPilot SITL's rule: the same flight at any speed-up. The device's output depends on
  // simulated time only, not on how often the simulation calls advance().
  auto run = [](double step_s) {
    Ar100bDevice dev;  // default (noisy) options
    VehicleSensors s;
    s.altitude_m = 1.5;
    s.yaw_rad = 0.2;
    dev.set_sensors(s);
    std::vector<uint8_t> out;
    const int n = int(std::lround(5.0 / step_s));
    for (int i = 1; i <= n; ++i) dev.advance(i * 5.0 / n, out);
    return out;
  };
  const auto fine = run(0.001);
  EXPECT_EQ(run(0.01), fine);
  EXPECT_EQ(run(0.25), fine);
  EXPECT_EQ(run(5.0), fine);
}

TEST(Ar100b, IcamRequestTakesControlAndSticksAreFlown) {
  Bench b(quiet_options());
  b.run_to(1.0, 0.2, ql::ModeRequest::kIcam);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kIcam);
  const Sticks s = b.dev.effective_sticks();
  EXPECT_NEAR(s.u_x, 0.25, 1e-4);
  EXPECT_NEAR(s.u_y, -0.5, 1e-4);
  EXPECT_NEAR(s.u_z, 0.3, 1e-4);
  EXPECT_NEAR(s.u_psi, 0.1, 1e-4);
  ASSERT_TRUE(b.dev.latest_command().has_value());
  EXPECT_EQ(b.icam.states.back().flight_mode, ql::FlightMode::kIcam);
  EXPECT_TRUE(b.icam.states.back().flags & ql::kFlagCommandsFresh);
  EXPECT_EQ(b.dev.counters().commands_good, 6u);  // at 0.01, 0.2, 0.4, 0.6, 0.8, 1.0 s
}

TEST(Ar100b, CommandsWithoutRequestDoNotTakeControl) {
  Bench b(quiet_options());
  b.run_to(1.0, 0.2, ql::ModeRequest::kKeep);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kManual);
  EXPECT_EQ(b.dev.effective_sticks(), (Sticks{0.0, 0.0, Ar100bOptions{}.hover_u_z, 0.0}));
}

TEST(Ar100b, LinkLossAfter500msGivesFailsafeHover) {
  Ar100bOptions o = quiet_options();
  Bench b(o);
  b.dev.receive(b.icam.command(0.5, 0.5, 0.5, 0.5, ql::ModeRequest::kIcam), 1.0);
  b.t = 1.0;
  b.run_to(1.5);  // exactly 500 ms: still ICAM
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kIcam);
  b.run_to(1.52);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kFailsafe);
  EXPECT_EQ(b.dev.effective_sticks(), (Sticks{0.0, 0.0, o.hover_u_z, 0.0}));
  EXPECT_EQ(b.dev.last_failsafe(), ql::FailsafeReason::kLinkLoss);
  b.run_to(3.0);
  // The state at 1.50 s still says ICAM; from 1.55 s on, failsafe without fresh commands.
  for (const auto& st : b.icam.states) {
    if (st.stamp_ms <= 1500) continue;
    EXPECT_EQ(st.flight_mode, ql::FlightMode::kFailsafe) << st.stamp_ms;
    EXPECT_FALSE(st.flags & ql::kFlagCommandsFresh);
  }
  ASSERT_FALSE(b.icam.statuses.empty());
  EXPECT_EQ(b.icam.statuses.back().link_losses, 1u);
  EXPECT_EQ(b.icam.statuses.back().last_failsafe, ql::FailsafeReason::kLinkLoss);
}

TEST(Ar100b, FailsafeIsLeftOnlyByAFreshIcamOrReleaseRequest) {
  Bench b(quiet_options());
  b.run_to(1.0, 0.2, ql::ModeRequest::kIcam);
  b.run_to(2.0);  // silence: failsafe
  ASSERT_EQ(b.dev.flight_mode(), ql::FlightMode::kFailsafe);
  b.run_to(3.0, 0.2, ql::ModeRequest::kKeep);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kFailsafe);
  b.run_to(3.2, 0.2, ql::ModeRequest::kIcam);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kIcam);
  b.run_to(3.4, 0.2, ql::ModeRequest::kRelease);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kManual);
  EXPECT_EQ(b.dev.counters().link_losses, 1u);
}

TEST(Ar100b, CorruptedCommandsDoNotKeepTheLinkAlive) {
  Bench b(quiet_options());
  b.dev.receive(b.icam.command(0.1, 0, 0, 0, ql::ModeRequest::kIcam), 0.0);
  for (int i = 1; i <= 12; ++i) {  // every 100 ms a command with a bit error
    b.run_to(0.1 * i);
    auto c = b.icam.command(0.1, 0, 0, 0, ql::ModeRequest::kIcam);
    c[10] ^= 0x04;
    b.dev.receive(c, b.t);
    if (i == 5) {
      EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kIcam);  // 0.5 s: not yet
    }
  }
  b.run_to(1.6);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kFailsafe);
  EXPECT_EQ(b.dev.counters().commands_good, 1u);
  EXPECT_EQ(b.dev.link_stats().crc_errors, 12u);
  ASSERT_FALSE(b.icam.statuses.empty());
  EXPECT_EQ(b.icam.statuses.back().crc_errors, 12u);
  EXPECT_EQ(b.icam.statuses.back().commands_good, 1u);
}

TEST(Ar100b, PilotOverrideWinsAndGivesBackToManual) {
  Bench b(quiet_options());
  b.run_to(1.0, 0.2, ql::ModeRequest::kIcam);
  const Sticks pilot{-0.3, 0.2, 0.4, -0.1};
  b.dev.pilot_take_over(pilot);
  b.run_to(2.0, 0.2, ql::ModeRequest::kIcam);  // the ICAM keeps asking
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kManual);
  EXPECT_EQ(b.dev.transmitter(), ql::TransmitterState::kOverride);
  EXPECT_EQ(b.dev.effective_sticks(), pilot);
  EXPECT_EQ(b.icam.states.back().transmitter, ql::TransmitterState::kOverride);
  EXPECT_EQ(b.icam.states.back().flight_mode, ql::FlightMode::kManual);
  b.dev.pilot_give_back();
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kManual);
  EXPECT_EQ(b.dev.effective_sticks(), (Sticks{0.0, 0.0, Ar100bOptions{}.hover_u_z, 0.0}));
  b.run_to(2.3, 0.2, ql::ModeRequest::kIcam);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kIcam);
  EXPECT_EQ(b.dev.counters().overrides, 1u);
  b.run_to(3.6);
  EXPECT_EQ(b.icam.statuses.back().overrides, 1u);
}

TEST(Ar100b, OverrideDuringFailsafeFliesThePilotsSticks) {
  Bench b(quiet_options());
  b.run_to(0.4, 0.2, ql::ModeRequest::kIcam);
  b.run_to(1.5);
  ASSERT_EQ(b.dev.flight_mode(), ql::FlightMode::kFailsafe);
  b.dev.pilot_take_over({0.0, 0.0, -0.2, 0.0});
  EXPECT_EQ(b.dev.effective_sticks().u_z, -0.2);
}

TEST(Ar100b, TransmitterSignalLossIsReported) {
  Bench b(quiet_options());
  b.dev.set_transmitter_signal(false);
  b.run_to(0.1);
  EXPECT_EQ(b.icam.states.back().transmitter, ql::TransmitterState::kNoSignal);
  b.dev.set_transmitter_signal(true);
  b.run_to(0.2);
  EXPECT_EQ(b.icam.states.back().transmitter, ql::TransmitterState::kIdle);
}

TEST(Ar100b, LowBatteryFailsafeCannotBeOverriddenByTheIcam) {
  Bench b(quiet_options());
  b.run_to(0.5, 0.1, ql::ModeRequest::kIcam);
  VehicleSensors s;
  s.battery_v = 9.5;
  b.dev.set_sensors(s);
  b.run_to(1.5, 0.1, ql::ModeRequest::kIcam);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kFailsafe);
  EXPECT_EQ(b.dev.last_failsafe(), ql::FailsafeReason::kLowBattery);
  EXPECT_EQ(b.dev.counters().link_losses, 0u);
}

TEST(Ar100b, FailedSensorsClearTheirFlagsAndFreeze) {
  Bench b(quiet_options());
  VehicleSensors s;
  s.altitude_m = 1.0;
  s.yaw_rad = 0.1;
  b.dev.set_sensors(s);
  b.run_to(0.1);
  b.dev.set_barometer_failed(true);
  b.dev.set_yaw_failed(true);
  s.altitude_m = 3.0;
  s.yaw_rad = 1.0;
  b.dev.set_sensors(s);
  b.run_to(0.5);
  const auto& st = b.icam.states.back();
  EXPECT_EQ(st.flags & (ql::kFlagAltitudeValid | ql::kFlagYawValid), 0);
  EXPECT_EQ(st.altitude_mm, 1000);
  EXPECT_EQ(st.yaw_mrad, 100);
}

TEST(Ar100b, AStuckBarometerFreezesItsReadingButStaysValid) {
  Bench b(Ar100bOptions{});  // the default sensor models: a noisy barometer
  VehicleSensors s;
  s.altitude_m = 1.0;
  b.dev.set_sensors(s);
  b.run_to(1.0);
  const std::size_t live = b.icam.states.size();
  ASSERT_GT(live, 10u);
  EXPECT_NE(b.icam.states[live - 1].altitude_mm, b.icam.states[live - 2].altitude_mm);
  b.dev.set_barometer_stuck(true);
  s.altitude_m = 2.0;  // the vehicle climbs; the reading does not follow
  b.dev.set_sensors(s);
  b.run_to(2.0);
  ASSERT_GT(b.icam.states.size(), live + 10);
  for (std::size_t i = live; i < b.icam.states.size(); ++i) {
    EXPECT_EQ(b.icam.states[i].altitude_mm, b.icam.states[live - 1].altitude_mm) << i;
    EXPECT_EQ(b.icam.states[i].climb_rate_mm_s, 0) << i;
    EXPECT_NE(b.icam.states[i].flags & ql::kFlagAltitudeValid, 0) << i;
  }
  b.dev.set_barometer_stuck(false);
  b.run_to(3.0);
  EXPECT_NEAR(b.icam.states.back().altitude_mm, 2000, 400);  // follows again (0.08 m noise)
}

TEST(Ar100b, WrongBoardBitRateGarblesBothWays) {
  Bench b(quiet_options());
  b.dev.board_bit_rate_changed(115200);
  b.run_to(2.0, 0.2, ql::ModeRequest::kIcam);
  EXPECT_EQ(b.dev.counters().commands_good, 0u);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kManual);
  EXPECT_GT(b.dev.counters().garbled_bytes_in, 0u);
  EXPECT_LT(b.icam.states.size(), 3u);  // what the ICAM decodes is (almost) nothing
  EXPECT_GT(b.icam.rx.frame_stats().bytes_dropped, 500u);
  b.dev.board_bit_rate_changed(ql::kBitRate);
  b.run_to(3.0, 0.2, ql::ModeRequest::kIcam);
  EXPECT_EQ(b.dev.flight_mode(), ql::FlightMode::kIcam);
}

TEST(Ar100b, TruncatedCommandIsCountedWhenTheLineGoesIdle) {
  Bench b(quiet_options());
  auto c = b.icam.command(0.1, 0, 0, 0, ql::ModeRequest::kIcam);
  c.resize(10);
  b.dev.receive(c, 0.1);
  b.t = 0.1;
  b.run_to(0.2);
  EXPECT_EQ(b.dev.link_stats().truncated, 1u);
  EXPECT_EQ(b.dev.counters().commands_good, 0u);
}

}  // namespace
