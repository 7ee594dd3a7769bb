#include "rig/transport/pty_link.h"

#include <fcntl.h>
#include <sys/inotify.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "rig/transport/termios_rate.h"
#include "rig/transport/transport_error.h"

namespace rig::transport {
namespace {

std::string errno_text() { return std::strerror(errno); }

// Replaces a symlink left behind by an earlier run (which may have crashed) but never
// deletes a user's real file or directory.
void place_symlink(const std::filesystem::path& link, const std::string& target) {
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(link, ec);
  if (!ec && std::filesystem::exists(status)) {
    if (!std::filesystem::is_symlink(status)) {
      throw TransportError(ErrorKind::kBusy, "cannot place the pty link at " + link.string() +
                                                 ": a file that is not a symlink is there");
    }
    std::filesystem::remove(link, ec);
  }
  if (::symlink(target.c_str(), link.c_str()) != 0) {
    const ErrorKind kind = (errno == EACCES || errno == EPERM) ? ErrorKind::kPermission
                           : errno == ENOENT                   ? ErrorKind::kNotFound
                                                               : ErrorKind::kIo;
    throw TransportError(kind, "cannot create the pty link " + link.string() + " -> " + target +
                                   ": " + errno_text());
  }
}

}  // namespace

PtyLink::PtyLink(std::filesystem::path link_path, uint32_t initial_bit_rate)
    : link_path_(std::move(link_path)), initial_bit_rate_(initial_bit_rate) {
  open_pair();
}

PtyLink::~PtyLink() { close(); }

void PtyLink::open_pair() {
  master_fd_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (master_fd_ < 0) throw TransportError(ErrorKind::kIo, "posix_openpt: " + errno_text());
  try {
    if (::grantpt(master_fd_) != 0) throw TransportError(ErrorKind::kIo, "grantpt: " + errno_text());
    if (::unlockpt(master_fd_) != 0) {
      throw TransportError(ErrorKind::kIo, "unlockpt: " + errno_text());
    }
    char name[128];
    if (::ptsname_r(master_fd_, name, sizeof name) != 0) {
      throw TransportError(ErrorKind::kIo, "ptsname_r: " + errno_text());
    }
    slave_path_ = name;
    slave_fd_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slave_fd_ < 0) {
      throw TransportError(ErrorKind::kIo, "open " + slave_path_ + ": " + errno_text());
    }
    // Raw: no echo, no line discipline, no CR/LF mapping. SCIP and the binary links must
    // arrive byte for byte, and an echo would feed the firmware its own output back.
    termios t {};
    if (::tcgetattr(slave_fd_, &t) != 0) {
      throw TransportError(ErrorKind::kIo, "tcgetattr " + slave_path_ + ": " + errno_text());
    }
    ::cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    if (::tcsetattr(slave_fd_, TCSANOW, &t) != 0) {
      throw TransportError(ErrorKind::kIo, "tcsetattr " + slave_path_ + ": " + errno_text());
    }
    transport::set_bit_rate(slave_fd_, initial_bit_rate_);
    // Watched after the rig's own open, so only clients' opens and closes are counted.
    clients_open_ = 0;
    notify_fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (notify_fd_ >= 0 &&
        ::inotify_add_watch(notify_fd_, slave_path_.c_str(), IN_OPEN | IN_CLOSE) < 0) {
      ::close(notify_fd_);
      notify_fd_ = -1;
    }
    place_symlink(link_path_, slave_path_);
  } catch (...) {
    if (notify_fd_ >= 0) ::close(notify_fd_);
    notify_fd_ = -1;
    if (slave_fd_ >= 0) ::close(slave_fd_);
    ::close(master_fd_);
    slave_fd_ = master_fd_ = -1;
    slave_path_.clear();
    throw;
  }
}

void PtyLink::close() {
  if (master_fd_ < 0) return;
  // Remove the link only if it is still ours: another rig may have replaced it meanwhile.
  std::error_code ec;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(link_path_, ec)) &&
      std::filesystem::read_symlink(link_path_, ec) == slave_path_) {
    std::filesystem::remove(link_path_, ec);
  }
  if (notify_fd_ >= 0) ::close(notify_fd_);
  notify_fd_ = -1;
  ::close(slave_fd_);
  ::close(master_fd_);
  slave_fd_ = master_fd_ = -1;
  slave_path_.clear();
}

std::optional<int> PtyLink::client_count() {
  if (notify_fd_ < 0) return std::nullopt;
  alignas(inotify_event) char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(notify_fd_, buffer, sizeof buffer);
    if (n <= 0) break;  // EAGAIN: nothing new
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
      if (e->mask & IN_Q_OVERFLOW) {
        // Notices were lost: the count means nothing from here on.
        ::close(notify_fd_);
        notify_fd_ = -1;
        return std::nullopt;
      }
      if (e->mask & IN_OPEN) ++clients_open_;
      if (e->mask & IN_CLOSE) --clients_open_;
      at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
    }
  }
  return clients_open_ < 0 ? 0 : clients_open_;
}

void PtyLink::reopen() {
  close();
  open_pair();
}

void PtyLink::require_open(const char* what) const {
  if (master_fd_ < 0) {
    throw TransportError(ErrorKind::kClosed,
                         std::string(what) + " on closed pty " + link_path_.string());
  }
}

std::size_t PtyLink::read_available(std::span<uint8_t> out) {
  require_open("read");
  if (out.empty()) return 0;
  const ssize_t n = ::read(master_fd_, out.data(), out.size());
  if (n >= 0) return static_cast<std::size_t>(n);
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
  throw TransportError(ErrorKind::kIo, "read " + link_path_.string() + ": " + errno_text());
}

std::size_t PtyLink::write(std::span<const uint8_t> bytes) {
  require_open("write");
  if (bytes.empty()) return 0;
  const ssize_t n = ::write(master_fd_, bytes.data(), bytes.size());
  if (n >= 0) return static_cast<std::size_t>(n);
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
  throw TransportError(ErrorKind::kIo, "write " + link_path_.string() + ": " + errno_text());
}

uint32_t PtyLink::bit_rate() const {
  require_open("bit_rate");
  return read_bit_rate(slave_fd_);
}

void PtyLink::discard_unread_output() {
  require_open("discard");
  ::tcflush(slave_fd_, TCIFLUSH);
}

}  // namespace rig::transport
