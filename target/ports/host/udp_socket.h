// The telemetry over a WLAN module, for a host build: instead of a serial bridge on a tty,
// a UDP socket connected to the ground station's address, so that each write is one datagram
// (the bytes the module would have forwarded) and read takes the datagrams the ground
// station sends back. Numeric addresses only (no resolver on a board either).
#pragma once
#include <stdint.h>

namespace icam::host {

// True when path names a UDP endpoint ("udp:HOST:PORT", "udp:[V6]:PORT").
bool is_udp_path(const char* path);

// Opens a non-blocking UDP socket connected to "udp:HOST:PORT" (HOST defaults to 127.0.0.1
// for "udp:PORT"). Returns the fd, or -1 with errno set (EINVAL for text that is not
// udp:[HOST:]PORT with a numeric host and a port 1..65535).
int open_udp(const char* path);

}  // namespace icam::host
