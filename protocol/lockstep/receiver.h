// Byte-fed receiver of the lockstep clock: frames -> typed messages -> Handler. The rig's
// lockstep driver and the host port of the firmware both use it.
// The decoding is the shared receiver's (protocol/framing/receiver.h); this link adds one
// check of its own: lockstep time is monotonic.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/framing/decoder.h"
#include "protocol/framing/encoder.h"
#include "protocol/framing/receiver.h"
#include "protocol/lockstep/messages.h"

namespace icam::lockstep {

class Handler {
 public:
  virtual void on_hello(const Hello& /*m*/) {}
  virtual void on_run_until(const RunUntil& /*m*/) {}
  virtual void on_done(const Done& /*m*/) {}
  virtual void on_quit(const Quit& /*m*/) {}

 protected:
  ~Handler() = default;
};

struct ReceiverLink {
  using Handler = lockstep::Handler;
  static framing::DecoderConfig config() { return {kLink, kVersion, kMessages, kMessageCount}; }
  using Routes = framing::Routes<&Handler::on_hello, &Handler::on_run_until, &Handler::on_done,
                                 &Handler::on_quit>;
};

// The shared receiver, delivering to this one, which checks the time and passes each message
// on to the caller's handler.
class Receiver final : private Handler {
 public:
  explicit Receiver(Handler& handler) : handler_(handler), rx_(static_cast<Handler&>(*this)) {}
  void push(uint8_t byte) { rx_.push(byte); }
  void push(ByteView bytes) { rx_.push(bytes); }
  void line_idle() { rx_.line_idle(); }
  const framing::DecoderStats& frame_stats() const { return rx_.frame_stats(); }
  uint32_t bad_payloads() const { return rx_.bad_payloads(); }
  // RunUntil/Done whose t_us went backwards (lockstep time is monotonic): delivered anyway.
  uint32_t time_reversals() const { return time_reversals_; }
  uint32_t messages() const { return rx_.messages(); }

 private:
  void on_hello(const Hello& m) override { handler_.on_hello(m); }
  void on_run_until(const RunUntil& m) override;
  void on_done(const Done& m) override;
  void on_quit(const Quit& m) override { handler_.on_quit(m); }
  void note_time(uint64_t t_us);

  Handler& handler_;
  framing::Receiver<ReceiverLink> rx_;
  uint32_t time_reversals_ = 0;
  uint64_t last_t_us_ = 0;
  bool have_t_ = false;
};

inline framing::Encoder make_encoder(uint8_t source) { return framing::Encoder(kLink, kVersion, source); }

}  // namespace icam::lockstep

// Compiled once, in receiver.cpp.
extern template class icam::framing::Receiver<icam::lockstep::ReceiverLink>;
