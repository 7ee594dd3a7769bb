#include "rig/transport/termios_rate.h"

#include <termios.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "target/ports/host/tty_termios2.h"
#include "rig/transport/transport_error.h"

namespace rig::transport {
namespace {

// The classic codes; anything else goes through termios2.
constexpr std::pair<speed_t, uint32_t> kSpeedTable[] = {
    {B50, 50},           {B75, 75},           {B110, 110},         {B134, 134},
    {B150, 150},         {B200, 200},         {B300, 300},         {B600, 600},
    {B1200, 1200},       {B1800, 1800},       {B2400, 2400},       {B4800, 4800},
    {B9600, 9600},       {B19200, 19200},     {B38400, 38400},     {B57600, 57600},
    {B115200, 115200},   {B230400, 230400},   {B460800, 460800},   {B500000, 500000},
    {B576000, 576000},   {B921600, 921600},   {B1000000, 1000000}, {B1152000, 1152000},
    {B1500000, 1500000}, {B2000000, 2000000}, {B2500000, 2500000}, {B3000000, 3000000},
    {B3500000, 3500000}, {B4000000, 4000000},
};

std::string errno_text() { return std::strerror(errno); }

}  // namespace

std::optional<unsigned> speed_code_for(uint32_t bits_per_s) {
  for (const auto& [code, rate] : kSpeedTable) {
    if (rate == bits_per_s) return static_cast<unsigned>(code);
  }
  return std::nullopt;
}

std::optional<uint32_t> bits_per_s_for(unsigned speed_code) {
  for (const auto& [code, rate] : kSpeedTable) {
    if (static_cast<unsigned>(code) == speed_code) return rate;
  }
  return std::nullopt;
}

uint32_t read_bit_rate(int fd) {
  termios t {};
  if (tcgetattr(fd, &t) != 0) {
    throw TransportError(ErrorKind::kIo, "tcgetattr failed: " + errno_text());
  }
  if (auto rate = bits_per_s_for(static_cast<unsigned>(cfgetospeed(&t)))) return *rate;
  // BOTHER: the number lives only in termios2.
  if (uint32_t rate = icam::host::termios2_output_rate(fd); rate != 0) return rate;
  throw TransportError(ErrorKind::kIo, "tty speed code " + std::to_string(cfgetospeed(&t)) +
                                           " has no known bit rate");
}

void set_bit_rate(int fd, uint32_t bits_per_s) {
  if (auto code = speed_code_for(bits_per_s)) {
    termios t {};
    if (tcgetattr(fd, &t) != 0) {
      throw TransportError(ErrorKind::kIo, "tcgetattr failed: " + errno_text());
    }
    if (cfsetospeed(&t, static_cast<speed_t>(*code)) != 0 ||
        cfsetispeed(&t, static_cast<speed_t>(*code)) != 0 || tcsetattr(fd, TCSANOW, &t) != 0) {
      throw TransportError(ErrorKind::kBadSetting,
                           "bit rate " + std::to_string(bits_per_s) + " refused: " + errno_text());
    }
    return;
  }
  if (!icam::host::termios2_set_rate(fd, bits_per_s)) {
    throw TransportError(ErrorKind::kBadSetting,
                         "bit rate " + std::to_string(bits_per_s) + " refused: " + errno_text());
  }
}

}  // namespace rig::transport
