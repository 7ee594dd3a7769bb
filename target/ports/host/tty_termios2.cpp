#include "target/ports/host/tty_termios2.h"

#include <asm/ioctls.h>
#include <asm/termbits.h>

// <sys/ioctl.h> drags in the libc termios definitions that clash with <asm/termbits.h>.
extern "C" int ioctl(int fd, unsigned long request, ...);

namespace icam::host {

uint32_t termios2_output_rate(int fd) {
  struct termios2 t {};
  if (ioctl(fd, TCGETS2, &t) != 0) return 0;
  return static_cast<uint32_t>(t.c_ospeed);
}

bool termios2_set_rate(int fd, uint32_t bit_rate) {
  struct termios2 t {};
  if (ioctl(fd, TCGETS2, &t) != 0) return false;
  t.c_cflag &= ~static_cast<tcflag_t>(CBAUD | (CBAUD << IBSHIFT));
  t.c_cflag |= BOTHER | (BOTHER << IBSHIFT);
  t.c_ospeed = bit_rate;
  t.c_ispeed = bit_rate;
  return ioctl(fd, TCSETS2, &t) == 0;
}

}  // namespace icam::host
