#include "target/ports/host/tty.h"

#include <errno.h>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include "target/ports/host/tty_termios2.h"

namespace icam::host {

namespace {
speed_t to_speed(uint32_t bit_rate) {
  switch (bit_rate) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    default: return 0;
  }
}
}  // namespace

bool set_tty_bit_rate(int fd, uint32_t bit_rate) {
  if (bit_rate == 0) return false;
  const speed_t speed = to_speed(bit_rate);
  // A rate without a classic code (250000, 750000: SCIP SS rates) goes through termios2.
  if (speed == 0) return termios2_set_rate(fd, bit_rate);
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) return false;
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  return tcsetattr(fd, TCSANOW, &tio) == 0;
}

int open_tty(const char* path, uint32_t bit_rate) {
  const int fd = ::open(path, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return -1;
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    return -1;
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  tcsetattr(fd, TCSANOW, &tio);
  if (!set_tty_bit_rate(fd, bit_rate)) {
    ::close(fd);
    errno = EINVAL;
    return -1;
  }
  return fd;
}

}  // namespace icam::host
