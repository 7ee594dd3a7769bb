#include "rig/transport/reopening_link.h"

#include <poll.h>

#include "rig/transport/transport_error.h"

namespace rig::transport {

ReopeningLink::ReopeningLink(std::string name, Opener opener, const ReopenOptions& options)
    : name_(std::move(name)), opener_(std::move(opener)), options_(options) {
  inner_ = opener_();
  last_bit_rate_ = inner_->bit_rate();
  rig_sets_rate_ = inner_->rig_sets_bit_rate();
}

uint32_t ReopeningLink::bit_rate() const { return inner_ ? inner_->bit_rate() : last_bit_rate_; }

bool ReopeningLink::rig_sets_bit_rate() const {
  return inner_ ? inner_->rig_sets_bit_rate() : rig_sets_rate_;
}

void ReopeningLink::set_bit_rate(uint32_t bits_per_s) {
  if (!rig_sets_bit_rate()) {
    throw TransportError(ErrorKind::kBadSetting,
                         name_ + ": the bit rate of this line is set by its other end");
  }
  wanted_bit_rate_ = bits_per_s;
  if (!inner_) {
    last_bit_rate_ = bits_per_s;  // applied when the port comes back
    return;
  }
  try {
    inner_->set_bit_rate(bits_per_s);
    last_bit_rate_ = bits_per_s;
  } catch (const TransportError& e) {
    // A refused rate is the caller's (a setting the driver never takes): say so. Anything
    // else is the port failing: it vanished, and the rate is set again when it is back.
    if (e.kind() == ErrorKind::kBadSetting) throw;
    vanish(e.what());
    last_bit_rate_ = bits_per_s;
  }
}

void ReopeningLink::vanish(const std::string& why) {
  if (!inner_) return;
  try {
    last_bit_rate_ = inner_->bit_rate();
  } catch (const TransportError&) {
    // A port already gone may not say its rate any more: keep the one it had when opened.
  }
  inner_.reset();
  ++vanished_;
  last_error_ = why;
  attempt_clock_started_ = false;  // the first retry waits a whole period
  if (listener_) listener_(PortEvent::kVanished, name_, why);
}

std::size_t ReopeningLink::read_available(std::span<uint8_t> out) {
  if (!inner_) return 0;
  try {
    return inner_->read_available(out);
  } catch (const TransportError& e) {
    vanish(e.what());
    return 0;
  }
}

std::size_t ReopeningLink::write(std::span<const uint8_t> bytes) {
  if (!inner_) {
    bytes_lost_ += bytes.size();
    return bytes.size();
  }
  try {
    return inner_->write(bytes);
  } catch (const TransportError& e) {
    vanish(e.what());
    bytes_lost_ += bytes.size();
    return bytes.size();
  }
}

void ReopeningLink::maintain(double now_s) {
  if (inner_) {
    // A tty whose device went away reads 0 (EOF) rather than failing; only the poll flags
    // tell that apart from "nothing waiting".
    const int fd = inner_->fd();
    pollfd p{fd, POLLIN, 0};
    if (fd < 0) {
      vanish("the port closed");
    } else if (::poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
      vanish((p.revents & POLLHUP) ? "hang-up on the port" : "error on the port");
    }
    return;
  }
  if (!attempt_clock_started_) {
    attempt_clock_started_ = true;
    last_attempt_s_ = now_s;
    return;
  }
  if (now_s - last_attempt_s_ < options_.retry_period_s) return;
  last_attempt_s_ = now_s;
  ++attempts_;
  try {
    inner_ = opener_();
  } catch (const TransportError& e) {
    last_error_ = e.what();
    return;
  }
  rig_sets_rate_ = inner_->rig_sets_bit_rate();
  if (rig_sets_rate_ && wanted_bit_rate_ != 0) {
    // The opener opens at the rate first named; the twin behind it may have moved on.
    try {
      inner_->set_bit_rate(wanted_bit_rate_);
    } catch (const TransportError& e) {
      inner_.reset();
      last_error_ = e.what();
      return;
    }
  }
  ++reopened_;
  try {
    last_bit_rate_ = inner_->bit_rate();
  } catch (const TransportError&) {
  }
  if (listener_) listener_(PortEvent::kBack, name_, {});
}

}  // namespace rig::transport
