// Serves a rig twin (a SerialDevice: the Hokuyo, the AR100B) on a link in wall-clock time,
// on its own thread, for any client to connect to, disconnect and reconnect: what
// `benchrig hokuyo` runs and what the conform tests check against. Simulated time is the
// wall-clock time since start(). Bytes go to the client as soon as the device emits them,
// paced at the line's rate (the device itself models how long its UART is busy).
//
// The line's rate, two ways (transport::ByteLink::rig_sets_bit_rate):
// - a pty: the client sets it on its side; the server reads it from the pty's termios and
//   tells the device, which garbles bytes both ways while its own rate differs;
// - a serial port: the port is the device's own UART. When the device changes its rate
//   (SCIP SS, RS: after its reply has left at the old one), the server sends what is still
//   queued, lets the port drain and sets the port's rate to the device's; a client at
//   another rate gets garbage from the hardware, not from the device.
//
// Nobody listening: on a pty whose clients all closed it, what the device sends is lost (a
// UART with nobody at the other end), so a client that comes back is not fed a backlog.
// Bytes a link refuses (a client that stopped reading) are lost too, as in an overrun.
//
// Reply times at the device's side of the line (reply_ms_after): a client at the other end of
// a pty times a reply from its write to its read, and that includes the kernel's delivery both
// ways: each direction's bytes reach the reader only when a kernel worker has run the pty's
// flush (flush_to_ldisc on the events_unbound workqueue). On a loaded machine that worker
// waits for a CPU like any task: 227 ms once under six CPU hogs on the 2-core box (perf,
// workqueue and sched tracepoints), a 233 ms late reply at the client, 2.3 ms at the device.
// The server sees its own reads and writes, so it can tell what the device did.
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <thread>

#include "rig/devices/serial_device.h"
#include "rig/transport/byte_link.h"
#include "rig/transport/pty_link.h"

namespace rig::conform {

// What happened on the line since start(), for reports and tests.
struct DeviceServerStats {
  uint64_t bytes_to_client = 0;
  uint64_t bytes_from_client = 0;
  uint64_t bytes_lost_no_client = 0;  // sent while no client had the pty open
  uint64_t bytes_lost_refused = 0;    // the link's buffer was full
  uint64_t rate_changes = 0;          // the line's rate changed (either way of setting it)
  uint64_t client_opens = 0;          // the line went from no client to one (any link but a pty: once)
};

// How many of the latest reads and writes the server remembers for reply_ms_after(): a
// conformance suite asks right after each reply, so a few seconds' worth is plenty (the loop
// makes at most one read and one write a millisecond).
constexpr size_t kLineTimesKept = 8192;

class DeviceServer {
 public:
  // `before_advance(t_s)` runs on the server thread before each advance (e.g. set the
  // AR100B's sensors, keep a reopening port alive); may be empty.
  DeviceServer(devices::SerialDevice& device, transport::PtyLink& link,
               std::function<void(double)> before_advance = {});
  // Any other link: a serial port (possibly behind a transport::ReopeningLink), UDP.
  DeviceServer(devices::SerialDevice& device, transport::ByteLink& link,
               std::function<void(double)> before_advance = {});
  ~DeviceServer();
  void start();
  void stop();
  // Runs f with the device locked (inspection and fault changes from another thread).
  template <typename F>
  void with_device(F f) {
    std::lock_guard<std::mutex> lock(mutex_);
    f(device_);
  }
  bool failed() const { return failed_; }
  // Why the server stopped on its own (the link's error), empty while it has not.
  std::string failure() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return failure_;
  }
  DeviceServerStats stats() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stats_;
  }
  // Called on the server thread with every byte the client sent (before the device sees
  // it) and its time; set before start().
  void set_receive_tap(std::function<void(std::span<const uint8_t>, double)> tap) {
    tap_ = std::move(tap);
  }
  // ms from the first bytes the server read from the client at or after `sent` (steady
  // clock: the client's time just before it wrote its command) to the first bytes it then
  // wrote to the client: the device's reply time (its latency, its pacing, the server's
  // 1 ms loop), without the kernel's delivery to either side. nullopt while nothing was read
  // since `sent`, or nothing written since.
  std::optional<double> reply_ms_after(std::chrono::steady_clock::time_point sent) const;
  // The server's simulated time now (wall-clock seconds since start()).
  double now_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  void loop();
  // The link's rate to the device, and (serial port) the device's rate to the link.
  void sync_bit_rate(std::vector<uint8_t>& pending);
  void flush_blocking(std::vector<uint8_t>& pending);

  devices::SerialDevice& device_;
  transport::ByteLink& link_;
  transport::PtyLink* pty_ = nullptr;  // set when the link is a pty (client counting)
  std::function<void(double)> before_advance_;
  std::function<void(std::span<const uint8_t>, double)> tap_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  mutable std::mutex mutex_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> failed_{false};
  std::string failure_;
  DeviceServerStats stats_;
  // When the loop read from and wrote to the link (the latest kLineTimesKept each).
  std::deque<std::chrono::steady_clock::time_point> reads_, writes_;
  uint32_t rate_ = 0;  // the line's rate the device was last told
  bool had_client_ = false;
};

}  // namespace rig::conform
