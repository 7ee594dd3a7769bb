// The narrow interface every wire end implements (pty master, serial port, UDP socket), so
// the simulation loop, the pacer and the capture do not care which kind of cable it is.
// Every call is non-blocking: the loop polls fd() and never waits inside a link.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "rig/transport/transport_error.h"

namespace rig::transport {

class ByteLink {
 public:
  virtual ~ByteLink() = default;

  // What the user called this end (the pty symlink, the serial port name, the UDP address).
  virtual std::string name() const = 0;

  // Copies the bytes that have arrived (up to out.size()) into out; returns how many.
  // 0 means nothing is waiting now. Once fd() polls readable, call it until it returns 0:
  // a link may hold bytes of its own (the rest of a UDP datagram) that poll cannot see.
  // Throws TransportError on a broken link.
  virtual std::size_t read_available(std::span<uint8_t> out) = 0;

  // Hands bytes to the operating system; returns how many it took (may be fewer than given
  // when its buffer is full: the caller keeps the rest). Throws TransportError when broken.
  virtual std::size_t write(std::span<const uint8_t> bytes) = 0;

  // The bit rate of the line in bits/s: for a pty the rate the client set on its side, for a
  // serial port the configured rate, for UDP the rate of the serial line it stands for.
  virtual uint32_t bit_rate() const = 0;

  // A file descriptor to poll for readability, or -1 when the link is closed.
  virtual int fd() const = 0;

  // Who sets the line's rate. A pty has none of its own: its client sets it on its side and
  // bit_rate() reads it, and a twin whose rate differs garbles the bytes itself. UDP has none
  // either. A serial port is the rig's own UART: the twin's rate is the port's, so when the
  // twin changes it (SCIP SS, RS) the rig sets the port's, and a client at another rate gets
  // garbage from the hardware.
  virtual bool rig_sets_bit_rate() const { return false; }

  // Where rig_sets_bit_rate(): lets the bytes already written leave at the old rate, then
  // switches (so a reply still goes at the rate it was asked at). Throws TransportError:
  // kBadSetting where the rig does not set the rate or the driver refuses this one.
  virtual void set_bit_rate(uint32_t /*bits_per_s*/) {
    throw TransportError(ErrorKind::kBadSetting,
                         name() + ": the bit rate of this line is set by its other end");
  }
};

}  // namespace rig::transport
