#include "rig/devices/ar100b/ar100b_device.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rig::devices::ar100b {

namespace ql = icam::quadlink;

namespace {

template <typename T>
T clamp_round(double v, double lo, double hi) {
  if (!std::isfinite(v)) return T(0);
  return static_cast<T>(std::lround(std::clamp(v, lo, hi)));
}

uint16_t sat16(uint32_t v) { return static_cast<uint16_t>(std::min<uint32_t>(v, 0xFFFF)); }

// Seeds for the independent noise streams, derived from the one seed.
uint64_t sub_seed(uint64_t seed, uint64_t k) { return seed * 0x9E3779B97F4A7C15ull + k; }

}  // namespace

Ar100bDevice::Ar100bDevice(const Ar100bOptions& options)
    : options_(options),
      receiver_(handler_),
      encoder_(ql::make_encoder(ql::kSourceVehicle)),
      baro_(options.barometer, sub_seed(options.seed, 1)),
      yaw_(options.yaw, sub_seed(options.seed, 2)),
      rng_(sub_seed(options.seed, 3)),
      board_bit_rate_(options.bit_rate) {
  handler_.self = this;
  // Status half a period after the heartbeat so the two 1 Hz frames do not queue together.
  next_status_s_ = options_.status_period_s / 2.0;
}

uint32_t Ar100bDevice::clock_ms(double t_s) const {
  const auto ms = static_cast<uint64_t>(std::floor(t_s * 1000.0));
  return static_cast<uint32_t>(options_.clock_start_ms + ms);  // wraps like the real timer
}

void Ar100bDevice::receive(std::span<const uint8_t> bytes, double t_s) {
  // A frame still incomplete after the line has been quiet this long never completes.
  if (t_s - last_rx_s_ > options_.line_idle_s) receiver_.line_idle();
  update_mode(t_s);
  now_s_ = t_s;
  if (!bytes.empty()) last_rx_s_ = t_s;
  if (board_bit_rate_ != options_.bit_rate) {
    // A UART sampling at the wrong rate sees framing errors: bytes lost or turned to noise.
    for (size_t i = 0; i < bytes.size(); ++i) {
      ++counters_.garbled_bytes_in;
      if (rng_() % 3 == 0) continue;
      receiver_.push(static_cast<uint8_t>(rng_()));
    }
    return;
  }
  receiver_.push(icam::ByteView(bytes.data(), bytes.size()));
}

void Ar100bDevice::on_command(const ql::StickCommand& m) {
  ++counters_.commands_good;
  IcamCommand c;
  c.sticks = {ql::stick_from_wire(m.u_x), ql::stick_from_wire(m.u_y), ql::stick_from_wire(m.u_z),
              ql::stick_from_wire(m.u_psi)};
  c.mode_request = m.mode_request;
  c.stamp_ms = m.stamp_ms;
  c.received_s = now_s_;
  latest_ = c;
  if (transmitter_ == TransmitterState::kOverride) return;  // the pilot flies: requests ignored
  const bool low_battery = options_.low_battery_v > 0.0 && truth_.battery_v < options_.low_battery_v;
  switch (m.mode_request) {
    case ModeRequest::kIcam:
      if (!(mode_ == FlightMode::kFailsafe && low_battery)) mode_ = FlightMode::kIcam;
      break;
    case ModeRequest::kRelease: mode_ = FlightMode::kManual; break;
    case ModeRequest::kKeep: break;
  }
}

void Ar100bDevice::enter_failsafe(FailsafeReason reason) {
  mode_ = FlightMode::kFailsafe;
  last_failsafe_ = reason;
  if (reason == FailsafeReason::kLinkLoss) ++counters_.link_losses;
  if (reason == FailsafeReason::kLowBattery) ++counters_.low_battery_failsafes;
}

void Ar100bDevice::update_mode(double t_s) {
  if (mode_ != FlightMode::kIcam) return;
  if (options_.low_battery_v > 0.0 && truth_.battery_v < options_.low_battery_v) {
    enter_failsafe(FailsafeReason::kLowBattery);
    return;
  }
  if (!latest_ || t_s - latest_->received_s > options_.command_timeout_s) enter_failsafe(FailsafeReason::kLinkLoss);
}

Sticks Ar100bDevice::effective_sticks() const {
  if (transmitter_ == TransmitterState::kOverride) return pilot_sticks_;
  if (mode_ == FlightMode::kIcam && latest_) return latest_->sticks;
  // Failsafe, or manual with the pilot holding the sticks at hover: hold position.
  return Sticks{0.0, 0.0, options_.hover_u_z, 0.0};
}

void Ar100bDevice::pilot_take_over(const Sticks& sticks) {
  if (transmitter_ != TransmitterState::kOverride) ++counters_.overrides;
  transmitter_ = TransmitterState::kOverride;
  pilot_sticks_ = sticks;
  mode_ = FlightMode::kManual;
}

void Ar100bDevice::pilot_give_back() {
  if (transmitter_ == TransmitterState::kOverride) transmitter_ = TransmitterState::kIdle;
}

void Ar100bDevice::set_transmitter_signal(bool present) {
  if (!present && transmitter_ != TransmitterState::kNoSignal) {
    transmitter_before_loss_ = transmitter_;
    transmitter_ = TransmitterState::kNoSignal;
    // A pilot who was flying loses the vehicle: it holds position in manual (neutral hover).
  } else if (present && transmitter_ == TransmitterState::kNoSignal) {
    transmitter_ = transmitter_before_loss_ == TransmitterState::kOverride ? TransmitterState::kOverride
                                                                           : TransmitterState::kIdle;
  }
}

template <typename M>
void Ar100bDevice::send(const M& m, std::vector<uint8_t>& out) {
  uint8_t buf[icam::framing::kMaxFrame];
  const size_t n = encoder_.encode(m, buf, sizeof buf);
  if (board_bit_rate_ != options_.bit_rate) {
    for (size_t i = 0; i < n; ++i) {
      if (rng_() % 3 != 0) out.push_back(static_cast<uint8_t>(rng_()));
    }
    return;
  }
  out.insert(out.end(), buf, buf + n);
}

void Ar100bDevice::emit_state(double t_s, std::vector<uint8_t>& out) {
  const double dt = std::max(0.0, t_s - last_sample_s_);
  last_sample_s_ = t_s;
  const double alt_m = baro_.sample_altitude_m(truth_.altitude_m, dt);
  const double climb = baro_.sample_climb_mps(truth_.climb_rate_mps);
  const double yaw = yaw_.sample_yaw_rad(truth_.yaw_rad, dt, truth_.magnetic_disturbance_rad);
  const double att_sd = options_.attitude.roll_pitch_noise_sd_rad;
  const double roll = truth_.roll_rad + att_sd * unit_(rng_);
  const double pitch = truth_.pitch_rad + att_sd * unit_(rng_);
  const double batt = truth_.battery_v + options_.attitude.battery_noise_sd_v * unit_(rng_);

  ql::VehicleState s;
  s.stamp_ms = clock_ms(t_s);
  const bool baro_frozen = baro_failed_ || baro_stuck_;
  if (!baro_frozen) frozen_altitude_mm_ = clamp_round<int32_t>(alt_m * 1000.0, -10000, 200000);
  if (!yaw_failed_) frozen_yaw_mrad_ = clamp_round<int16_t>(yaw * 1000.0, -3142, 3142);
  s.altitude_mm = frozen_altitude_mm_;
  s.climb_rate_mm_s = baro_frozen ? int16_t(0) : clamp_round<int16_t>(climb * 1000.0, -10000, 10000);
  s.yaw_mrad = frozen_yaw_mrad_;
  s.roll_mrad = clamp_round<int16_t>(roll * 1000.0, -1571, 1571);
  s.pitch_mrad = clamp_round<int16_t>(pitch * 1000.0, -1571, 1571);
  s.battery_mv = clamp_round<uint16_t>(batt * 1000.0, 0, 20000);
  s.flight_mode = mode_;
  s.transmitter = transmitter_;
  s.flags = 0;
  if (latest_ && t_s - latest_->received_s <= options_.command_timeout_s) s.flags |= ql::kFlagCommandsFresh;
  if (!baro_failed_) s.flags |= ql::kFlagAltitudeValid;
  if (!yaw_failed_) s.flags |= ql::kFlagYawValid;
  send(s, out);
  last_state_ = s;
  ++counters_.states_sent;
}

void Ar100bDevice::emit_status(double t_s, std::vector<uint8_t>& out) {
  const auto& st = receiver_.frame_stats();
  ql::VehicleStatus m;
  m.stamp_ms = clock_ms(t_s);
  m.commands_good = counters_.commands_good;
  m.crc_errors = sat16(st.crc_errors);
  m.length_errors = sat16(st.length_errors);
  m.other_frame_errors = sat16(st.unknown_messages + st.wrong_link + st.bad_version + st.truncated);
  m.bad_payloads = sat16(receiver_.bad_payloads());
  m.bytes_dropped = st.bytes_dropped;
  m.sequence_gaps = sat16(st.sequence_gaps);
  m.link_losses = sat16(counters_.link_losses);
  m.last_failsafe = last_failsafe_;
  m.overrides = sat16(counters_.overrides);
  send(m, out);
}

void Ar100bDevice::emit_heartbeat(double t_s, std::vector<uint8_t>& out) {
  send(ql::Heartbeat{clock_ms(t_s)}, out);
}

void Ar100bDevice::advance(double t_s, std::vector<uint8_t>& out) {
  // A frame still incomplete after the line has been quiet this long never completes.
  if (t_s - last_rx_s_ > options_.line_idle_s) receiver_.line_idle();
  // Emit every frame due up to t_s, in time order (state, status, heartbeat on ties).
  for (;;) {
    const double next = std::min({next_state_s_, next_status_s_, next_heartbeat_s_});
    if (next > t_s) break;
    update_mode(next);
    if (next_state_s_ == next) {
      emit_state(next, out);
      next_state_s_ = (std::round(next_state_s_ / options_.state_period_s) + 1.0) * options_.state_period_s;
    } else if (next_status_s_ == next) {
      emit_status(next, out);
      next_status_s_ += options_.status_period_s;
    } else {
      emit_heartbeat(next, out);
      next_heartbeat_s_ += options_.heartbeat_period_s;
    }
  }
  update_mode(t_s);
  now_s_ = t_s;
}

}  // namespace rig::devices::ar100b
