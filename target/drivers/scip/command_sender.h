// One command line on its way out through a non-blocking UART. write() may take only part of
// it (a full transmit ring); the rest goes out on later step()s, and the reply time-outs are
// measured from when the last byte was accepted, not from when the command was made.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/scip/command.h"
#include "target/hal/uart.h"

namespace icam::drivers {

class CommandSender {
 public:
  // The longest line we send (MD with 13 digits) plus a leading LF and the LF after it.
  static constexpr size_t kCapacity = scip::kMaxCommandLine + 2;

  // Replaces whatever is pending. If part of an earlier command already went out, an LF is
  // sent first so that the sensor ends that broken line instead of gluing this one to it.
  // Returns false when the command cannot be formatted.
  bool start(const scip::Command& cmd);
  // The empty line of the start-up sequence.
  void start_empty_line();
  // An empty line, then the command: after bytes sent at a wrong bit rate the sensor may
  // hold a partial line of garbage, which the LF ends so that the command stands alone.
  bool start_after_empty_line(const scip::Command& cmd);

  // Pushes pending bytes; true when the UART refused some of them this time.
  bool pump(hal::Uart& uart);
  bool done() const { return sent_ == size_; }

 private:
  void begin(bool broken_line);
  // Formats cmd after what begin() left; on failure the buffer is emptied (nothing to send).
  bool append(const scip::Command& cmd);

  uint8_t bytes_[kCapacity] = {};
  size_t size_ = 0;
  size_t sent_ = 0;
};

}  // namespace icam::drivers
