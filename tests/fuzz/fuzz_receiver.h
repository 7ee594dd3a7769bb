// The libFuzzer body shared by the framed links' receivers (quadlink, boardlink, telemetry,
// lockstep, all on the shared framing decoder): any bytes, in chunks the input chooses
// (first byte), with the line going idle after any chunk that starts with 0xFF and at the
// end. Each frame is either delivered to the handler or counted as an error; nothing crashes.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/common/bytes.h"

template <typename Receiver, typename Handler>
int fuzz_receiver(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  Handler sink;
  Receiver rx(sink);
  const size_t chunk = data[0] % 32 + 1;
  for (size_t off = 1; off < size; off += chunk) {
    const size_t n = size - off < chunk ? size - off : chunk;
    rx.push(icam::ByteView(data + off, n));
    if (data[off] == 0xFF) rx.line_idle();
  }
  rx.line_idle();
  return 0;
}
