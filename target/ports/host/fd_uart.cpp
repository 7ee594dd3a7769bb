#include "target/ports/host/fd_uart.h"

#include <errno.h>
#include <poll.h>
#include <unistd.h>

#include "target/ports/host/tty.h"

namespace icam::host {

void FdUart::hang_up() {
  if (hung_up_) return;
  hung_up_ = true;
  ++hang_ups_;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool FdUart::try_reopen() {
  if (!hung_up_) return true;
  if (path_ == nullptr) return false;
  const int fd = open_tty(path_, params_.bit_rate);
  if (fd < 0) return false;
  fd_ = fd;
  hung_up_ = false;
  ++reopens_;
  return true;
}

void FdUart::attach(int fd, const FdUartParams& params) {
  fd_ = fd;
  params_ = params;
  if (params_.rx_capacity_bytes == 0 || params_.rx_capacity_bytes > kMaxRingBytes)
    params_.rx_capacity_bytes = kMaxRingBytes;
  if (params_.tx_capacity_bytes == 0 || params_.tx_capacity_bytes > kMaxRingBytes)
    params_.tx_capacity_bytes = kMaxRingBytes;
  if (params_.bit_rate == 0) params_.bit_rate = 115200;
  rx_head_ = rx_count_ = tx_head_ = tx_count_ = 0;
}

bool FdUart::set_bit_rate(uint32_t bit_rate_bps) {
  if (bit_rate_bps == 0) return false;
  if (fd_ >= 0 && !set_tty_bit_rate(fd_, bit_rate_bps)) return false;
  params_.bit_rate = bit_rate_bps;
  return true;
}

size_t FdUart::read(uint8_t* out, size_t max_bytes) {
  size_t n = 0;
  while (n < max_bytes && rx_count_ > 0) {
    out[n++] = rx_[rx_head_];
    rx_head_ = (rx_head_ + 1) % params_.rx_capacity_bytes;
    --rx_count_;
  }
  return n;
}

size_t FdUart::write(const uint8_t* data, size_t size) {
  size_t n = 0;
  while (n < size && tx_count_ < params_.tx_capacity_bytes) {
    tx_[(tx_head_ + tx_count_) % params_.tx_capacity_bytes] = data[n++];
    ++tx_count_;
  }
  tx_overruns_ += static_cast<uint32_t>(size - n);
  return n;
}

long FdUart::pump_rx(uint64_t until_total) {
  if (fd_ < 0) return -1;
  long taken = 0;
  uint8_t chunk[512];
  for (;;) {
    if (bytes_read_total_ >= until_total) return taken;
    const uint64_t left = until_total - bytes_read_total_;
    const size_t want = left < sizeof chunk ? static_cast<size_t>(left) : sizeof chunk;
    ssize_t got = ::read(fd_, chunk, want);
    if (got > 0) {
      for (ssize_t i = 0; i < got; ++i) {
        if (rx_count_ < params_.rx_capacity_bytes) {
          rx_[(rx_head_ + rx_count_) % params_.rx_capacity_bytes] = chunk[i];
          ++rx_count_;
        } else {
          ++rx_overruns_;  // a board's ring would drop it the same way
        }
      }
      taken += got;
      bytes_read_total_ += static_cast<uint64_t>(got);
      continue;
    }
    if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return taken;
    if (got < 0 && errno == EINTR) continue;
    // A connected UDP socket (the telemetry over a WLAN module) reports an earlier datagram
    // the peer's host refused here: the ground station is not listening (yet), not a hang-up.
    if (got < 0 && errno == ECONNREFUSED) return taken;
    if (got == 0) {
      // A raw tty with VMIN 0 reads 0 both when nothing is waiting and after a hang-up;
      // only poll's POLLHUP tells them apart.
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 0) >= 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) == 0) return taken;
    }
    if (taken > 0) return taken;
    hang_up();  // EOF or error: the rig closed its side (a cable pull)
    return -1;
  }
}

bool FdUart::pump_tx(uint64_t now_us, bool block) {
  if (fd_ < 0 && !hung_up_) return false;
  // The line carries bit_rate/10 bytes per second. Bytes queued since the last pump started
  // no earlier than that pump; a byte reaches the fd once the line has finished sending it.
  const uint64_t byte_time_us = 10'000'000ull / params_.bit_rate;
  const uint64_t start_us = line_free_at_us_ > last_pump_us_ ? line_free_at_us_ : last_pump_us_;
  last_pump_us_ = now_us;
  size_t due = 0;
  if (now_us > start_us) {
    const uint64_t fit = (now_us - start_us) / (byte_time_us ? byte_time_us : 1);
    due = fit < tx_count_ ? static_cast<size_t>(fit) : tx_count_;
  }
  size_t sent = 0;
  while (sent < due) {
    const size_t first = (tx_head_ + sent) % params_.tx_capacity_bytes;
    size_t run = due - sent;
    if (first + run > params_.tx_capacity_bytes) run = params_.tx_capacity_bytes - first;
    const ssize_t w = ::write(fd_, tx_ + first, run);
    if (w > 0) {
      sent += static_cast<size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno == ECONNREFUSED) {
      // UDP: nobody listened to an earlier datagram; the kernel reports it on this write,
      // which sends nothing. The bytes are lost, as on air, and the line moves on.
      sent += run;
      continue;
    }
    if (hung_up_ || (w < 0 && (errno == EIO || errno == EPIPE))) {
      // The line is cut: the rest of what is due goes nowhere and is not counted.
      if (!hung_up_) hang_up();
      tx_lost_bytes_ += due - sent;
      tx_head_ = (tx_head_ + due) % params_.tx_capacity_bytes;
      tx_count_ -= due;
      bytes_written_total_ += sent;
      line_free_at_us_ = start_us + due * byte_time_us;
      return true;
    }
    if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (!block) break;
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 100);
      continue;
    }
    return false;
  }
  tx_head_ = (tx_head_ + sent) % params_.tx_capacity_bytes;
  tx_count_ -= sent;
  bytes_written_total_ += sent;
  line_free_at_us_ = start_us + sent * byte_time_us;
  return true;
}

}  // namespace icam::host
