// termios2 (Linux), in its own translation unit: <asm/termbits.h> redefines struct termios,
// so it cannot share a file with <termios.h>. It sets rates the classic Bxxx codes lack,
// such as SCIP's SS rates 250000 and 750000 bit/s. Internal to the host port.
#pragma once
#include <stdint.h>

namespace icam::host::detail {

// Sets both directions of the tty to bit_rate through BOTHER; false (errno set) if refused.
bool termios2_set_rate(int fd, uint32_t bit_rate);

}  // namespace icam::host::detail
