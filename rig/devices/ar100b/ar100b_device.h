// The AR100B's end of the quad link (protocol/quadlink/README.md) as a serial device: it
// decodes the ICAM's stick commands, tells the simulation which sticks the vehicle's attitude
// control flies (the ICAM's, the pilot's, or neutral hover in failsafe), and sends the
// vehicle's state at 20 Hz, its status and heartbeat at 1 Hz, built from what the physics
// says (VehicleSensors) through the vehicle's own sensor models.
//
// Time is simulated seconds from the device's power-up (t = 0). The simulation calls, per
// step: set_sensors(truth), receive(bytes, t) for what the board sent, advance(t, out) for
// what the vehicle sends, then effective_sticks() for the physics.
#pragma once
#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <string_view>
#include <vector>

#include "protocol/framing/encoder.h"
#include "protocol/quadlink/messages.h"
#include "protocol/quadlink/receiver.h"
#include "rig/devices/ar100b/sensor_models.h"
#include "rig/devices/serial_device.h"

namespace rig::devices::ar100b {

using icam::quadlink::FailsafeReason;
using icam::quadlink::FlightMode;
using icam::quadlink::ModeRequest;
using icam::quadlink::TransmitterState;

// Stick deflections, each in [-1, 1] (same meaning as rig::physics::Sticks).
struct Sticks {
  double u_x = 0.0;
  double u_y = 0.0;
  double u_z = 0.0;
  double u_psi = 0.0;
  bool operator==(const Sticks&) const = default;
};

// What the physics knows about the vehicle, filled by the simulation before each advance().
// The device adds its sensors' errors; the flight mode and the transmitter state are the
// device's own (see flight_mode(), transmitter()).
struct VehicleSensors {
  double altitude_m = 0.0;         // true height above the take-off point
  double climb_rate_mps = 0.0;
  double yaw_rad = 0.0;            // counter-clockwise from world x
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double battery_v = 11.1;         // 3S LiPo
  double magnetic_disturbance_rad = 0.0;  // the world's field distortion at the vehicle, if modelled
};

struct Ar100bOptions {
  uint64_t seed = 1;
  uint32_t bit_rate = icam::quadlink::kBitRate;
  double state_period_s = icam::quadlink::kStatePeriodMs / 1000.0;
  double status_period_s = icam::quadlink::kStatusPeriodMs / 1000.0;
  double heartbeat_period_s = icam::quadlink::kHeartbeatPeriodMs / 1000.0;
  double command_timeout_s = icam::quadlink::kCommandTimeoutMs / 1000.0;
  double line_idle_s = 0.02;   // > the longest frame (106 B) at 57600 8N1: 18.4 ms
  // u_z at which the vehicle neither climbs nor sinks: the middle of the altitude's
  // asymmetric dead zone (the sim should copy it from its AR100B parameter table).
  double hover_u_z = 0.15;
  double low_battery_v = 9.9;  // 3.3 V per cell: failsafe below (0 disables)
  uint32_t clock_start_ms = 0; // the vehicle clock at power-up (lets tests reach the wrap)
  BarometerOptions barometer;
  YawOptions yaw;
  AttitudeOptions attitude;
};

// The last ICAM command the vehicle accepted.
struct IcamCommand {
  Sticks sticks;
  ModeRequest mode_request = ModeRequest::kKeep;
  uint32_t stamp_ms = 0;
  double received_s = 0.0;
};

struct Ar100bCounters {
  uint32_t commands_good = 0;
  uint32_t link_losses = 0;
  uint32_t overrides = 0;
  uint32_t low_battery_failsafes = 0;
  uint32_t icam_heartbeats = 0;
  uint32_t states_sent = 0;
  uint32_t garbled_bytes_in = 0;  // received while the board's bit rate differed
};

class Ar100bDevice final : public SerialDevice {
 public:
  explicit Ar100bDevice(const Ar100bOptions& options = {});

  std::string_view name() const override { return "ar100b"; }
  void receive(std::span<const uint8_t> bytes, double t_s) override;
  void advance(double t_s, std::vector<uint8_t>& out) override;
  void board_bit_rate_changed(uint32_t bit_rate) override { board_bit_rate_ = bit_rate; }
  uint32_t bit_rate() const override { return options_.bit_rate; }

  // The simulation's input: the physical truth now.
  void set_sensors(const VehicleSensors& truth) { truth_ = truth; }

  // What the vehicle's attitude control flies now (after the last receive/advance).
  Sticks effective_sticks() const;
  FlightMode flight_mode() const { return mode_; }
  TransmitterState transmitter() const { return transmitter_; }
  FailsafeReason last_failsafe() const { return last_failsafe_; }
  const std::optional<IcamCommand>& latest_command() const { return latest_; }
  // The last VehicleState sent (what the ICAM was told), if any.
  const std::optional<icam::quadlink::VehicleState>& last_state_sent() const { return last_state_; }

  // The pilot (scenario) takes over with scripted sticks; call again to move the sticks.
  void pilot_take_over(const Sticks& sticks);
  // The pilot lets go: the vehicle stays in manual until the ICAM requests ICAM mode again.
  void pilot_give_back();
  // The hand-held transmitter's signal disappears / comes back.
  void set_transmitter_signal(bool present);
  // Fault injection: the sensor reports invalid (flag cleared, value frozen).
  void set_barometer_failed(bool failed) { baro_failed_ = failed; }
  void set_yaw_failed(bool failed) { yaw_failed_ = failed; }
  // Fault injection: the barometer's reading freezes (the altitude it last reported, climb
  // rate 0) but stays flagged valid: the vehicle does not know (scenario kind baro_stuck).
  void set_barometer_stuck(bool stuck) { baro_stuck_ = stuck; }
  bool barometer_stuck() const { return baro_stuck_; }

  const Ar100bCounters& counters() const { return counters_; }
  const icam::framing::DecoderStats& link_stats() const { return receiver_.frame_stats(); }
  uint32_t bad_payloads() const { return receiver_.bad_payloads(); }

 private:
  struct Handler final : icam::quadlink::Handler {
    Ar100bDevice* self = nullptr;
    void on_stick_command(const icam::quadlink::StickCommand& m) override { self->on_command(m); }
    void on_heartbeat(const icam::quadlink::Heartbeat&, uint8_t source) override {
      if (source == icam::quadlink::kSourceIcam) ++self->counters_.icam_heartbeats;
    }
  };

  void on_command(const icam::quadlink::StickCommand& m);
  void update_mode(double t_s);
  void enter_failsafe(FailsafeReason reason);
  void emit_state(double t_s, std::vector<uint8_t>& out);
  void emit_status(double t_s, std::vector<uint8_t>& out);
  void emit_heartbeat(double t_s, std::vector<uint8_t>& out);
  uint32_t clock_ms(double t_s) const;
  template <typename M>
  void send(const M& m, std::vector<uint8_t>& out);

  Ar100bOptions options_;
  Handler handler_;
  icam::quadlink::Receiver receiver_;
  icam::framing::Encoder encoder_;
  Barometer baro_;
  YawSensor yaw_;
  std::mt19937_64 rng_;  // attitude/battery noise, garbling
  std::normal_distribution<double> unit_{0.0, 1.0};

  VehicleSensors truth_;
  FlightMode mode_ = FlightMode::kManual;
  TransmitterState transmitter_ = TransmitterState::kIdle;
  TransmitterState transmitter_before_loss_ = TransmitterState::kIdle;
  FailsafeReason last_failsafe_ = FailsafeReason::kNone;
  Sticks pilot_sticks_;
  std::optional<IcamCommand> latest_;
  std::optional<icam::quadlink::VehicleState> last_state_;
  bool baro_failed_ = false;
  bool baro_stuck_ = false;
  bool yaw_failed_ = false;
  int32_t frozen_altitude_mm_ = 0;
  int16_t frozen_yaw_mrad_ = 0;

  uint32_t board_bit_rate_;
  double now_s_ = 0.0;        // time of the bytes being processed
  double last_rx_s_ = 0.0;
  double last_sample_s_ = 0.0;
  double next_state_s_ = 0.0;
  double next_status_s_ = 0.0;
  double next_heartbeat_s_ = 0.0;
  Ar100bCounters counters_;
};

}  // namespace rig::devices::ar100b
