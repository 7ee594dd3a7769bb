// The device's clock: power, the motor's steps, the laser, the event loop of advance().
#include "rig/devices/hokuyo/hokuyo_device.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rig::devices::hokuyo {
namespace scip = icam::scip;

namespace {
const HokuyoModel& model_named(const std::string& name) {
  const HokuyoModel* m = find_model(name);
  if (m == nullptr) throw std::invalid_argument("unknown Hokuyo model: " + name);
  return *m;
}
constexpr double kNever = std::numeric_limits<double>::infinity();
}  // namespace

HokuyoDevice::HokuyoDevice(const HokuyoOptions& options, RangeSource source)
    : model_(model_named(options.model)),
      options_(options),
      source_(std::move(source)),
      measure_(model_, options.measurement, options.seed),
      garble_in_(options.seed ^ 0x9E3779B97F4A7C15ull),
      garble_out_(options.seed ^ 0xC2B2AE3D27D4EB4Full),
      parser_(scip::ModelLimits{model_.amin, model_.amax}),
      scratch_(32768),
      cur_values_(model_.ares),
      cur_intens_(model_.ares),
      latest_values_(model_.ares),
      latest_intens_(model_.ares),
      fault_rng_(options.seed ^ 0x5851F42D4C957F2Dull) {
  if (!source_) throw std::invalid_argument("Hokuyo emulator needs a range source");
  if (!(options.reply_latency_s >= 0.0 && options.reply_latency_s <= 0.1))
    throw std::invalid_argument("reply_latency_s must lie in [0, 0.1] s");
  if (!(options.quirks.slow_reply_s >= 0.0 && options.quirks.slow_reply_s <= 2.0))
    throw std::invalid_argument("quirks.slow_reply_s must lie in [0, 2] s");
  if (!(options.startup_s >= 0.0) || !(options.reboot_s >= 0.0) || !(options.rb_window_s >= 0.0))
    throw std::invalid_argument("startup_s, reboot_s and rb_window_s must not be negative");
  board_rate_ = model_.usb ? options.usb_default_bit_rate : model_.default_bit_rate;
  device_rate_ = model_.usb ? board_rate_ : model_.default_bit_rate;
  if (options.powered) power_on(0.0);
}

void HokuyoDevice::power_on(double t_s) {
  powered_ = true;
  power_on_s_ = t_s;
  ready_s_ = t_s + options_.startup_s;
  now_s_ = std::max(now_s_, t_s);
  reset_state();
  scip11_ = options_.start_in_scip11.value_or(model_.starts_in_scip11);
  if (!model_.usb) device_rate_ = model_.default_bit_rate;
  pending_rate_.reset();
  timer_origin_s_ = t_s;
  timer_start_ms_ = options_.timer_start_ms;
  parser_.reset();
  inbox_.clear();
}

void HokuyoDevice::power_off() {
  powered_ = false;
  laser_off();
  inbox_.clear();
}

// What QT, RS and a reboot have in common: laser off, nothing pending.
void HokuyoDevice::reset_state() {
  laser_off();
  adjust_mode_ = false;
  malfunction_ = false;
  rb_armed_s_.reset();
  reboot_at_s_.reset();
}

uint32_t HokuyoDevice::timer_ms(double t_s) const {
  const double ms = std::floor((t_s - timer_origin_s_) * 1000.0 + 1e-6);
  const auto elapsed = static_cast<int64_t>(std::max(ms, 0.0));
  return static_cast<uint32_t>((static_cast<int64_t>(timer_start_ms_) + elapsed) & 0xFFFFFF);
}

double HokuyoDevice::step_time_s(int64_t scan, uint16_t step) const {
  const double period = model_.period_s();
  return power_on_s_ + static_cast<double>(scan) * period +
         static_cast<double>(step) * period / static_cast<double>(model_.ares);
}

void HokuyoDevice::laser_on_at(double t_s) {
  if (laser_on_) return;
  laser_on_ = true;
  // The first measured step is the first valid one emitted at or after t_s.
  const double turns = (t_s - power_on_s_) / model_.period_s();
  int64_t g = static_cast<int64_t>(std::ceil(turns * model_.ares - 1e-9));
  int64_t s = g % model_.ares;
  if (s < model_.amin) g += model_.amin - s;
  if (s > model_.amax) g += model_.ares - s + model_.amin;
  next_step_ = g;
  cur_scan_ = -1;
  cur_valid_ = false;
}

void HokuyoDevice::laser_off() {
  laser_on_ = false;
  laser_by_md_ = false;
  has_latest_ = false;
  stream_.reset();
  pending_gets_.clear();
}

double HokuyoDevice::next_step_time() const {
  if (!laser_on_) return kNever;
  return step_time_s(next_step_ / model_.ares, static_cast<uint16_t>(next_step_ % model_.ares));
}

void HokuyoDevice::apply_pending_rate(double t_s) {
  if (pending_rate_ && t_s >= pending_rate_->second) {
    device_rate_ = pending_rate_->first;
    pending_rate_.reset();
  }
}

void HokuyoDevice::board_bit_rate_changed(uint32_t bit_rate) {
  board_rate_ = bit_rate;
  if (model_.usb) device_rate_ = bit_rate;  // USB CDC: the "rate" is whatever the host set
}

uint32_t HokuyoDevice::bit_rate() const { return device_rate_; }

void HokuyoDevice::receive(std::span<const uint8_t> bytes, double t_s) {
  if (!powered_ || t_s < ready_s_ || reboot_at_s_ || silent_at(t_s)) return;
  apply_pending_rate(t_s);
  std::vector<uint8_t> heard;
  garble_in_.pass(bytes, board_rate_, device_rate_, heard);
  const uint8_t* p = heard.data();
  size_t n = heard.size();
  while (n > 0) {
    const size_t k = parser_.feed(p, n);
    p += k;
    n -= k;
    if (parser_.has_result()) inbox_.push_back({parser_.result(), std::max(t_s, now_s_)});
  }
}

void HokuyoDevice::advance(double t_s, std::vector<uint8_t>& out) {
  out_ = &out;
  while (powered_) {
    const double t_cmd =
        inbox_.empty() ? kNever
                       : std::max(inbox_.front().t_s + options_.reply_latency_s + options_.quirks.slow_reply_s,
                                  last_processed_s_);
    const double t_step = next_step_time();
    const double t_reboot = reboot_at_s_.value_or(kNever);
    const double t_rate = pending_rate_ ? pending_rate_->second : kNever;
    const double t = std::min({t_cmd, t_step, t_reboot, t_rate});
    if (t > t_s) break;
    now_s_ = t;
    if (t == t_rate) {
      apply_pending_rate(t);
    } else if (t == t_reboot) {
      power_on(t);
      ready_s_ = t + options_.reboot_s;
    } else if (t == t_step && t_step <= t_cmd) {
      sample_step();
    } else {
      const Inbound in = inbox_.front();
      inbox_.pop_front();
      last_processed_s_ = t;
      process(in, t);
    }
  }
  now_s_ = std::max(now_s_, t_s);
  out_ = nullptr;
}

void HokuyoDevice::sample_step() {
  const int64_t scan = next_step_ / model_.ares;
  const auto step = static_cast<uint16_t>(next_step_ % model_.ares);
  const double t = step_time_s(scan, step);
  if (scan != cur_scan_) {
    cur_scan_ = scan;
    cur_valid_ = step == model_.amin;  // a scan counts only when measured from its first step
    // While MD streams with an interval, the scans it skips are never sent and no GD waits:
    // the motor still turns (timing is unchanged) but nothing is cast for them. This is the
    // emulator's hot path: at interval 7 it casts 8 times fewer rays.
    cur_skipped_ = stream_.has_value() && pending_gets_.empty() && !scan_will_be_sent(scan);
  }
  if (cur_skipped_) {
    ++next_step_;
    if (step == model_.amax) next_step_ = (scan + 1) * model_.ares + model_.amin;
    return;
  }
  const double a = model_.step_angle_rad(step);
  const RangeSample centre = source_(t, a);
  const double w = options_.measurement.beam_half_width_rad;
  const RangeSample left = w > 0 ? source_(t, a + w) : centre;
  const RangeSample right = w > 0 ? source_(t, a - w) : centre;
  const Measurement m = measure_.measure(centre, left, right);
  cur_values_[step] = m.value;
  cur_intens_[step] = m.intensity;
  ++next_step_;
  if (step == model_.amax) {
    next_step_ = (scan + 1) * model_.ares + model_.amin;
    if (cur_valid_) scan_complete(scan);
  }
}

bool HokuyoDevice::scan_will_be_sent(int64_t scan) const {
  if (!stream_ || scan < stream_->first_scan) return false;
  const uint32_t every = stream_->cmd.scan.interval + 1u;
  return (scan - stream_->first_scan) % every == 0;
}

void HokuyoDevice::scan_complete(int64_t scan) {
  if (faults_.stuck_range_scans > 0 && has_latest_) {
    --faults_.stuck_range_scans;  // keep the previous ranges
    ++faults_.stuck_scans_sent;
  } else {
    latest_values_.swap(cur_values_);
    latest_intens_.swap(cur_intens_);
  }
  if (has_latest_ && faults_.stamp_offset_ms != latest_stamp_offset_ms_) ++faults_.stamp_jumps_sent;
  latest_stamp_offset_ms_ = faults_.stamp_offset_ms;
  if (faults_.repeat_stamp_scans > 0 && has_latest_) {
    --faults_.repeat_stamp_scans;  // keep the previous stamp
    ++faults_.repeated_stamps_sent;
  } else {
    latest_stamp_ = static_cast<uint32_t>(
        (static_cast<int64_t>(timer_ms(step_time_s(scan, 0))) + faults_.stamp_offset_ms) & 0xFFFFFF);
  }
  has_latest_ = true;
  for (const PendingGet& g : pending_gets_) send_scan(g.cmd, g.echo, false, 0);
  pending_gets_.clear();
  if (!stream_ || scan < stream_->first_scan) return;
  const uint32_t every = stream_->cmd.scan.interval + 1u;
  if ((scan - stream_->first_scan) % every != 0) return;
  if (tx_busy_until_s_ > now_s_ + 1e-9) {
    ++scans_skipped_busy_;
    return;
  }
  if (faults_.stream_stops_after_scans) {
    if (*faults_.stream_stops_after_scans == 0) {
      faults_.stream_stops_after_scans.reset();
      ++faults_.streams_stopped;
      stream_.reset();  // silently: no status, no more blocks; the laser stays on
      return;
    }
    --*faults_.stream_stops_after_scans;
  }
  const uint8_t total = stream_->cmd.scan.scans;
  const uint8_t remaining = total == 0 ? 0 : static_cast<uint8_t>(total - 1 - stream_->sent);
  send_scan(stream_->cmd, stream_->echo, true, remaining);
  ++stream_->sent;
  ++stream_blocks_sent_;
  last_stream_block_s_ = now_s_;
  if (total != 0 && remaining == 0) {
    stream_.reset();
    if (laser_by_md_) laser_off();  // MD turned it on, MD turns it off after its last scan
  }
}

}  // namespace rig::devices::hokuyo
