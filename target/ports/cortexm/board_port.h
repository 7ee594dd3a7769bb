// The Cortex-M4 port's HAL, as far as the size build needs it: a UART over two static ring
// buffers (the receive ring filled and the transmit ring drained by the UART's interrupt)
// and the millisecond clock of the SysTick interrupt. No register is touched here: the
// interrupt handlers of a real board call on_rx_byte() / next_tx_byte() and tick(); this
// build links the images only to measure flash and static RAM (tests/build_rules/
// arm_build.sh, benchmarks/ firmware_size), so the buffer sizes are the ones that count.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "target/hal/clock.h"
#include "target/hal/uart.h"

namespace icam::cortexm {

// RxBytes / TxBytes: ring sizes, powers of two (the index wraps with a mask).
template <size_t RxBytes, size_t TxBytes>
class RingUart final : public hal::Uart {
  static_assert((RxBytes & (RxBytes - 1)) == 0 && (TxBytes & (TxBytes - 1)) == 0,
                "ring sizes are powers of two");

 public:
  size_t read(uint8_t* out, size_t max_bytes) override {
    size_t n = 0;
    while (n < max_bytes && rx_tail_ != rx_head_) {
      out[n++] = rx_[rx_tail_ & (RxBytes - 1)];
      ++rx_tail_;
    }
    return n;
  }
  size_t write(const uint8_t* data, size_t size) override {
    size_t n = 0;
    while (n < size && tx_head_ - tx_tail_ < TxBytes) {
      tx_[tx_head_ & (TxBytes - 1)] = data[n++];
      ++tx_head_;
    }
    tx_overruns_ += static_cast<uint32_t>(size - n);
    return n;
  }
  size_t tx_free() const override { return TxBytes - (tx_head_ - tx_tail_); }
  uint32_t rx_overruns() const override { return rx_overruns_; }
  uint32_t tx_overruns() const override { return tx_overruns_; }
  // Records the rate; the board support package programs the UART's baud divisor from
  // bit_rate_bps() when requested_changes() moves (this build touches no register).
  bool set_bit_rate(uint32_t bit_rate_bps) override {
    if (bit_rate_bps == 0) return false;
    bit_rate_bps_ = bit_rate_bps;
    requested_changes_ = requested_changes_ + 1;
    return true;
  }
  uint32_t bit_rate_bps() const { return bit_rate_bps_; }
  uint32_t requested_changes() const { return requested_changes_; }

  // From the receive interrupt.
  void on_rx_byte(uint8_t b) {
    if (rx_head_ - rx_tail_ >= RxBytes) {
      ++rx_overruns_;
      return;
    }
    rx_[rx_head_ & (RxBytes - 1)] = b;
    ++rx_head_;
  }
  // From the transmit-empty interrupt: false when nothing is waiting.
  bool next_tx_byte(uint8_t* b) {
    if (tx_tail_ == tx_head_) return false;
    *b = tx_[tx_tail_ & (TxBytes - 1)];
    ++tx_tail_;
    return true;
  }

 private:
  uint8_t rx_[RxBytes] = {};
  uint8_t tx_[TxBytes] = {};
  // Free-running indices (one writer each: the interrupt or the main loop).
  volatile uint32_t rx_head_ = 0, rx_tail_ = 0, tx_head_ = 0, tx_tail_ = 0;
  uint32_t rx_overruns_ = 0, tx_overruns_ = 0;
  uint32_t bit_rate_bps_ = 0;  // 0: the rate the board support package started the UART at
  volatile uint32_t requested_changes_ = 0;
};

// Milliseconds since reset, counted by the SysTick interrupt.
class TickClock final : public hal::Clock {
 public:
  uint32_t now_ms() const override { return ms_; }
  void tick() { ms_ = ms_ + 1; }

 private:
  volatile uint32_t ms_ = 0;
};

}  // namespace icam::cortexm
