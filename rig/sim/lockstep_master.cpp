#include "rig/sim/lockstep_master.h"

#include <poll.h>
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
      const ssize_t n = ::read(fd_, buf, sizeof buf);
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

bool LockstepMaster::read_clock() {
  uint8_t buf[512];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      rx_.push(icam::ByteView(buf, static_cast<std::size_t>(n)));
      // A short read took all the socket held: no second read to be told it is empty.
      if (static_cast<std::size_t>(n) < sizeof buf) return true;
      continue;
    }
    if (n == 0) return false;
    if (errno == EINTR) continue;
    return true;
  }
}

void LockstepMaster::run_until(uint64_t t_us, double tick_start_s) {
  icam::lockstep::RunUntil run;
  run.t_us = t_us;
  run.written.count = static_cast<uint8_t>(wires_.size());
  for (std::size_t i = 0; i < wires_.size(); ++i) run.written.bytes[i] = wires_[i]->stats().bytes_to_board;
  got_done_ = false;
  send(run);
  // The tick's system calls are the lockstep's cost (docs/performance.md): sleep in one poll
  // until the firmware answers, read its Done, then read from each wire exactly the bytes
  // it counts. A wire's bytes that come before the Done are read as they come (a firmware
  // blocked on a full pty must be drained to finish its tick).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.reply_timeout_ms);
  auto check_deadline = [&] {
    if (std::chrono::steady_clock::now() > deadline)
      throw std::runtime_error("lockstep: no Done from the firmware within " + std::to_string(options_.reply_timeout_ms) +
                               " ms");
  };
  pollfds_.resize(wires_.size() + 1);
  while (!got_done_) {
    pollfds_[0] = {fd_, POLLIN, 0};
    for (std::size_t i = 0; i < wires_.size(); ++i) pollfds_[i + 1] = {wires_[i]->link().fd(), POLLIN, 0};
    const int ready = ::poll(pollfds_.data(), pollfds_.size(), kPollSliceMs);
    if (ready > 0 && (pollfds_[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      if (!read_clock()) throw std::runtime_error("lockstep: the firmware closed the clock channel while the rig waited for Done");
      if (got_quit_) throw std::runtime_error("lockstep: the firmware quit while the rig waited for Done");
    }
    if (got_done_) break;
    for (std::size_t i = 0; i < wires_.size(); ++i)
      if (ready > 0 && (pollfds_[i + 1].revents & POLLIN) != 0)
        received_[i] += wires_[i]->read_from_board(tick_start_s, SIZE_MAX);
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
