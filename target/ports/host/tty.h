// Opening a tty (a pty slave from the rig, or a real serial port) the way a board's UART is:
// raw 8N1 at a bit rate, non-blocking. The bit rate matters on ptys too: the rig's device
// reads it from termios and garbles bytes when it does not match its own.
#pragma once
#include <stdint.h>

namespace icam::host {

// Returns the fd, or -1 with errno set. bit_rate must be one the tty driver accepts.
int open_tty(const char* path, uint32_t bit_rate);
// Changes the bit rate of an open tty (a SCIP bit-rate search, SS): a classic Bxxx code when
// there is one, termios2's plain number otherwise. Returns false when the driver refuses.
bool set_tty_bit_rate(int fd, uint32_t bit_rate);

}  // namespace icam::host
