// A hal::Uart and hal::Clock for driver tests: bytes the test queues come out of read(); what
// the driver writes is collected; the transmit room is what the test says.
#pragma once
#include <cstdint>
#include <deque>
#include <vector>

#include "target/hal/clock.h"
#include "target/hal/uart.h"

namespace icam::test {

class FakeUart final : public hal::Uart {
 public:
  size_t read(uint8_t* out, size_t max_bytes) override {
    size_t n = 0;
    while (n < max_bytes && !rx.empty()) {
      out[n++] = rx.front();
      rx.pop_front();
    }
    return n;
  }
  size_t write(const uint8_t* data, size_t size) override {
    const size_t n = size < tx_room ? size : tx_room;
    tx.insert(tx.end(), data, data + n);
    tx_room -= n;
    tx_refused += static_cast<uint32_t>(size - n);
    return n;
  }
  size_t tx_free() const override { return tx_room; }
  uint32_t rx_overruns() const override { return 0; }
  uint32_t tx_overruns() const override { return tx_refused; }
  // The quad link runs at one fixed rate; a driver that changes it is recorded here.
  bool set_bit_rate(uint32_t bit_rate_bps) override {
    bit_rate_bps_set = bit_rate_bps;
    return bit_rate_bps != 0;
  }
  uint32_t bit_rate_bps_set = 0;

  void queue(const std::vector<uint8_t>& bytes) { rx.insert(rx.end(), bytes.begin(), bytes.end()); }
  std::vector<uint8_t> take_tx() {
    std::vector<uint8_t> out;
    out.swap(tx);
    return out;
  }

  std::deque<uint8_t> rx;
  std::vector<uint8_t> tx;
  size_t tx_room = 1 << 20;
  uint32_t tx_refused = 0;
};

class FakeClock final : public hal::Clock {
 public:
  uint32_t now_ms() const override { return ms; }
  uint32_t ms = 0;
};

}  // namespace icam::test
