#include "target/ports/host/udp_socket.h"

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

namespace icam::host {
namespace {

constexpr const char kPrefix[] = "udp:";
constexpr size_t kPrefixLength = sizeof kPrefix - 1;
constexpr size_t kMaxHostChars = 64;  // an IPv6 address in text is at most 45
constexpr unsigned long kMaxPort = 65535;

bool parse_port(const char* s, uint16_t* out) {
  char* end = nullptr;
  errno = 0;
  const unsigned long v = strtoul(s, &end, 10);
  if (errno != 0 || end == s || *end != '\0' || v == 0 || v > kMaxPort) return false;
  *out = static_cast<uint16_t>(v);
  return true;
}

}  // namespace

bool is_udp_path(const char* path) { return path != nullptr && strncmp(path, kPrefix, kPrefixLength) == 0; }

int open_udp(const char* path) {
  if (!is_udp_path(path)) {
    errno = EINVAL;
    return -1;
  }
  const char* rest = path + kPrefixLength;
  char host[kMaxHostChars] = "127.0.0.1";
  const char* port_text = rest;
  if (rest[0] == '[') {
    const char* close = strchr(rest, ']');
    if (close == nullptr || close[1] != ':' || static_cast<size_t>(close - rest - 1) >= kMaxHostChars) {
      errno = EINVAL;
      return -1;
    }
    memcpy(host, rest + 1, static_cast<size_t>(close - rest - 1));
    host[close - rest - 1] = '\0';
    port_text = close + 2;
  } else if (const char* colon = strrchr(rest, ':')) {
    const size_t n = static_cast<size_t>(colon - rest);
    if (n == 0 || n >= kMaxHostChars) {
      errno = EINVAL;
      return -1;
    }
    memcpy(host, rest, n);
    host[n] = '\0';
    port_text = colon + 1;
  }
  uint16_t port = 0;
  if (!parse_port(port_text, &port)) {
    errno = EINVAL;
    return -1;
  }
  sockaddr_storage addr{};
  socklen_t addr_len = 0;
  auto* v4 = reinterpret_cast<sockaddr_in*>(&addr);
  auto* v6 = reinterpret_cast<sockaddr_in6*>(&addr);
  if (inet_pton(AF_INET, host, &v4->sin_addr) == 1) {
    v4->sin_family = AF_INET;
    v4->sin_port = htons(port);
    addr_len = sizeof *v4;
  } else if (inet_pton(AF_INET6, host, &v6->sin6_addr) == 1) {
    v6->sin6_family = AF_INET6;
    v6->sin6_port = htons(port);
    addr_len = sizeof *v6;
  } else {
    errno = EINVAL;
    return -1;
  }
  const int fd = ::socket(addr.ss_family, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  // connect() on UDP only fixes the peer: write() sends a datagram to it, read() takes only
  // its datagrams. Nothing is sent yet, so the ground station may start after us.
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), addr_len) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    return -1;
  }
  return fd;
}

}  // namespace icam::host
