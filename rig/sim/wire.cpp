#include "rig/sim/wire.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <exception>

namespace rig::sim {

Wire::Wire(std::string name, transport::ByteLink& link, devices::SerialDevice& device,
           transport::Capture* capture, uint32_t capture_wire)
    : name_(std::move(name)),
      link_(link),
      device_(device),
      capture_(capture),
      capture_wire_(capture_wire),
      to_board_(device.bit_rate()),
      from_board_(device.bit_rate()) {}

void Wire::advance_device(double t_s) {
  scratch_.clear();
  scratch_times_.clear();
  if (from_board_.take_due(t_s, scratch_, &scratch_times_) > 0) {
    // Bytes arrive back to back within one call; the device sees the time of the last one.
    device_.receive(scratch_, scratch_times_.back());
  }
  scratch_.clear();
  device_.advance(t_s, scratch_);
  // The hook sees every step, also without bytes: a delay fault releases what it holds.
  if (fault_hook_) fault_hook_->to_board(scratch_, t_s);
  if (to_board_.bit_rate() != device_.bit_rate()) {
    if (link_.rig_sets_bit_rate()) {
      // The reply that made the twin switch is most likely among this step's bytes (a reply
      // at 115200 takes less than a step): they go at the old rate, before the port switches.
      if (!scratch_.empty()) to_board_.enqueue(scratch_, t_s);
      scratch_.clear();
      follow_device_bit_rate(t_s);
    }
    to_board_.set_bit_rate(device_.bit_rate());
  }
  if (!scratch_.empty()) to_board_.enqueue(scratch_, t_s);
}

void Wire::follow_device_bit_rate(double t_s) {
  // A serial port is the twin's own UART (on a pty the board's termios is the line's rate,
  // refresh_board_bit_rate): the twin has switched, its reply having left at the old rate
  // by its clock, so what is still queued at the old rate goes to the port first, the port
  // drains and takes the new rate, and the twin hears the board at it.
  deliver_to_board(std::max(t_s, to_board_.idle_at_s()));
  if (link_broken_) return;
  try {
    link_.set_bit_rate(device_.bit_rate());
  } catch (const std::exception& e) {
    link_broken_ = true;
    link_error_ = e.what();
    return;
  }
  refresh_board_bit_rate();
}

bool Wire::deliver_to_board(double t_s) {
  const std::size_t before = pending_to_board_.size();
  scratch_times_.clear();
  to_board_.take_due(t_s, pending_to_board_, &scratch_times_);
  if (!connected_) {
    // The cable is out: what reaches the plug goes nowhere.
    bytes_lost_unplugged_ += pending_to_board_.size();
    pending_to_board_.clear();
    return true;
  }
  if (capture_ && pending_to_board_.size() > before) {
    capture_->record(capture_wire_, transport::Direction::kRigToBoard,
                     std::span<const uint8_t>(pending_to_board_).subspan(before), scratch_times_);
  }
  if (pending_to_board_.empty() || link_broken_) return true;
  try {
    const std::size_t taken = link_.write(pending_to_board_);
    stats_.bytes_to_board += taken;
    pending_to_board_.erase(pending_to_board_.begin(),
                            pending_to_board_.begin() + static_cast<std::ptrdiff_t>(taken));
  } catch (const std::exception& e) {
    link_broken_ = true;
    link_error_ = e.what();
  }
  return pending_to_board_.empty();
}

void Wire::set_connected(bool connected) {
  if (!connected) {
    bytes_lost_unplugged_ += pending_to_board_.size();
    pending_to_board_.clear();
  }
  connected_ = connected;
}

std::size_t Wire::collect_from_board(double sent_from_s) {
  std::size_t total = 0;
  for (;;) {
    const std::size_t n = read_from_board(sent_from_s, SIZE_MAX);
    if (n == 0) break;
    total += n;
  }
  board_quiet(sent_from_s);
  return total;
}

std::size_t Wire::read_from_board(double sent_from_s, std::size_t max_bytes) {
  if (link_broken_ || !connected_ || max_bytes == 0) return 0;
  std::array<uint8_t, 4096> buffer{};
  const std::size_t want = std::min(max_bytes, buffer.size());
  try {
    const std::size_t n = link_.read_available(std::span<uint8_t>(buffer.data(), want));
    if (n == 0) return 0;
    stats_.bytes_from_board += n;
    std::span<const uint8_t> bytes(buffer.data(), n);
    if (fault_hook_) {
      fault_scratch_.assign(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n));
      fault_hook_->from_board(fault_scratch_, sent_from_s);
      bytes = fault_scratch_;
    }
    from_board_.enqueue(bytes, sent_from_s);
    if (capture_) {
      scratch_times_.assign(n, sent_from_s);
      for (std::size_t i = 0; i < n; ++i)
        scratch_times_[i] = sent_from_s + static_cast<double>(i) * from_board_.byte_time_s();
      capture_->record(capture_wire_, transport::Direction::kBoardToRig,
                       std::span<const uint8_t>(buffer.data(), n), scratch_times_);
    }
    return n;
  } catch (const std::exception& e) {
    link_broken_ = true;
    link_error_ = e.what();
    return 0;
  }
}

void Wire::board_quiet(double sent_from_s) {
  if (link_broken_ || !connected_ || !fault_hook_) return;
  // Let a delay fault release what it holds even when the board is quiet.
  fault_scratch_.clear();
  fault_hook_->from_board(fault_scratch_, sent_from_s);
  if (!fault_scratch_.empty()) from_board_.enqueue(fault_scratch_, sent_from_s);
}

void Wire::refresh_board_bit_rate() {
  uint32_t rate = 0;
  try {
    rate = link_.bit_rate();
  } catch (const std::exception&) {
    return;
  }
  if (rate != 0 && rate != board_bit_rate_) {
    board_bit_rate_ = rate;
    device_.board_bit_rate_changed(rate);
    from_board_.set_bit_rate(rate);
  }
}

}  // namespace rig::sim
