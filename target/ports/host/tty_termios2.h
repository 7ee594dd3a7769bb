// termios2 (Linux), in its own translation unit: <asm/termbits.h> redefines struct termios,
// so it cannot share a file with <termios.h>. It reads and sets rates the classic Bxxx codes
// lack, such as SCIP's SS rates 250000 and 750000 bit/s. Its own small library
// (icam_host_termios2), used by the host port and by the rig's tty transport alike.
#pragma once
#include <stdint.h>

namespace icam::host {

// The output bit rate as termios2 reports it (a plain number), or 0 when the ioctl fails.
uint32_t termios2_output_rate(int fd);

// Sets both directions of the tty to bit_rate through BOTHER; false (errno set) if refused.
bool termios2_set_rate(int fd, uint32_t bit_rate);

}  // namespace icam::host
