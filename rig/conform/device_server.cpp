#include "rig/conform/device_server.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace rig::conform {

DeviceServer::DeviceServer(devices::SerialDevice& device, transport::PtyLink& link,
                           std::function<void(double)> before_advance)
    : device_(device), link_(link), before_advance_(std::move(before_advance)) {}

DeviceServer::~DeviceServer() { stop(); }

void DeviceServer::start() {
  if (running_) return;
  running_ = true;
  t0_ = std::chrono::steady_clock::now();
  thread_ = std::thread([this] { loop(); });
}

void DeviceServer::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void DeviceServer::loop() {
  std::vector<uint8_t> in(4096), out, pending;
  uint32_t rate = 0;
  double credit_bytes = 0.0, last_t = 0.0;
  try {
    while (running_) {
      pollfd p{link_.fd(), POLLIN, 0};
      ::poll(&p, 1, 1);  // 1 ms: the device's own timing is far coarser than that
      const double t = now_s();
      std::lock_guard<std::mutex> lock(mutex_);
      const uint32_t r = link_.bit_rate();
      if (r != rate) {
        rate = r;
        device_.board_bit_rate_changed(r);
        // The device garbled these for the old rate (or not at all, at the right one); on a
        // real line they would have been on the wire already or reach the client's UART
        // at its new rate as garbage. Kept, a backlog paced at a slower new rate would feed
        // the client seconds of stale garbage once it has found the right rate.
        pending.clear();
      }
      for (;;) {
        const size_t n = link_.read_available(in);
        if (n == 0) break;
        if (tap_) tap_({in.data(), n}, t);
        device_.receive({in.data(), n}, t);
      }
      if (before_advance_) before_advance_(t);
      out.clear();
      device_.advance(t, out);
      pending.insert(pending.end(), out.begin(), out.end());
      // Pace towards the client at the line's rate (10 bits a byte): a pty has no baud rate
      // of its own, and the device's idea of its busy UART must match what the client sees.
      credit_bytes += (t - last_t) * rate / 10.0;
      last_t = t;
      if (pending.empty()) credit_bytes = std::min(credit_bytes, 64.0);
      const size_t allowed = std::min(pending.size(), static_cast<size_t>(credit_bytes));
      if (allowed > 0) {
        const size_t w = link_.write({pending.data(), allowed});
        credit_bytes -= static_cast<double>(w);
        pending.erase(pending.begin(), pending.begin() + static_cast<long>(w));
      }
    }
  } catch (const std::exception&) {
    failed_ = true;
  }
}

}  // namespace rig::conform
