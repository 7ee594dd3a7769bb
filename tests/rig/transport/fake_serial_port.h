// A serial port stand-in for the tests of the serial path (libserialport opens no ptys, and
// CI has no ports): a ByteLink whose rate the rig sets, like SerialPortLink. What the rig
// writes is logged with the rate the port had then, rate changes in order; the board's
// bytes are queued by the test at the board's rate and arrive garbled (each byte inverted)
// when the port's rate differs, as a real UART's would. Thread-safe: a DeviceServer drives
// it from its own thread.
#pragma once
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "rig/transport/byte_link.h"
#include "rig/transport/transport_error.h"

namespace rig::transport::testing {

class FakeSerialPort : public ByteLink {
 public:
  explicit FakeSerialPort(uint32_t bit_rate) : rate_(bit_rate) {}

  std::string name() const override { return "fake-serial"; }
  std::size_t read_available(std::span<uint8_t> out) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (broken_) throw TransportError(ErrorKind::kIo, "fake-serial: read: the device is gone");
    std::size_t n = 0;
    while (n < out.size() && !from_board_.empty()) {
      out[n++] = from_board_.front();
      from_board_.pop_front();
    }
    return n;
  }
  std::size_t write(std::span<const uint8_t> bytes) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (broken_) throw TransportError(ErrorKind::kIo, "fake-serial: write: the device is gone");
    if (log_.empty() || log_.back().bit_rate != rate_ || log_.back().rate_change)
      log_.push_back({rate_, false, {}});
    log_.back().bytes.append(bytes.begin(), bytes.end());
    return bytes.size();
  }
  uint32_t bit_rate() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return rate_;
  }
  int fd() const override { return -1; }
  bool rig_sets_bit_rate() const override { return true; }
  void set_bit_rate(uint32_t bits_per_s) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (bits_per_s == rate_) return;
    rate_ = bits_per_s;
    log_.push_back({rate_, true, {}});
  }

  // The adapter is pulled: every read and write fails from now on.
  void pull() {
    std::lock_guard<std::mutex> lock(mutex_);
    broken_ = true;
  }

  // The board's UART at board_bit_rate sends these.
  void board_sends(const std::string& bytes, uint32_t board_bit_rate) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (unsigned char c : bytes)
      from_board_.push_back(board_bit_rate == rate_ ? c : static_cast<uint8_t>(~c));
  }

  // One entry per run of writes at one rate, and one per rate change (bytes empty).
  struct Entry {
    uint32_t bit_rate = 0;
    bool rate_change = false;
    std::string bytes;
  };
  std::vector<Entry> log() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return log_;
  }
  // Everything written, in order.
  std::string written() const {
    std::string all;
    for (const Entry& e : log()) all += e.bytes;
    return all;
  }

 private:
  mutable std::mutex mutex_;
  uint32_t rate_;
  bool broken_ = false;
  std::deque<uint8_t> from_board_;
  std::vector<Entry> log_;
};

}  // namespace rig::transport::testing
