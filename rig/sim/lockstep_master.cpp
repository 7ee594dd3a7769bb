#include "rig/sim/lockstep_master.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace rig::sim {

LockstepMaster::LockstepMaster(int fd, std::vector<Wire*> wires,
                               std::vector<icam::lockstep::PortKind> kinds, LockstepOptions options)
    : fd_(fd),
      wires_(std::move(wires)),
      kinds_(std::move(kinds)),
      options_(options),
      rx_(static_cast<icam::lockstep::Handler&>(*this)),
      tx_(icam::lockstep::make_encoder(icam::lockstep::kSourceRig)),
      received_(wires_.size(), 0) {
  if (wires_.size() != kinds_.size() || wires_.empty() || wires_.size() > icam::lockstep::kMaxPorts)
    throw std::invalid_argument("LockstepMaster: 1..4 wires, one kind each");
  // A blocking socket with a receive time-out: waiting for Done is one recv per tick that
  // sleeps until the firmware answers (a poll and then a read would be two), and still
  // wakes every slice to drain the wires and check the reply time-out.
  int type = 0;
  socklen_t len = sizeof type;
  if (::getsockopt(fd_, SOL_SOCKET, SO_TYPE, &type, &len) != 0)
    throw std::invalid_argument("LockstepMaster: the clock channel must be a socket");
  timeval slice{};
  slice.tv_sec = kPollSliceMs / 1000;
  slice.tv_usec = (kPollSliceMs % 1000) * 1000;
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &slice, sizeof slice) != 0 ||
      ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &slice, sizeof slice) != 0)
    throw std::runtime_error(std::string("LockstepMaster: cannot set the clock channel's time-outs: ") + std::strerror(errno));
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags < 0 || ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK) != 0)
    throw std::runtime_error(std::string("LockstepMaster: cannot make the clock channel blocking: ") + std::strerror(errno));
}

void LockstepMaster::on_hello(const icam::lockstep::Hello& m) {
  if (m.role == icam::lockstep::Role::kFirmware) got_hello_ = true;
}
void LockstepMaster::on_done(const icam::lockstep::Done& m) {
  done_ = m;
  got_done_ = true;
}
void LockstepMaster::on_quit(const icam::lockstep::Quit&) { got_quit_ = true; }

template <typename M>
void LockstepMaster::send(const M& m) {
  uint8_t frame[icam::framing::kMaxFrame];
  const std::size_t n = tx_.encode(m, frame, sizeof frame);
  std::size_t off = 0;
  while (off < n) {
    const ssize_t w = ::write(fd_, frame + off, n - off);
    if (w > 0) {
      off += static_cast<std::size_t>(w);
    } else if (w < 0 && errno == EINTR) {
      continue;
    } else if (w < 0 && errno == EAGAIN) {
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 100);
    } else {
      throw std::runtime_error(std::string("lockstep: the firmware's clock channel is gone: ") + std::strerror(errno));
    }
  }
}

template <typename Pred>
void LockstepMaster::wait(Pred pred, const char* what, double tick_start_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.reply_timeout_ms);
  std::vector<pollfd> fds(wires_.size() + 1);
  uint8_t buf[512];
  for (;;) {
    // Drain everything that is already there before deciding.
    for (;;) {
      const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0) {
        rx_.push(icam::ByteView(buf, static_cast<std::size_t>(n)));
        continue;
      }
      if (n == 0) throw std::runtime_error(std::string("lockstep: the firmware closed the clock channel while the rig waited for ") + what);
      if (errno == EINTR) continue;
      break;
    }
    for (std::size_t i = 0; i < wires_.size(); ++i) received_[i] += wires_[i]->collect_from_board(tick_start_s);
    if (got_quit_) throw std::runtime_error(std::string("lockstep: the firmware quit while the rig waited for ") + what);
    if (pred()) return;
    if (std::chrono::steady_clock::now() > deadline)
      throw std::runtime_error(std::string("lockstep: no ") + what + " from the firmware within " +
                               std::to_string(options_.reply_timeout_ms) + " ms");
    fds[0] = {fd_, POLLIN, 0};
    for (std::size_t i = 0; i < wires_.size(); ++i) fds[i + 1] = {wires_[i]->link().fd(), POLLIN, 0};
    ::poll(fds.data(), fds.size(), 20);
  }
}

void LockstepMaster::handshake(uint64_t start_t_us) {
  icam::lockstep::Hello hello;
  hello.role = icam::lockstep::Role::kRig;
  hello.start_t_us = start_t_us;
  hello.port_count = static_cast<uint8_t>(kinds_.size());
  for (std::size_t i = 0; i < kinds_.size(); ++i) hello.ports[i] = kinds_[i];
  send(hello);
  wait([this] { return got_hello_; }, "Hello", 0.0);
}

void LockstepMaster::run_until(uint64_t t_us, double tick_start_s) {
  icam::lockstep::RunUntil run;
  run.t_us = t_us;
  run.written.count = static_cast<uint8_t>(wires_.size());
  for (std::size_t i = 0; i < wires_.size(); ++i) run.written.bytes[i] = wires_[i]->stats().bytes_to_board;
  got_done_ = false;
  send(run);
  // The tick's system calls are the lockstep's cost (docs/performance.md): one recv sleeps
  // until the firmware's Done (or a slice passes), then each wire is read for exactly the
  // bytes the Done counts. Every slice without an answer the wires are drained (a firmware
  // blocked on a full pty must be able to finish its tick) and the time-out is checked.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.reply_timeout_ms);
  auto check_deadline = [&] {
    if (std::chrono::steady_clock::now() > deadline)
      throw std::runtime_error("lockstep: no Done from the firmware within " + std::to_string(options_.reply_timeout_ms) +
                               " ms");
  };
  uint8_t buf[512];
  while (!got_done_) {
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n > 0) {
      rx_.push(icam::ByteView(buf, static_cast<std::size_t>(n)));
      if (got_quit_) throw std::runtime_error("lockstep: the firmware quit while the rig waited for Done");
      continue;
    }
    if (n == 0) throw std::runtime_error("lockstep: the firmware closed the clock channel while the rig waited for Done");
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK)
      throw std::runtime_error(std::string("lockstep: reading the clock channel: ") + std::strerror(errno));
    for (std::size_t i = 0; i < wires_.size(); ++i)
      while (const std::size_t got = wires_[i]->read_from_board(tick_start_s, SIZE_MAX)) received_[i] += got;
    check_deadline();
  }
  if (done_.t_us != t_us) throw std::runtime_error("lockstep: the firmware answered for another time");
  for (std::size_t i = 0; i < wires_.size(); ++i) {
    // ptys deliver asynchronously: a count not reached yet is waited for on that wire.
    while (received_[i] < done_.written.bytes[i]) {
      const std::size_t n = wires_[i]->read_from_board(tick_start_s, done_.written.bytes[i] - received_[i]);
      received_[i] += n;
      if (n > 0) continue;
      check_deadline();
      pollfd p{wires_[i]->link().fd(), POLLIN, 0};
      ::poll(&p, 1, kPollSliceMs);
    }
    wires_[i]->board_quiet(tick_start_s);
  }
  ++ticks_;
}

void LockstepMaster::quit(icam::lockstep::QuitReason reason) {
  icam::lockstep::Quit q;
  q.reason = reason;
  try {
    send(q);
  } catch (const std::exception&) {
    // the firmware is already gone; nothing to tell it
  }
}

}  // namespace rig::sim
