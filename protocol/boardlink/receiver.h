// Byte-fed receiver of the board link: frames -> typed messages -> Handler. Both boards use it.
// The receiver itself is the shared one (protocol/framing/receiver.h); this is the link's part.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/boardlink/messages.h"
#include "protocol/framing/decoder.h"
#include "protocol/framing/encoder.h"
#include "protocol/framing/receiver.h"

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

struct ReceiverLink {
  using Handler = boardlink::Handler;
  static framing::DecoderConfig config() { return {kLink, kVersion, kMessages, kMessageCount}; }
  using Routes = framing::Routes<&Handler::on_heartbeat, &Handler::on_pose, &Handler::on_walls,
                                 &Handler::on_slam_state, &Handler::on_nav_state,
                                 &Handler::on_slam_command, &Handler::on_nav_faults>;
};

using Receiver = framing::Receiver<ReceiverLink>;

inline framing::Encoder make_encoder(uint8_t source) { return framing::Encoder(kLink, kVersion, source); }

}  // namespace icam::boardlink

// Compiled once, in receiver.cpp.
extern template class icam::framing::Receiver<icam::boardlink::ReceiverLink>;
