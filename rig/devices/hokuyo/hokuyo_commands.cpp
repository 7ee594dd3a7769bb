// What the device does with each command, and which status it answers (scip2.md table).
#include <algorithm>
#include <cmath>

#include "protocol/scip/reply_formatter.h"

#include "rig/devices/hokuyo/hokuyo_device.h"

namespace rig::devices::hokuyo {
namespace scip = icam::scip;
using scip::CommandKind;
using scip::Status;

namespace {
// Status the emulator answers while a DB-simulated malfunction is active (the spec's
// 50-97 "hardware" range; which code a real sensor picks depends on the fault).
constexpr Status kHardwareFault = Status::number(50);
}  // namespace

void HokuyoDevice::process(const Inbound& in, double t) {
  const scip::CommandResult& r = in.result;
  if (r.kind == scip::CommandResult::Kind::kEmptyLine) return;  // no reply, by the spec
  const bool confirm_rb =
      r.kind == scip::CommandResult::Kind::kCommand && r.command.kind == CommandKind::kRB;
  if (!confirm_rb) rb_armed_s_.reset();

  if (scip11_) {
    // Minimal SCIP 1.1: only the switch to 2.0 is understood, everything else gets the
    // 1-character 'E' that clients take as "this is SCIP 1.1".
    if (r.kind == scip::CommandResult::Kind::kCommand && r.command.kind == CommandKind::kScip20) {
      const size_t n = scip::format_scip11_reply(icam::ByteView(r.echo.data(), r.echo.size()), '0',
                                                 scratch_.data(), scratch_.size());
      send({scratch_.data(), n});
      ++faults_.scip11_replies_sent;
      scip11_ = false;
    } else {
      const size_t n = scip::format_scip11_reply(icam::ByteView(r.echo.data(), r.echo.size()), 'E',
                                                 scratch_.data(), scratch_.size());
      send({scratch_.data(), n});
      ++faults_.scip11_replies_sent;
    }
    return;
  }
  if (r.kind == scip::CommandResult::Kind::kError) {
    send_status(r.echo, r.status);
    return;
  }
  const scip::Command& c = r.command;
  if (faults_.forced_status_count > 0) {
    const char* letters = scip::command_letters(c.kind);
    const char* want = faults_.forced_status_command;
    if ((want[0] == '*' && want[1] == '*') || (letters && letters[0] == want[0] && letters[1] == want[1])) {
      --faults_.forced_status_count;
      ++faults_.forced_statuses_sent;
      return send_status(r.echo, Status{faults_.forced_status[0], faults_.forced_status[1]});
    }
  }
  // Time-adjust mode refuses everything but TM with 0E (what makes clients send TM2).
  if (adjust_mode_ && c.kind != CommandKind::kTM) {
    send_status(r.echo, scip::status::kUndefined2);
    return;
  }
  switch (c.kind) {
    case CommandKind::kVV:
    case CommandKind::kPP:
    case CommandKind::kII:
      send_info(r.echo, c.kind, t);
      return;
    case CommandKind::kBM:
      if (malfunction_) return send_status(r.echo, Status::number(1));
      if (laser_on_) return send_status(r.echo, Status::number(2));
      laser_on_at(t);
      return send_status(r.echo, scip::status::kOk);
    case CommandKind::kQT:
      laser_off();
      return send_status(r.echo, scip::status::kOk);
    case CommandKind::kRS: {
      laser_off();
      motor_code_ = 0;
      timer_origin_s_ = t;
      timer_start_ms_ = 0;
      send_status(r.echo, scip::status::kOk);
      // echo + LF + "00P" LF + LF, as SS: the rate goes back once all of it has left.
      if (!model_.usb && device_rate_ != model_.default_bit_rate)
        pending_rate_ = {model_.default_bit_rate, t + static_cast<double>(r.echo.size() + 6) * 10.0 / device_rate_};
      return;
    }
    case CommandKind::kTM:
      if (c.code == 0) {
        if (adjust_mode_) return send_status(r.echo, Status::number(2));
        laser_off();
        adjust_mode_ = true;
        return send_status(r.echo, scip::status::kOk);
      }
      if (c.code == 1) {
        if (!adjust_mode_) return send_status(r.echo, Status::number(4));
        const size_t n = scip::format_time_reply(icam::ByteView(r.echo.data(), r.echo.size()),
                                                 timer_ms(t), scratch_.data(), scratch_.size());
        return send({scratch_.data(), n});
      }
      if (!adjust_mode_) return send_status(r.echo, Status::number(3));
      adjust_mode_ = false;
      return send_status(r.echo, scip::status::kOk);
    case CommandKind::kSS: {
      if (model_.usb) return send_status(r.echo, Status::number(4));
      if (std::find(model_.bit_rates.begin(), model_.bit_rates.end(), c.bit_rate) == model_.bit_rates.end())
        return send_status(r.echo, Status::number(2));
      if (c.bit_rate == device_rate_) return send_status(r.echo, Status::number(3));
      send_status(r.echo, scip::status::kOk);
      // echo + LF + "00P" LF + LF at 10 bits a byte: after that the UART switches.
      const double reply_s = static_cast<double>(r.echo.size() + 6) * 10.0 / device_rate_;
      pending_rate_ = {c.bit_rate, t + reply_s};
      return;
    }
    case CommandKind::kHS:
      if (!model_.has_high_sensitivity) return send_status(r.echo, Status::number(3));
      if (c.code == hs_mode_) return send_status(r.echo, Status::number(2));
      hs_mode_ = c.code;
      return send_status(r.echo, scip::status::kOk);
    case CommandKind::kCR: {
      // 00 default, 01-10 speed levels, 99 back to default. The emulator records the level
      // but keeps the nominal scan period (a known simplification).
      if (c.code > 10 && c.code != 99) return send_status(r.echo, Status::number(1));
      const uint8_t level = c.code == 99 ? 0 : c.code;
      if (level == motor_code_) return send_status(r.echo, Status::number(2));
      motor_code_ = level;
      return send_status(r.echo, scip::status::kOk);
    }
    case CommandKind::kDB:
      // Our reading of p.19 (not at hand): DB00 clears the simulated malfunction, any other
      // code starts one; while it lasts BM answers 01 and GD/MD the hardware status 50.
      malfunction_ = c.code != 0;
      if (malfunction_) laser_off();
      return send_status(r.echo, scip::status::kOk);
    case CommandKind::kRB:
      if (rb_armed_s_ && t - *rb_armed_s_ <= options_.rb_window_s) {
        rb_armed_s_.reset();
        send_status(r.echo, scip::status::kOk);
        reboot_at_s_ = t + static_cast<double>(r.echo.size() + 6) * 10.0 / std::max<uint32_t>(device_rate_, 1);
        return;
      }
      rb_armed_s_ = t;
      return send_status(r.echo, Status::number(1));
    case CommandKind::kScip20:
      // Already in SCIP 2.0 (or a 2.0-only model): not a SCIP 2.0 command.
      return send_status(r.echo, scip::status::kUndefined2);
    case CommandKind::kGD:
    case CommandKind::kGS:
    case CommandKind::kGE:
      if (c.kind == CommandKind::kGE && !model_.has_intensity)
        return send_status(r.echo, scip::status::kUndefined2);
      if (malfunction_) return send_status(r.echo, kHardwareFault);
      if (!laser_on_) return send_status(r.echo, scip::status::kLaserOff);
      if (has_latest_) return send_scan(c, r.echo, false, 0);
      pending_gets_.push_back({c, r.echo});
      return;
    case CommandKind::kMD:
    case CommandKind::kMS:
    case CommandKind::kME: {
      if (c.kind == CommandKind::kME && !model_.has_intensity)
        return send_status(r.echo, scip::status::kUndefined2);
      if (malfunction_) return send_status(r.echo, kHardwareFault);
      if (!laser_on_) {
        laser_on_at(t);
        laser_by_md_ = true;
      }
      // Data measured after the command: the first scan whose step 0 comes at or after t.
      const double turns = (t - power_on_s_) / model_.period_s();
      Stream s;
      s.cmd = c;
      s.echo = r.echo;
      s.first_scan = static_cast<int64_t>(std::ceil(turns - 1e-9));
      stream_ = s;
      stream_started_s_ = t;
      return send_status(r.echo, scip::status::kOk);
    }
  }
}

}  // namespace rig::devices::hokuyo
