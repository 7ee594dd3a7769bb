// The Hokuyo twin: a SCIP 2.0 device on a serial line, as a UTM-30LX (default) or URG-04LX.
// It reads commands with the sensor-side codec of protocol/scip and answers with that
// codec's formatters; the world reaches it through a RangeSource sampled at each step's own
// emission time (a 25 ms sweep is not a snapshot).
//
// Timing (simulated seconds):
// - The motor turns from power-on: step 0 of scan k is emitted at power_on + k * 60/SCAN, and
//   step s at that plus s/ARES of a turn. Only AMIN..AMAX are measured, while the laser is on.
// - A scan is complete when step AMAX is measured; its time stamp is the 24-bit ms timer at
//   its step 0 (wrapping; RS resets it).
// - Commands are acted on reply_latency_s after their line end arrived, in order.
//   MD/MS/ME: 00P then; the first scan block when the first scan that starts after the
//   command completes; then every (interval+1)-th scan. GD/GS/GE: the latest complete scan,
//   or the next one when none is complete since the laser came on.
// - The line is finite (scip2.md "Wire load"): a scan block that falls due while the device
//   is still sending earlier bytes at its bit rate is skipped (counted, and not counted
//   against the MD scan count), so a slow line gets fewer, whole scans instead of an
//   ever-growing queue.
// - SS (RS-232 models): the new rate applies once the 00 reply has left at the old rate.
//   bit_rate() reflects it from then on; while the board's rate differs, bytes both ways
//   are garbled (UartGarbler). USB models ignore bit rates: bit_rate() is the board's.
#pragma once
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/scip/command_parser.h"
#include "rig/devices/hokuyo/hokuyo_faults.h"
#include "rig/devices/hokuyo/hokuyo_model.h"
#include "rig/devices/hokuyo/measurement.h"
#include "rig/devices/hokuyo/range_source.h"
#include "rig/devices/hokuyo/uart_garbler.h"
#include "rig/devices/serial_device.h"

namespace rig::devices::hokuyo {

// Known deviations of real firmware from scip2.md, off by default, so that clients (and
// `benchrig conform scip-sensor`) can be tested against them. Sources:
// - vv_extra_line: UrgNetwork/urg_library issue #2 / PR #4 (the VV reply of other Hokuyo
//   series differs from what the library expects: its version parsing broke); here a
//   URG-04LX-style VV with one more key line after SERI.
// - ii_stat: scip2.md "Real sensors' values": II STAT's healthy text differs by model
//   (`Sensor works well.` vs `Stable 000 no error.`); a sensor answering another model's.
// - slow_reply_s: UrgNetwork/urg_library PR #32 (the library's 140 ms reply time-out was
//   too short for some models' replies); scip2.md "What real clients do" (140 ms).
struct HokuyoQuirks {
  std::string vv_extra_line;  // "KEY:value" appended to VV; empty: none
  std::string ii_stat;        // II STAT text instead of the model's; empty: the model's
  double slow_reply_s = 0.0;  // added to reply_latency_s for every command, [0, 2] s
};

struct HokuyoOptions {
  std::string model = "utm-30lx";     // "utm-30lx" or "urg-04lx"
  uint64_t seed = 1;                  // noise, dropouts, garbling
  double reply_latency_s = 0.002;     // command to reply, 1-5 ms (our estimate of the firmware)
  std::optional<bool> start_in_scip11;  // default: the model's (URG-04LX: yes)
  bool powered = true;                // powered at t = 0
  double startup_s = 0.0;             // after power-on, bytes are ignored this long
  uint32_t timer_start_ms = 0;        // timer at power-on / RS (lets tests reach the wrap)
  double rb_window_s = 1.0;           // the second RB must follow the first within this
  double reboot_s = 0.5;              // silence after a confirmed RB
  // USB models: the rate until the board sets one (USB full speed; the rig's wire then
  // paces at whatever rate the board's side of the line uses).
  uint32_t usb_default_bit_rate = 12000000;
  MeasurementOptions measurement;
  HokuyoQuirks quirks;
};

class HokuyoDevice final : public SerialDevice {
 public:
  // Throws std::invalid_argument for an unknown model, an empty source or options out of
  // their ranges.
  HokuyoDevice(const HokuyoOptions& options, RangeSource source);

  std::string_view name() const override { return model_.name; }
  void receive(std::span<const uint8_t> bytes, double t_s) override;
  void advance(double t_s, std::vector<uint8_t>& out) override;
  void board_bit_rate_changed(uint32_t bit_rate) override;
  uint32_t bit_rate() const override;

  void power_on(double t_s);
  void power_off();
  // Fault injection: the laser malfunctions (BM answers 01, MD/GD the hardware status) until
  // cleared; a power-up in SCIP 1.1 whatever the model's default (next power_on()).
  void set_malfunction(bool on) { malfunction_ = on; if (on) laser_off(); }
  void set_start_in_scip11(std::optional<bool> v) { options_.start_in_scip11 = v; }

  // Failures to inject (see hokuyo_faults.h).
  HokuyoFaults& faults() { return faults_; }
  const HokuyoFaults& faults() const { return faults_; }

  // Inspection (tests, reports).
  const HokuyoModel& model() const { return model_; }
  bool powered() const { return powered_; }
  bool laser_on() const { return laser_on_; }
  bool streaming() const { return stream_.has_value(); }
  bool time_adjust() const { return adjust_mode_; }
  bool scip11() const { return scip11_; }
  uint32_t timer_ms(double t_s) const;
  // Emission time of step `step` of scan `scan` (scan 0 starts at power-on).
  double step_time_s(int64_t scan, uint16_t step) const;
  const icam::scip::CommandCounters& command_counters() const { return parser_.counters(); }
  // Scans an MD stream did not send because the line was still busy with earlier bytes.
  uint64_t scans_skipped_busy() const { return scans_skipped_busy_; }
  // Stream blocks sent (MD/MS/ME), when the last one went, and when the stream now running
  // was accepted (-inf: none): how the rig times the firmware's recovery after a fault.
  uint64_t stream_blocks_sent() const { return stream_blocks_sent_; }
  double last_stream_block_s() const { return last_stream_block_s_; }
  double stream_started_s() const { return stream_ ? stream_started_s_ : -1e300; }
  // When the device's UART will have sent everything it emitted so far.
  double tx_busy_until_s() const { return tx_busy_until_s_; }

 private:
  struct Inbound {
    icam::scip::CommandResult result;
    double t_s;
  };
  struct Stream {
    icam::scip::Command cmd;
    icam::scip::EchoBytes echo;
    int64_t first_scan = 0;
    uint32_t sent = 0;
  };
  struct PendingGet {
    icam::scip::Command cmd;
    icam::scip::EchoBytes echo;
  };

  void reset_state();
  void process(const Inbound& in, double t_s);
  void sample_step();
  bool scan_will_be_sent(int64_t scan) const;
  void scan_complete(int64_t scan);
  void laser_on_at(double t_s);
  void laser_off();
  void apply_pending_rate(double t_s);
  double next_step_time() const;

  void send(std::span<const uint8_t> bytes);
  void send_status(const icam::scip::EchoBytes& echo, icam::scip::Status s);
  void send_info(const icam::scip::EchoBytes& echo, icam::scip::CommandKind kind, double t_s);
  void send_scan(const icam::scip::Command& c, const icam::scip::EchoBytes& echo, bool block,
                 uint8_t remaining);

  const HokuyoModel& model_;
  HokuyoOptions options_;
  RangeSource source_;
  MeasurementModel measure_;
  UartGarbler garble_in_, garble_out_;
  icam::scip::CommandParser parser_;
  std::deque<Inbound> inbox_;
  std::vector<uint8_t>* out_ = nullptr;  // during advance()
  std::vector<uint8_t> scratch_;

  bool powered_ = false;
  double power_on_s_ = 0.0;
  double ready_s_ = 0.0;
  double now_s_ = 0.0;
  double last_processed_s_ = 0.0;
  bool scip11_ = false;
  int32_t latest_stamp_offset_ms_ = 0;  // the stamp_offset_ms of the last completed scan
  bool adjust_mode_ = false;
  bool laser_on_ = false;
  bool laser_by_md_ = false;
  bool malfunction_ = false;
  uint8_t hs_mode_ = 0;
  uint8_t motor_code_ = 0;
  double timer_origin_s_ = 0.0;
  uint32_t timer_start_ms_ = 0;
  std::optional<double> rb_armed_s_;
  std::optional<double> reboot_at_s_;

  uint32_t device_rate_ = 0;
  uint32_t board_rate_ = 0;
  std::optional<std::pair<uint32_t, double>> pending_rate_;  // rate, from time

  int64_t next_step_ = 0;  // global step index scan * ARES + step
  int64_t cur_scan_ = -1;
  bool cur_valid_ = false;
  bool cur_skipped_ = false;  // a scan MD skips (interval) and nobody else needs: not cast
  std::vector<uint32_t> cur_values_, cur_intens_;
  std::vector<uint32_t> latest_values_, latest_intens_;
  uint32_t latest_stamp_ = 0;
  bool has_latest_ = false;

  std::optional<Stream> stream_;
  std::vector<PendingGet> pending_gets_;

  double tx_busy_until_s_ = 0.0;
  uint64_t scans_skipped_busy_ = 0;
  uint64_t stream_blocks_sent_ = 0;
  double last_stream_block_s_ = -1e300;
  double stream_started_s_ = -1e300;

  HokuyoFaults faults_;
  std::mt19937_64 fault_rng_;
  bool silent_at(double t_s) const;
  void corrupt_data_lines(std::span<uint8_t> reply);
};

}  // namespace rig::devices::hokuyo
