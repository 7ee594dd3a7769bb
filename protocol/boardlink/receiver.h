// Byte-fed receiver of the board link: frames -> typed messages -> Handler. Both boards use it.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/boardlink/messages.h"
#include "protocol/framing/decoder.h"
#include "protocol/framing/encoder.h"

namespace icam::boardlink {

class Handler {
 public:
  virtual void on_heartbeat(const Heartbeat& /*m*/, uint8_t /*source*/) {}
  virtual void on_pose(const Pose& /*m*/) {}
  virtual void on_walls(const Walls& /*m*/) {}
  virtual void on_slam_state(const SlamState& /*m*/) {}
  virtual void on_nav_state(const NavState& /*m*/) {}
  virtual void on_slam_command(const SlamCommand& /*m*/) {}
  virtual void on_nav_faults(const NavFaults& /*m*/) {}

 protected:
  ~Handler() = default;
};

class Receiver final : private framing::FrameSink {
 public:
  explicit Receiver(Handler& handler);
  void push(uint8_t byte) { decoder_.push(byte, *this); }
  void push(ByteView bytes) { decoder_.push(bytes, *this); }
  void line_idle() { decoder_.line_idle(*this); }
  const framing::DecoderStats& frame_stats() const { return decoder_.stats(); }
  uint32_t bad_payloads() const { return bad_payloads_; }
  uint32_t messages() const { return messages_; }

 private:
  void on_frame(const framing::Frame& frame) override;
  framing::Decoder decoder_;
  Handler& handler_;
  uint32_t bad_payloads_ = 0;
  uint32_t messages_ = 0;
};

inline framing::Encoder make_encoder(uint8_t source) { return framing::Encoder(kLink, kVersion, source); }

}  // namespace icam::boardlink
