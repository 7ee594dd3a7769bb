// A Hokuyo as the test scripts it (times are the test's true time, see FakeClock): answers the client's command lines with raw bytes typed
// from scip2.md (scip_wire.h), streams MD blocks on a motor clock, and injects the field
// failures on request. Deliberately small and literal: it is the specification's voice in
// the tests, so it shares no code with protocol/scip.
#pragma once
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "tests/target/drivers/scip/scip_fakes.h"
#include "tests/target/drivers/scip/scip_wire.h"

namespace icam::test {

struct SentBlock {
  uint32_t queued_ms = 0;   // when its first byte went on the line
  uint32_t stamp_raw = 0;
  std::vector<uint32_t> ranges_mm;
  bool corrupted = false;
  bool repeated_stamp = false;
};

class ScriptedSensor {
 public:
  static constexpr uint32_t kNever = std::numeric_limits<uint32_t>::max();

  struct Options {
    const char* pp_reply = wire::kPpUtm30lx;
    uint32_t motor_period_ms = 25;  // UTM-30LX: 2400 rpm
    double bytes_per_ms = 11.52;    // 115200 bit/s with 8N1
    uint32_t latency_ms = 1;        // from a command's LF to its reply's first byte
    bool scip11 = false;            // URG-04LX at power-up: everything but SCIP2.0 gets 'E'
    bool adjust_mode = false;       // time-adjust mode: everything but TM refused with 0E
    std::string old_stream;         // an MD line the sensor is still streaming at start
    uint32_t stamp_offset_ms = 0;   // sensor timer = (board ms + offset) mod 2^24
    bool auto_blocks = true;        // false: MD is acknowledged, the test sends the blocks
    // RS-232: the sensor's UART rate at power-up (bytes_per_ms follows it: 8N1); bytes at
    // another rate are garbled both ways (FakeUart). 0: a USB sensor (SS answers 04).
    uint32_t bit_rate_bps = 0;
    // The rates SS accepts (scip2.md: the URG-04LX's, 38400 being "on some models").
    std::vector<uint32_t> ss_rates = {19200, 57600, 115200, 250000, 500000, 750000};
  };

  ScriptedSensor(const FakeClock& clock, FakeUart& uart, Options options)
      : clock_(clock), uart_(uart), opt_(std::move(options)), boots_in_scip11_(opt_.scip11),
        boot_rate_bps_(opt_.bit_rate_bps) {
    set_rate(opt_.bit_rate_bps);
    if (!opt_.old_stream.empty()) start_stream(opt_.old_stream, 0);
  }

  // --- injections (set by the test at any time) ---
  int corrupt_blocks = 0;               // the next N blocks get one wrong data-line checksum
  int repeat_stamps = 0;                // the next N blocks repeat the previous block's stamp
  int corrupt_pp = 0;                   // the next N PP replies get a wrong DMAX checksum
  int flip_blocks = 0;                  // the next N blocks get one byte XORed at random
  std::mt19937 flip_rng{7};
  uint32_t stream_stops_at_ms = kNever; // the stream falls silent (commands still answered)
  uint32_t dead_from_ms = kNever;       // nothing in, nothing out (cable unplugged) ...
  uint32_t dead_until_ms = kNever;      // ... until this time
  // Power lost for off_ms: silent meanwhile, then back as at power-up (SCIP 1.1 again if it
  // started so, stream stopped, its timer restarted from 0).
  void power_cycle(uint32_t off_ms) {
    const uint32_t now = clock_.true_ms();
    dead_from_ms = now;
    dead_until_ms = now + off_ms;
    stream_.active = false;
    opt_.scip11 = boots_in_scip11_;
    opt_.stamp_offset_ms = 0u - dead_until_ms;
    set_rate(boot_rate_bps_);  // RS-232 models come back at their default rate
  }
  // The sensor moves to another rate behind the client's back (another program's SS).
  void move_rate(uint32_t bit_rate_bps) { set_rate(bit_rate_bps); }
  uint32_t bit_rate_bps() const { return opt_.bit_rate_bps; }
  // SS answers this status (2 characters) whatever the rate: the refusals 01/02/04, or "" for
  // the sensor's own answer.
  std::string ss_status;
  // Moves the sensor's timer (a reset, a glitch): later stamps are offset by this much.
  void shift_stamps(int32_t delta_ms) { opt_.stamp_offset_ms += static_cast<uint32_t>(delta_ms); }
  // Range of value i of block b (default: a gentle pattern with a few error codes).
  std::function<uint32_t(size_t b, size_t i)> range_of = [](size_t b, size_t i) -> uint32_t {
    if (i % 50 == 7) return 1;  // UTM-30LX error code 1: no object in range
    return static_cast<uint32_t>(1000 + 10 * i + b % 7);
  };

  // --- what happened ---
  std::vector<std::pair<uint32_t, std::string>> commands;  // (ms, line) as received
  std::vector<SentBlock> blocks;

  bool streaming() const { return stream_.active; }
  // Bytes the test typed, sent now (after whatever is already on the line).
  void send_raw(const std::string& bytes) { queue(bytes, clock_.true_ms()); }
  std::vector<std::string> command_lines() const {
    std::vector<std::string> out;
    for (const auto& c : commands) out.push_back(c.second);
    return out;
  }

  // Once per test tick, after the clock moved and before the client's step().
  void tick() {
    const uint32_t now = clock_.true_ms();
    if (now >= dead_from_ms && now < dead_until_ms) {
      uart_.drop_written();
      partial_.clear();
      return;
    }
    for (char c : uart_.take_written()) {
      if (c == '\n' || c == '\r') {
        on_command(partial_, now);
        partial_.clear();
      } else {
        partial_ += c;
      }
    }
    if (stream_.active && now >= stream_stops_at_ms) {
      stream_.active = false;
      stream_stops_at_ms = kNever;
    }
    while (stream_.active && now >= stream_.scan_start_ms + opt_.motor_period_ms) {
      emit_block(stream_.scan_start_ms + opt_.motor_period_ms);
      stream_.scan_start_ms += opt_.motor_period_ms * (stream_.interval + 1u);
    }
  }

  uint32_t sensor_time(uint32_t board_ms) const {
    return (board_ms + opt_.stamp_offset_ms) & 0xFFFFFFu;
  }

 private:
  struct Stream {
    bool active = false;
    std::string echo;
    uint32_t values = 0;
    uint32_t interval = 0;
    uint32_t scan_start_ms = 0;  // step 0 of the next scan to send
  };

  void set_rate(uint32_t bit_rate_bps) {
    opt_.bit_rate_bps = bit_rate_bps;
    uart_.far_end_bit_rate_bps = bit_rate_bps;
    if (bit_rate_bps != 0) opt_.bytes_per_ms = bit_rate_bps / 10.0 / 1000.0;  // 8N1
  }

  void queue(const std::string& bytes, uint32_t at_ms) {
    const double us_per_byte = 1000.0 / opt_.bytes_per_ms;
    uint64_t start = std::max<uint64_t>(uint64_t{at_ms} * 1000u, line_free_us_);
    for (size_t i = 0; i < bytes.size(); ++i) {
      uart_.deliver_at(start + static_cast<uint64_t>(static_cast<double>(i) * us_per_byte),
                       static_cast<uint8_t>(bytes[i]), opt_.bit_rate_bps);
    }
    line_free_us_ = start + static_cast<uint64_t>(static_cast<double>(bytes.size()) * us_per_byte);
  }
  void reply(const std::string& bytes, uint32_t now) { queue(bytes, now + opt_.latency_ms); }

  static uint32_t digits(const std::string& s, size_t pos, size_t n) {
    return static_cast<uint32_t>(std::stoul(s.substr(pos, n)));
  }

  void start_stream(const std::string& md_line, uint32_t now) {
    const uint32_t start = digits(md_line, 2, 4), end = digits(md_line, 6, 4);
    uint32_t cluster = digits(md_line, 10, 2);
    if (cluster == 0) cluster = 1;
    stream_.active = true;
    stream_.echo = md_line;
    stream_.values = (end - start + 1 + cluster - 1) / cluster;
    stream_.interval = digits(md_line, 12, 1);
    // "MD returns data measured after it was received": the next turn of the motor.
    stream_.scan_start_ms = (now / opt_.motor_period_ms + 1) * opt_.motor_period_ms;
  }

  void emit_block(uint32_t due_ms) {
    // A sensor whose line is still busy with the previous block skips this one.
    if (line_free_us_ > uint64_t{due_ms} * 1000u + 1000u) return;
    SentBlock b;
    b.queued_ms = due_ms;
    b.stamp_raw = sensor_time(stream_.scan_start_ms);
    if (repeat_stamps > 0 && !blocks.empty()) {
      --repeat_stamps;
      b.stamp_raw = blocks.back().stamp_raw;
      b.repeated_stamp = true;
    }
    for (uint32_t i = 0; i < stream_.values; ++i) b.ranges_mm.push_back(range_of(blocks.size(), i));
    std::string bytes = wire::md_block(stream_.echo, b.stamp_raw, b.ranges_mm);
    if (corrupt_blocks > 0) {
      --corrupt_blocks;
      b.corrupted = true;
      // The first data line's checksum character: after echo, 99b, stamp line.
      const size_t data_start = stream_.echo.size() + 1 + 4 + 6;
      const size_t sum_pos = bytes.find('\n', data_start) - 1;
      bytes[sum_pos] = bytes[sum_pos] == '0' ? '1' : '0';
    }
    if (flip_blocks > 0) {
      --flip_blocks;
      b.corrupted = true;
      const size_t pos = std::uniform_int_distribution<size_t>(0, bytes.size() - 1)(flip_rng);
      bytes[pos] = static_cast<char>(bytes[pos] ^ std::uniform_int_distribution<int>(1, 255)(flip_rng));
    }
    queue(bytes, due_ms);
    blocks.push_back(std::move(b));
  }

  void on_command(const std::string& line, uint32_t now) {
    commands.emplace_back(now, line);
    if (line.empty()) return;  // an empty line gets no reply
    if (opt_.scip11) {
      if (line == "SCIP2.0") {
        opt_.scip11 = false;
        reply("SCIP2.0\n0\n\n", now);
      } else {
        reply(line + "\nE\n\n", now);
      }
      return;
    }
    if (opt_.adjust_mode) {
      if (line == "TM2") {
        opt_.adjust_mode = false;
        reply("TM2\n00P\n\n", now);
      } else {
        reply(line + "\n0Ee\n\n", now);
      }
      return;
    }
    if (line == "QT") {
      stream_.active = false;
      reply("QT\n00P\n\n", now);
    } else if (line == "PP") {
      std::string pp = opt_.pp_reply;
      if (corrupt_pp > 0) {
        --corrupt_pp;
        const size_t sum_pos = pp.find('\n', pp.find("DMAX:")) - 1;
        pp[sum_pos] = pp[sum_pos] == '0' ? '1' : '0';
      }
      reply(pp, now);
    } else if (line.size() == 15 && line.compare(0, 2, "MD") == 0) {
      reply(line + "\n00P\n\n", now);
      if (opt_.auto_blocks) start_stream(line, now);
    } else if (line.size() == 8 && line.compare(0, 2, "SS") == 0) {
      on_ss(line, now);
    } else if (line == "TM2") {
      reply("TM2\n03S\n\n", now);  // 03: not in adjust mode
    } else if (line == "SCIP2.0") {
      reply("SCIP2.0\n0Ee\n\n", now);  // a SCIP 2.0-only sensor
    } else {
      reply(line + "\n0Ee\n\n", now);
    }
  }

  // scip2.md: 00 ok (the new rate applies after the reply), 02 invalid rate, 03 already at
  // that rate, 04 not supported (USB).
  void on_ss(const std::string& line, uint32_t now) {
    const uint32_t rate = digits(line, 2, 6);
    std::string status = ss_status;
    if (status.empty()) {
      if (opt_.bit_rate_bps == 0) status = "04";
      else if (std::find(opt_.ss_rates.begin(), opt_.ss_rates.end(), rate) == opt_.ss_rates.end())
        status = "02";
      else if (rate == opt_.bit_rate_bps) status = "03";
      else status = "00";
    }
    reply(line + "\n" + wire::summed_line(status) + "\n", now);  // queued at the old rate
    if (status == "00") set_rate(rate);
  }

  const FakeClock& clock_;
  FakeUart& uart_;
  Options opt_;
  bool boots_in_scip11_;
  uint32_t boot_rate_bps_;
  Stream stream_;
  std::string partial_;
  uint64_t line_free_us_ = 0;
};

}  // namespace icam::test
