// hal::Uart over a tty file descriptor (a pty from the rig, or a real serial port; or a
// connected UDP socket for the telemetry over a WLAN module, udp_socket.h), with the
// board's finite buffers: a receive ring that overruns when the application does not read in
// time, and a transmit ring that drains at the line's bit rate as the clock advances. So the
// host build sees the same back-pressure a board's UART gives it.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "target/hal/uart.h"

namespace icam::host {

struct FdUartParams {
  uint32_t bit_rate = 115200;      // bits/s, 8N1: bit_rate / 10 bytes per second
  uint16_t rx_capacity_bytes = 4096;  // the board's receive ring (max 8192)
  uint16_t tx_capacity_bytes = 4096;  // the board's transmit ring (max 8192)
};

class FdUart final : public hal::Uart {
 public:
  static constexpr size_t kMaxRingBytes = 8192;

  FdUart() = default;
  // Takes an open, non-blocking fd (not owned).
  void attach(int fd, const FdUartParams& params);
  // The tty's path (kept, not copied: argv lives as long as the process), so that after a
  // hang-up (the rig pulled the cable: it closed its side) the port can be opened again.
  void set_path(const char* path) { path_ = path; }
  int fd() const { return fd_; }
  // The fd hung up (EOF, EIO): the port is closed until try_reopen() succeeds. Bytes due to
  // be sent meanwhile are lost, as on a cut line, and not counted as written.
  bool hung_up() const { return hung_up_; }
  // Opens the path again (the rig's new pty behind the same symlink). True when open.
  bool try_reopen();
  uint32_t hang_ups() const { return hang_ups_; }
  uint32_t reopens() const { return reopens_; }
  uint64_t tx_lost_bytes() const { return tx_lost_bytes_; }

  // hal::Uart
  size_t read(uint8_t* out, size_t max_bytes) override;
  size_t write(const uint8_t* data, size_t size) override;
  size_t tx_free() const override { return params_.tx_capacity_bytes - tx_count_; }
  uint32_t rx_overruns() const override { return rx_overruns_; }
  uint32_t tx_overruns() const override { return tx_overruns_; }
  // Sets the tty's termios speed (the rig's twin reads it from the pty to tell a wrong rate)
  // and paces the transmit ring at the new rate. Kept across a hang-up: the port is reopened
  // at the rate last set. While hung up only the kept rate changes.
  bool set_bit_rate(uint32_t bit_rate_bps) override;
  uint32_t bit_rate() const { return params_.bit_rate; }

  // Moves bytes waiting on the fd into the receive ring (counting overruns when it is full).
  // Returns the number of bytes taken off the fd; -1 when the fd reported an error or hang-up.
  // until_total: stop as soon as bytes_read_total() reaches it (lockstep knows how many the
  // rig wrote: no read to find the fd empty, which costs a read and a poll on a tty).
  long pump_rx(uint64_t until_total = UINT64_MAX);
  // Sends to the fd the bytes the line would have carried by now_us, blocking until the
  // kernel has taken them (lockstep needs every counted byte out before "done").
  // Returns false on a write error.
  bool pump_tx(uint64_t now_us, bool block);

  uint64_t bytes_read_total() const { return bytes_read_total_; }
  uint64_t bytes_written_total() const { return bytes_written_total_; }
  size_t tx_pending() const { return tx_count_; }

 private:
  int fd_ = -1;
  const char* path_ = nullptr;
  bool hung_up_ = false;
  uint32_t hang_ups_ = 0, reopens_ = 0;
  uint64_t tx_lost_bytes_ = 0;
  void hang_up();
  FdUartParams params_{};
  uint8_t rx_[kMaxRingBytes] = {};
  uint8_t tx_[kMaxRingBytes] = {};
  size_t rx_head_ = 0, rx_count_ = 0;
  size_t tx_head_ = 0, tx_count_ = 0;
  uint32_t rx_overruns_ = 0, tx_overruns_ = 0;
  uint64_t bytes_read_total_ = 0, bytes_written_total_ = 0;
  uint64_t line_free_at_us_ = 0;  // when the line has finished sending what was given to it
  uint64_t last_pump_us_ = 0;     // bytes queued after this were queued no earlier
};

}  // namespace icam::host
