// Two hal::Uart ends joined in memory: the board link when both boards run in one process.
// Each direction is a ring of fixed size; a write that does not fit is refused and counted,
// exactly as a full UART transmit buffer would refuse it.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "target/hal/uart.h"

namespace icam::host {

class MemoryPipe {
 public:
  static constexpr size_t kCapacityBytes = 4096;
  size_t push(const uint8_t* data, size_t size) {
    size_t n = 0;
    while (n < size && count_ < kCapacityBytes) {
      ring_[(head_ + count_) % kCapacityBytes] = data[n++];
      ++count_;
    }
    return n;
  }
  size_t free_bytes() const { return kCapacityBytes - count_; }
  size_t pop(uint8_t* out, size_t max_bytes) {
    size_t n = 0;
    while (n < max_bytes && count_ > 0) {
      out[n++] = ring_[head_];
      head_ = (head_ + 1) % kCapacityBytes;
      --count_;
    }
    return n;
  }

 private:
  uint8_t ring_[kCapacityBytes] = {};
  size_t head_ = 0, count_ = 0;
};

class MemoryUart final : public hal::Uart {
 public:
  MemoryUart(MemoryPipe& rx, MemoryPipe& tx) : rx_(rx), tx_(tx) {}
  size_t read(uint8_t* out, size_t max_bytes) override { return rx_.pop(out, max_bytes); }
  size_t write(const uint8_t* data, size_t size) override {
    const size_t n = tx_.push(data, size);
    tx_overruns_ += static_cast<uint32_t>(size - n);
    return n;
  }
  size_t tx_free() const override { return tx_.free_bytes(); }
  uint32_t rx_overruns() const override { return 0; }
  uint32_t tx_overruns() const override { return tx_overruns_; }
  // A pipe in memory has no line: every rate is accepted and changes nothing.
  bool set_bit_rate(uint32_t bit_rate_bps) override { return bit_rate_bps != 0; }

 private:
  MemoryPipe& rx_;
  MemoryPipe& tx_;
  uint32_t tx_overruns_ = 0;
};

}  // namespace icam::host
