// The ground station's end of the telemetry link (protocol/telemetry/README.md) as a serial
// device: it rebuilds the SLAM board's map from the line additions, updates and removals,
// checks it against the board's periodic map checksum, asks for a snapshot when the two
// differ or a change was lost, and keeps the pose track, statistics, controller and mission
// state, text events and fault counters for the report. It counts every error it sees.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/framing/encoder.h"
#include "protocol/telemetry/map_line.h"
#include "protocol/telemetry/messages.h"
#include "protocol/telemetry/receiver.h"
#include "rig/devices/serial_device.h"

namespace rig::devices::ground_station {

namespace tl = icam::telemetry;

struct GroundStationOptions {
  uint32_t bit_rate = tl::kBitRate;
  double line_idle_s = 0.01;        // > the longest frame (106 B) at 115200 8N1: 9.2 ms
  double resend_holdoff_s = 2.0;    // at most one MapResendRequest per this interval
  double heartbeat_period_s = 1.0;  // the ground station's own heartbeat (0: none)
  bool request_map_at_start = false;  // ask for a snapshot at t = 0 (joining a running board)
};

struct PoseSample {
  double received_s = 0.0;
  uint8_t source = 0;
  uint32_t stamp_ms = 0;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0, altitude_m = 0.0;
  uint8_t quality = 0;
};

struct TextLine {
  double received_s = 0.0;
  uint8_t source = 0;
  uint32_t stamp_ms = 0;
  tl::Severity severity = tl::Severity::kInfo;
  std::string text;
};

// One comparison of the rebuilt map with a board checksum.
struct MapCheck {
  double received_s = 0.0;
  uint32_t board_revision = 0, our_revision = 0;
  uint16_t board_lines = 0, our_lines = 0;
  uint32_t board_crc = 0, our_crc = 0;
  bool matched = false;
};

struct GroundStationCounters {
  uint32_t map_adds = 0, map_updates = 0, map_removes = 0, snapshot_lines = 0;
  uint32_t add_existing = 0;     // add for an id we hold
  uint32_t update_missing = 0;   // update for an id we do not hold
  uint32_t remove_missing = 0;   // remove for an id we do not hold
  uint32_t revision_gaps = 0;    // a change (or several) was lost
  uint32_t checksum_matches = 0, checksum_mismatches = 0;
  uint32_t checksum_stale = 0;   // checksum for an older revision than ours
  uint32_t snapshots_started = 0, snapshots_completed = 0;
  uint32_t snapshots_incomplete = 0;  // ended before all its lines came (lost, or abandoned by the board)
  uint32_t checksums_during_snapshot = 0;  // not compared: the map is still being sent
  uint32_t snapshot_strays = 0;  // snapshot lines outside a snapshot or of another revision
  uint32_t resend_requests_sent = 0;
  uint32_t board_resend_requests = 0;  // MapResendRequest seen on this line (another station?)
  // Map-level errors (the frame-level ones are in link_stats()). An incomplete snapshot is
  // not one by itself: a board may abandon a snapshot when its map changes under it; lost
  // snapshot lines show up as a mismatch or a gap at the next checksum.
  uint32_t map_errors() const {
    return add_existing + update_missing + remove_missing + revision_gaps + checksum_mismatches + snapshot_strays;
  }
};

class GroundStation final : public SerialDevice {
 public:
  explicit GroundStation(const GroundStationOptions& options = {});

  std::string_view name() const override { return "ground_station"; }
  void receive(std::span<const uint8_t> bytes, double t_s) override;
  void advance(double t_s, std::vector<uint8_t>& out) override;
  uint32_t bit_rate() const override { return options_.bit_rate; }

  // The rebuilt map, by id, and its revision and checksum (protocol/telemetry map_crc32).
  const std::map<uint16_t, tl::MapLineData>& map() const { return map_; }
  uint32_t map_revision() const { return revision_; }
  uint32_t map_crc32() const;
  // True when the last checksum matched and no change has been lost since.
  bool map_in_sync() const { return in_sync_; }
  const std::vector<MapCheck>& map_checks() const { return checks_; }

  const std::vector<PoseSample>& pose_track() const { return poses_; }
  const std::vector<TextLine>& texts() const { return texts_; }
  const std::optional<tl::SlamStats>& slam_stats() const { return slam_stats_; }
  const std::optional<tl::ControllerState>& controller_state() const { return controller_; }
  const std::optional<tl::MissionStatus>& mission_status() const { return mission_; }
  // Latest FaultCounters per source id.
  const std::map<uint8_t, tl::FaultCounters>& fault_counters() const { return faults_; }
  // Last heartbeat time per source id.
  const std::map<uint8_t, double>& heartbeats() const { return heartbeats_; }

  const GroundStationCounters& counters() const { return counters_; }
  const icam::framing::DecoderStats& link_stats() const { return receiver_.frame_stats(); }
  uint32_t bad_payloads() const { return receiver_.bad_payloads(); }

 private:
  struct Handler final : tl::Handler {
    GroundStation* self = nullptr;
    void on_heartbeat(const tl::Heartbeat&, uint8_t source) override { self->heartbeats_[source] = self->now_s_; }
    void on_pose(const tl::Pose& m, uint8_t source) override { self->on_pose(m, source); }
    void on_map_line(const tl::MapLine& m) override { self->on_map_line(m); }
    void on_map_line_remove(const tl::MapLineRemove& m) override { self->on_remove(m); }
    void on_map_checksum(const tl::MapChecksum& m) override { self->on_checksum(m); }
    void on_map_snapshot_begin(const tl::MapSnapshotBegin& m) override { self->on_snapshot_begin(m); }
    void on_slam_stats(const tl::SlamStats& m) override { self->slam_stats_ = m; }
    void on_controller_state(const tl::ControllerState& m) override { self->controller_ = m; }
    void on_mission_status(const tl::MissionStatus& m) override { self->mission_ = m; }
    void on_text_event(const tl::TextEvent& m, uint8_t source) override { self->on_text(m, source); }
    void on_fault_counters(const tl::FaultCounters& m, uint8_t source) override { self->faults_[source] = m; }
    void on_map_resend_request(const tl::MapResendRequest&) override { ++self->counters_.board_resend_requests; }
  };

  void on_pose(const tl::Pose& m, uint8_t source);
  void on_text(const tl::TextEvent& m, uint8_t source);
  void on_map_line(const tl::MapLine& m);
  void on_remove(const tl::MapLineRemove& m);
  void on_checksum(const tl::MapChecksum& m);
  void on_snapshot_begin(const tl::MapSnapshotBegin& m);
  void check_revision(uint32_t revision);
  void end_snapshot_early();
  void want_resend(tl::ResendReason reason);

  GroundStationOptions options_;
  Handler handler_;
  tl::Receiver receiver_;
  icam::framing::Encoder encoder_;

  std::map<uint16_t, tl::MapLineData> map_;
  uint32_t revision_ = 0;
  bool in_sync_ = false;
  bool in_snapshot_ = false;
  uint32_t snapshot_revision_ = 0;
  uint16_t snapshot_expected_ = 0;
  uint16_t snapshot_received_ = 0;
  std::optional<tl::ResendReason> pending_resend_;
  std::optional<double> last_resend_s_;

  std::vector<MapCheck> checks_;
  std::vector<PoseSample> poses_;
  std::vector<TextLine> texts_;
  std::optional<tl::SlamStats> slam_stats_;
  std::optional<tl::ControllerState> controller_;
  std::optional<tl::MissionStatus> mission_;
  std::map<uint8_t, tl::FaultCounters> faults_;
  std::map<uint8_t, double> heartbeats_;

  double now_s_ = 0.0;
  double last_rx_s_ = 0.0;
  double next_heartbeat_s_ = 0.0;
  GroundStationCounters counters_;
};

// The report name of FaultCounters entry `index` (telemetry::Fault order: "laser_errors",
// ...), or "fault_<index>" for one this rig does not know yet.
std::string fault_name(std::size_t index);

}  // namespace rig::devices::ground_station
