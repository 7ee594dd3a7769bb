// Byte-fed receiver of the quad link: frames (protocol/framing) -> typed messages -> Handler.
// Used by both ends: the vehicle (the rig's AR100B twin) and the ICAM's nav board.
// The receiver itself is the shared one (protocol/framing/receiver.h); this is the link's part.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/framing/decoder.h"
#include "protocol/framing/encoder.h"
#include "protocol/framing/receiver.h"
#include "protocol/quadlink/messages.h"

namespace icam::quadlink {

class Handler {
 public:
  virtual void on_heartbeat(const Heartbeat& /*m*/, uint8_t /*source*/) {}
  virtual void on_vehicle_state(const VehicleState& /*m*/) {}
  virtual void on_vehicle_status(const VehicleStatus& /*m*/) {}
  virtual void on_stick_command(const StickCommand& /*m*/) {}

 protected:
  ~Handler() = default;
};

struct ReceiverLink {
  using Handler = quadlink::Handler;
  static framing::DecoderConfig config() { return {kLink, kVersion, kMessages, kMessageCount}; }
  using Routes = framing::Routes<&Handler::on_heartbeat, &Handler::on_vehicle_state,
                                 &Handler::on_vehicle_status, &Handler::on_stick_command>;
};

using Receiver = framing::Receiver<ReceiverLink>;

inline framing::Encoder make_encoder(uint8_t source) { return framing::Encoder(kLink, kVersion, source); }

}  // namespace icam::quadlink

// Compiled once, in receiver.cpp.
extern template class icam::framing::Receiver<icam::quadlink::ReceiverLink>;
