// One wire between a rig device (the Hokuyo twin, the AR100B twin, the ground station) and
// the board: the link (pty master or serial port), the pacing of both directions at the
// line's bit rate, the capture of every byte, and the byte counts lockstep needs.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "rig/devices/serial_device.h"
#include "rig/faults/wire_fault_hook.h"
#include "rig/transport/byte_link.h"
#include "rig/transport/capture.h"
#include "rig/transport/pacer.h"

namespace rig::sim {

struct WireStats {
  uint64_t bytes_to_board = 0;    // handed to the link (the board can read them)
  uint64_t bytes_from_board = 0;  // read from the link
};

class Wire {
 public:
  Wire(std::string name, transport::ByteLink& link, devices::SerialDevice& device,
       transport::Capture* capture, uint32_t capture_wire);

  const std::string& name() const { return name_; }
  devices::SerialDevice& device() { return device_; }
  transport::ByteLink& link() { return link_; }

  // Simulated time has reached t_s: bytes from the board that have arrived by then go to the
  // device, the device runs, and what it sends is queued on the line towards the board.
  void advance_device(double t_s);
  // Hands the bytes that have reached the board's end of the line by t_s to the link.
  // Returns false when the link refused some (its buffer is full); they stay queued.
  bool deliver_to_board(double t_s);
  // Reads what the board has written and queues it on the line towards the device, as sent
  // from sent_from_s on (the board's UART already paced it). Returns the number of bytes.
  std::size_t collect_from_board(double sent_from_s);
  // The two halves of collect_from_board, for a caller that knows how many bytes the board
  // has written (lockstep's Done counts them): one read of at most max_bytes (0 when none
  // is waiting: no second read to find the fd empty), and the end of the board's bytes for
  // this step (a delay fault releases what it holds). Same bytes, same order, fewer calls.
  std::size_t read_from_board(double sent_from_s, std::size_t max_bytes);
  void board_quiet(double sent_from_s);
  // Faults on this wire (rig/faults); nullptr: none.
  void set_fault_hook(faults::WireFaultHook* hook) { fault_hook_ = hook; }
  // The cable: while disconnected, nothing reaches the board (bytes due are lost, not
  // counted, so lockstep does not wait for them) and nothing is read from it. The link
  // itself is closed and reopened by whoever pulls the cable (PtyLink::close/reopen).
  void set_connected(bool connected);
  bool connected() const { return connected_; }
  // Re-reads the board side's bit rate (termios of the pty, the serial port's setting) and
  // tells the device if it changed.
  void refresh_board_bit_rate();

  const WireStats& stats() const { return stats_; }
  // When the last byte queued towards the board reaches it (the line is idle from then on).
  double to_board_idle_at_s() const { return to_board_.idle_at_s(); }
  uint64_t bytes_lost_unplugged() const { return bytes_lost_unplugged_; }
  bool link_broken() const { return link_broken_; }
  const std::string& link_error() const { return link_error_; }

 private:
  // A link whose rate the rig sets (a serial port) takes the device's new rate.
  void follow_device_bit_rate(double t_s);

  std::string name_;
  transport::ByteLink& link_;
  devices::SerialDevice& device_;
  transport::Capture* capture_;
  uint32_t capture_wire_;
  transport::Pacer to_board_;
  transport::Pacer from_board_;
  std::vector<uint8_t> scratch_;
  std::vector<double> scratch_times_;
  std::vector<uint8_t> pending_to_board_;  // arrived at the board end, not yet taken by the link
  uint32_t board_bit_rate_ = 0;
  WireStats stats_;
  faults::WireFaultHook* fault_hook_ = nullptr;
  std::vector<uint8_t> fault_scratch_;
  bool connected_ = true;
  uint64_t bytes_lost_unplugged_ = 0;
  bool link_broken_ = false;
  std::string link_error_;
};

}  // namespace rig::sim
