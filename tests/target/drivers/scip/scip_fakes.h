// A clock the test advances and a UART whose received bytes become readable at the times the
// scripted sensor says (paced at the line's bit rate), with knobs for how the bytes are
// handed over: at most N per read() call (1 = byte by byte) and a random budget per step.
// Bit rates: each side has one (0: a line without, USB CDC). A byte sent at one rate and
// sampled at another is what a UART makes of it, as in the rig's twin (UartGarbler): a
// random byte, or nothing when the receiver is the slower side (it sees fewer, longer
// frames: about receiver/sender of them).
#pragma once
#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "target/hal/clock.h"
#include "target/hal/uart.h"

namespace icam::test {

// The test's own time (true_ms, never wraps within a test) and the board's view of it, which
// may be offset so that the board clock's 2^32 wrap falls inside a test.
class FakeClock final : public hal::Clock {
 public:
  uint32_t now_ms() const override { return true_ms_ + board_offset_ms_; }
  uint32_t true_ms() const { return true_ms_; }
  void set(uint32_t t_ms) { true_ms_ = t_ms; }
  void set_board_offset(uint32_t offset_ms) { board_offset_ms_ = offset_ms; }
  void advance(uint32_t dt_ms) { true_ms_ += dt_ms; }

 private:
  uint32_t true_ms_ = 0;
  uint32_t board_offset_ms_ = 0;
};

class FakeUart final : public hal::Uart {
 public:
  explicit FakeUart(const FakeClock& clock) : clock_(clock) {}

  // --- the sensor's end ---
  // Queues bytes that become readable at at_us (microseconds of the test's true time),
  // sent at sent_bps (0: no rate); garbled when read at another rate.
  void deliver_at(uint64_t at_us, uint8_t b, uint32_t sent_bps = 0) {
    rx_.push_back({at_us, b, sent_bps});
  }
  // The sensor's own UART rate: what the client's writes are sampled at.
  uint32_t far_end_bit_rate_bps = 0;
  // Everything the client has written and the sensor has not taken yet.
  std::string take_written() {
    std::string s;
    s.swap(tx_);
    return s;
  }
  // Bytes written to a dead line are lost.
  void drop_written() { tx_.clear(); }
  size_t pending_rx() const { return rx_.size(); }

  // --- delivery knobs ---
  size_t max_bytes_per_read = std::numeric_limits<size_t>::max();
  // 0 = no per-step limit; otherwise each step may read 1..max_random_step_bytes bytes.
  size_t max_random_step_bytes = 0;
  size_t tx_space = std::numeric_limits<size_t>::max();  // bytes write() accepts per step
  void new_step() {
    if (max_random_step_bytes != 0) {
      step_budget_ = std::uniform_int_distribution<size_t>(1, max_random_step_bytes)(rng_);
    } else {
      step_budget_ = std::numeric_limits<size_t>::max();
    }
    tx_budget_ = tx_space;
  }
  void seed(uint32_t s) { rng_.seed(s); }
  // Rates above this are refused by set_bit_rate (a port that cannot run that fast).
  uint32_t max_bit_rate_bps = std::numeric_limits<uint32_t>::max();
  uint32_t bit_rate_bps() const { return bit_rate_bps_; }
  std::vector<uint32_t> rates_set;  // every rate the client set, in order

  // --- hal::Uart ---
  size_t read(uint8_t* out, size_t max_bytes) override {
    const uint64_t now_us = uint64_t{clock_.true_ms()} * 1000u;
    size_t n = 0;
    const size_t limit = std::min({max_bytes, max_bytes_per_read, step_budget_});
    while (n < limit && !rx_.empty() && rx_.front().at_us <= now_us) {
      const TimedByte t = rx_.front();
      rx_.pop_front();
      uint8_t b = t.byte;
      if (!sample(t.sent_bps, bit_rate_bps_, &b)) continue;
      out[n++] = b;
    }
    step_budget_ -= n;
    return n;
  }
  size_t write(const uint8_t* data, size_t size) override {
    const size_t n = std::min(size, tx_budget_);
    for (size_t i = 0; i < n; ++i) {
      uint8_t b = data[i];
      if (sample(bit_rate_bps_, far_end_bit_rate_bps, &b)) tx_.push_back(static_cast<char>(b));
    }
    tx_budget_ -= n;
    tx_refused_ += static_cast<uint32_t>(size - n);
    return n;
  }
  uint32_t rx_overruns() const override { return 0; }
  uint32_t tx_overruns() const override { return tx_refused_; }
  bool set_bit_rate(uint32_t bit_rate_bps) override {
    if (bit_rate_bps == 0 || bit_rate_bps > max_bit_rate_bps) return false;
    bit_rate_bps_ = bit_rate_bps;
    rates_set.push_back(bit_rate_bps);
    return true;
  }

 private:
  struct TimedByte {
    uint64_t at_us;
    uint8_t byte;
    uint32_t sent_bps;
  };
  // What a receiver at receiver_bps makes of a byte sent at sender_bps: false when it sees
  // no frame at all; otherwise *b, replaced by a random byte when the rates differ.
  bool sample(uint32_t sender_bps, uint32_t receiver_bps, uint8_t* b) {
    if (sender_bps == 0 || receiver_bps == 0 || sender_bps == receiver_bps) return true;
    if (receiver_bps < sender_bps) {
      const double seen = static_cast<double>(receiver_bps) / static_cast<double>(sender_bps);
      if (std::uniform_real_distribution<double>(0.0, 1.0)(garble_rng_) >= seen) return false;
    }
    *b = static_cast<uint8_t>(std::uniform_int_distribution<int>(0, 255)(garble_rng_));
    return true;
  }
  const FakeClock& clock_;
  std::deque<TimedByte> rx_;
  std::string tx_;
  std::mt19937 rng_{1};
  std::mt19937 garble_rng_{11};
  uint32_t bit_rate_bps_ = 0;
  size_t step_budget_ = std::numeric_limits<size_t>::max();
  size_t tx_budget_ = std::numeric_limits<size_t>::max();
  uint32_t tx_refused_ = 0;
};

}  // namespace icam::test
