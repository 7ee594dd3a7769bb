// Byte-fed receiver of the telemetry link: frames -> typed messages -> Handler. The ground
// station (rig/devices/ground_station) and the boards (for MapResendRequest) use it.
// The receiver itself is the shared one (protocol/framing/receiver.h); this is the link's part.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/framing/decoder.h"
#include "protocol/framing/encoder.h"
#include "protocol/framing/receiver.h"
#include "protocol/telemetry/messages.h"

namespace icam::telemetry {

class Handler {
 public:
  // source: kSourceSlamBoard or kSourceNavBoard (or kSourceGroundStation for requests).
  virtual void on_heartbeat(const Heartbeat& /*m*/, uint8_t /*source*/) {}
  virtual void on_pose(const Pose& /*m*/, uint8_t /*source*/) {}
  virtual void on_map_line(const MapLine& /*m*/) {}
  virtual void on_map_line_remove(const MapLineRemove& /*m*/) {}
  virtual void on_map_checksum(const MapChecksum& /*m*/) {}
  virtual void on_map_snapshot_begin(const MapSnapshotBegin& /*m*/) {}
  virtual void on_slam_stats(const SlamStats& /*m*/) {}
  virtual void on_controller_state(const ControllerState& /*m*/) {}
  virtual void on_mission_status(const MissionStatus& /*m*/) {}
  virtual void on_text_event(const TextEvent& /*m*/, uint8_t /*source*/) {}
  virtual void on_fault_counters(const FaultCounters& /*m*/, uint8_t /*source*/) {}
  virtual void on_map_resend_request(const MapResendRequest& /*m*/) {}

 protected:
  ~Handler() = default;
};

struct ReceiverLink {
  using Handler = telemetry::Handler;
  static framing::DecoderConfig config() { return {kLink, kVersion, kMessages, kMessageCount}; }
  using Routes =
      framing::Routes<&Handler::on_heartbeat, &Handler::on_pose, &Handler::on_map_line,
                      &Handler::on_map_line_remove, &Handler::on_map_checksum,
                      &Handler::on_map_snapshot_begin, &Handler::on_slam_stats,
                      &Handler::on_controller_state, &Handler::on_mission_status,
                      &Handler::on_text_event, &Handler::on_fault_counters,
                      &Handler::on_map_resend_request>;
};

using Receiver = framing::Receiver<ReceiverLink>;

inline framing::Encoder make_encoder(uint8_t source) { return framing::Encoder(kLink, kVersion, source); }

}  // namespace icam::telemetry

// Compiled once, in receiver.cpp.
extern template class icam::framing::Receiver<icam::telemetry::ReceiverLink>;
