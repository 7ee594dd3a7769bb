#include "rig/conform/device_server.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "rig/transport/transport_error.h"

namespace rig::conform {
namespace {

constexpr int kPollMs = 1;                // the device's own timing is far coarser than that
constexpr double kBitsPerByte = 10.0;     // 8N1
// An idle line may send this long's worth of bytes back to back: two poll periods, what
// the loop's own wake-up granularity needs. (64 bytes, as before, let the first 33 ms of a
// reply at 19200 bit/s arrive at once, measured with benchmarks/hokuyo_timing.)
constexpr double kIdleCreditS = 0.002;
constexpr auto kFlushTimeout = std::chrono::seconds(2);  // the old rate's bytes must go

void remember(std::deque<std::chrono::steady_clock::time_point>& times,
              std::chrono::steady_clock::time_point t) {
  times.push_back(t);
  if (times.size() > kLineTimesKept) times.pop_front();
}

}  // namespace

DeviceServer::DeviceServer(devices::SerialDevice& device, transport::PtyLink& link,
                           std::function<void(double)> before_advance)
    : device_(device), link_(link), pty_(&link), before_advance_(std::move(before_advance)) {}

DeviceServer::DeviceServer(devices::SerialDevice& device, transport::ByteLink& link,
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

std::optional<double> DeviceServer::reply_ms_after(std::chrono::steady_clock::time_point sent) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto in = std::lower_bound(reads_.begin(), reads_.end(), sent);
  if (in == reads_.end()) return std::nullopt;
  const auto out = std::lower_bound(writes_.begin(), writes_.end(), *in);
  if (out == writes_.end()) return std::nullopt;
  return std::chrono::duration<double, std::milli>(*out - *in).count();
}

void DeviceServer::flush_blocking(std::vector<uint8_t>& pending) {
  const auto deadline = std::chrono::steady_clock::now() + kFlushTimeout;
  size_t done = 0;
  while (done < pending.size()) {
    const size_t w = link_.write({pending.data() + done, pending.size() - done});
    if (w > 0) remember(writes_, std::chrono::steady_clock::now());
    done += w;
    stats_.bytes_to_client += w;
    if (w == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        stats_.bytes_lost_refused += pending.size() - done;
        break;
      }
      pollfd p{link_.fd(), POLLOUT, 0};
      ::poll(&p, 1, kPollMs);
    }
  }
  pending.clear();
}

void DeviceServer::sync_bit_rate(std::vector<uint8_t>& pending) {
  if (link_.rig_sets_bit_rate() && rate_ != 0 && device_.bit_rate() != rate_) {
    // A serial port is the device's UART: the device has switched (its reply left at the
    // old rate by its own clock), so the rest of what it sent goes first, then the port.
    flush_blocking(pending);
    link_.set_bit_rate(device_.bit_rate());
  }
  const uint32_t r = link_.bit_rate();
  if (r == rate_) return;
  if (rate_ != 0) ++stats_.rate_changes;
  rate_ = r;
  device_.board_bit_rate_changed(r);
  // On a pty the client changed its rate: the device garbled these for the old rate (or not
  // at all, at the right one); on a real line they would have been on the wire already or
  // reach the client's UART at its new rate as garbage. Kept, a backlog paced at a slower
  // new rate would feed the client seconds of stale garbage once it has found the right
  // rate. (A serial port has sent them above.)
  pending.clear();
}

void DeviceServer::loop() {
  std::vector<uint8_t> in(4096), out, pending;
  double credit_bytes = 0.0, last_t = 0.0;
  try {
    while (running_) {
      pollfd p{link_.fd(), POLLIN, 0};
      ::poll(&p, link_.fd() >= 0 ? 1 : 0, kPollMs);
      const double t = now_s();
      std::lock_guard<std::mutex> lock(mutex_);
      if (before_advance_) before_advance_(t);
      sync_bit_rate(pending);
      for (bool first = true;; first = false) {
        const size_t n = link_.read_available(in);
        if (n == 0) break;
        if (first) remember(reads_, std::chrono::steady_clock::now());
        stats_.bytes_from_client += n;
        if (tap_) tap_({in.data(), n}, t);
        device_.receive({in.data(), n}, t);
      }
      out.clear();
      device_.advance(t, out);
      // Before the rate is followed: the reply that made the device switch may be in `out`
      // (at 115200 it takes less than one pass of this loop) and must go at the old rate.
      pending.insert(pending.end(), out.begin(), out.end());
      sync_bit_rate(pending);
      // Nobody has the pty open: what the device sends is lost, and what the last client
      // left unread goes too (the rig holds the slave open, so it would wait there).
      const std::optional<int> clients = pty_ ? pty_->client_count() : std::nullopt;
      const bool has_client = !clients || *clients > 0;
      if (!has_client) {
        if (had_client_) pty_->discard_unread_output();
        stats_.bytes_lost_no_client += pending.size();
        pending.clear();
      } else if (!had_client_) {
        ++stats_.client_opens;
      }
      had_client_ = has_client;
      // Pace towards the client at the line's rate (10 bits a byte): a pty has no baud rate
      // of its own, and the device's idea of its busy UART must match what the client sees.
      credit_bytes += (t - last_t) * rate_ / kBitsPerByte;
      last_t = t;
      if (pending.empty())
        credit_bytes = std::min(credit_bytes, std::max(1.0, kIdleCreditS * rate_ / kBitsPerByte));
      const size_t allowed = std::min(pending.size(), static_cast<size_t>(credit_bytes));
      if (allowed > 0) {
        const size_t w = link_.write({pending.data(), allowed});
        if (w > 0) remember(writes_, std::chrono::steady_clock::now());
        stats_.bytes_to_client += w;
        // What the link refused is lost (the client stopped reading: an overrun), so that
        // neither a backlog nor the credit for it builds up.
        stats_.bytes_lost_refused += allowed - w;
        credit_bytes -= static_cast<double>(allowed);
        pending.erase(pending.begin(), pending.begin() + static_cast<long>(allowed));
      }
    }
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    failure_ = e.what();
    failed_ = true;
  }
}

}  // namespace rig::conform
