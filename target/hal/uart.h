// The only serial interface the firmware sees. Non-blocking both ways: a board's UART driver
// (ring buffers filled by interrupts) and the host port (a tty file descriptor) implement it.
#pragma once
#include <stddef.h>
#include <stdint.h>

namespace icam::hal {

class Uart {
 public:
  // Copies up to max_bytes received bytes into out; returns how many (0 when none waiting).
  virtual size_t read(uint8_t* out, size_t max_bytes) = 0;
  // Queues up to size bytes for sending; returns how many were accepted (the rest did not fit).
  virtual size_t write(const uint8_t* data, size_t size) = 0;
  // Room left in the transmit buffer, so a sender can keep frames whole (write a frame only
  // when it fits). A UART that cannot tell says "unbounded".
  virtual size_t tx_free() const { return static_cast<size_t>(-1); }
  // Bytes lost because the receive buffer was full, since start-up.
  virtual uint32_t rx_overruns() const = 0;
  // Bytes refused by write() because the transmit buffer was full, since start-up.
  virtual uint32_t tx_overruns() const = 0;
  // Sets the line's bit rate (bits/s, both directions, 8N1 stays). A SCIP client needs it to
  // find an RS-232 sensor that is not at the configured rate and to follow it after SS.
  // Takes effect at once: bytes still queued go out at the new rate, a byte being received
  // at that moment is garbled (as on any UART, so callers switch between exchanges). Returns
  // false, leaving the rate as it was, when the port cannot run at that rate. A link without
  // a bit rate (in-memory pipes, USB CDC) accepts any rate and ignores it.
  virtual bool set_bit_rate(uint32_t bit_rate_bps) = 0;

 protected:
  ~Uart() = default;
};

}  // namespace icam::hal
