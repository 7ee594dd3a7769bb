// A port that may vanish and come back: a USB serial adapter unplugged and plugged in again,
// a board that resets its USB device. The rig must keep running (the mission goes on, the
// devices keep their state), count each loss, and open the port again when it is back.
//
// The link wraps whatever the opener makes (a SerialPortLink on the bench, a PtyLink in the
// tests): it never throws from read or write. A TransportError there, or a hang-up the
// kernel reports on the fd, marks the port gone: the inner link is closed, reads give 0 and
// writes are taken and lost (as on a cut line). maintain() tries the opener again, no more
// often than the retry period.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "rig/transport/byte_link.h"

namespace rig::transport {

// Parameter table of a reopening link.
struct ReopenOptions {
  double retry_period_s = 0.5;  // s, 0.01..60: between attempts to open a vanished port
};

// What happened to the port, for the run record.
enum class PortEvent { kVanished, kBack };

class ReopeningLink : public ByteLink {
 public:
  // Makes the inner link; throws TransportError when the port cannot be opened (yet).
  using Opener = std::function<std::unique_ptr<ByteLink>()>;
  // (event, the port's name, why: the error text for kVanished, empty for kBack)
  using Listener = std::function<void(PortEvent, const std::string&, const std::string&)>;

  // Opens the port now: the first open's TransportError propagates (a wrong name on the
  // command line is the user's error, not a vanished port).
  ReopeningLink(std::string name, Opener opener, const ReopenOptions& options = {});

  void set_listener(Listener listener) { listener_ = std::move(listener); }

  std::string name() const override { return name_; }
  std::size_t read_available(std::span<uint8_t> out) override;
  std::size_t write(std::span<const uint8_t> bytes) override;
  uint32_t bit_rate() const override;
  int fd() const override { return inner_ ? inner_->fd() : -1; }
  // As the inner link (a serial port: yes). A rate set while the port is gone, or before it
  // vanished, is set again on the port that comes back: the twin kept its rate meanwhile.
  bool rig_sets_bit_rate() const override;
  void set_bit_rate(uint32_t bits_per_s) override;

  // Checks the port (a hang-up on its fd) and, when it is gone and the retry period has
  // passed since the last attempt, tries to open it again. now_s: any monotonic clock.
  void maintain(double now_s);

  bool is_up() const { return inner_ != nullptr; }
  ByteLink* inner() { return inner_.get(); }
  uint64_t vanished_count() const { return vanished_; }
  uint64_t reopened_count() const { return reopened_; }
  uint64_t bytes_lost_while_down() const { return bytes_lost_; }
  uint64_t reopen_attempts() const { return attempts_; }
  const std::string& last_error() const { return last_error_; }

 private:
  void vanish(const std::string& why);

  std::string name_;
  Opener opener_;
  ReopenOptions options_;
  Listener listener_;
  std::unique_ptr<ByteLink> inner_;
  uint32_t last_bit_rate_ = 0;
  bool rig_sets_rate_ = false;       // what the inner link said when last open
  uint32_t wanted_bit_rate_ = 0;     // set_bit_rate's, 0: none asked (the opener's rate)
  double last_attempt_s_ = 0.0;
  bool attempt_clock_started_ = false;
  uint64_t vanished_ = 0, reopened_ = 0, bytes_lost_ = 0, attempts_ = 0;
  std::string last_error_;
};

}  // namespace rig::transport
