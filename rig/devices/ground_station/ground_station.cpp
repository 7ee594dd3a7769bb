#include "rig/devices/ground_station/ground_station.h"

#include <algorithm>

namespace rig::devices::ground_station {

GroundStation::GroundStation(const GroundStationOptions& options)
    : options_(options), receiver_(handler_), encoder_(tl::make_encoder(tl::kSourceGroundStation)) {
  handler_.self = this;
  if (options_.request_map_at_start) pending_resend_ = tl::ResendReason::kStartUp;
}

uint32_t GroundStation::map_crc32() const {
  std::vector<tl::MapLineData> lines;
  lines.reserve(map_.size());
  for (const auto& [id, line] : map_) lines.push_back(line);
  return tl::map_crc32(lines.data(), lines.size());
}

void GroundStation::receive(std::span<const uint8_t> bytes, double t_s) {
  if (t_s - last_rx_s_ > options_.line_idle_s) receiver_.line_idle();
  now_s_ = t_s;
  if (!bytes.empty()) last_rx_s_ = t_s;
  receiver_.push(icam::ByteView(bytes.data(), bytes.size()));
}

void GroundStation::advance(double t_s, std::vector<uint8_t>& out) {
  if (t_s - last_rx_s_ > options_.line_idle_s) receiver_.line_idle();
  now_s_ = t_s;
  uint8_t buf[icam::framing::kMaxFrame];
  if (options_.heartbeat_period_s > 0.0) {
    while (next_heartbeat_s_ <= t_s) {
      const size_t n = encoder_.encode(
          tl::Heartbeat{static_cast<uint32_t>(static_cast<uint64_t>(next_heartbeat_s_ * 1000.0))}, buf, sizeof buf);
      out.insert(out.end(), buf, buf + n);
      next_heartbeat_s_ += options_.heartbeat_period_s;
    }
  }
  if (pending_resend_ && (!last_resend_s_ || t_s - *last_resend_s_ >= options_.resend_holdoff_s)) {
    const size_t n = encoder_.encode(tl::MapResendRequest{*pending_resend_}, buf, sizeof buf);
    out.insert(out.end(), buf, buf + n);
    ++counters_.resend_requests_sent;
    last_resend_s_ = t_s;
    pending_resend_.reset();
  }
}

void GroundStation::want_resend(tl::ResendReason reason) {
  in_sync_ = false;
  if (!pending_resend_) pending_resend_ = reason;
}

void GroundStation::on_pose(const tl::Pose& m, uint8_t source) {
  PoseSample p;
  p.received_s = now_s_;
  p.source = source;
  p.stamp_ms = m.stamp_ms;
  p.x_m = m.x_mm / 1000.0;
  p.y_m = m.y_mm / 1000.0;
  p.yaw_rad = m.yaw_mrad / 1000.0;
  p.altitude_m = m.altitude_mm / 1000.0;
  p.quality = m.quality;
  poses_.push_back(p);
}

void GroundStation::on_text(const tl::TextEvent& m, uint8_t source) {
  texts_.push_back(TextLine{now_s_, source, m.stamp_ms, m.severity, std::string(m.text, m.length)});
}

void GroundStation::end_snapshot_early() {
  // A change or a new snapshot came before all of the snapshot's lines: the map holds only
  // part of the snapshot's revision. Changes after it still apply in order; the next
  // checksum tells whether the map is whole (a board that abandoned the snapshot sends a
  // new one anyway).
  ++counters_.snapshots_incomplete;
  in_snapshot_ = false;
  revision_ = snapshot_revision_;
  in_sync_ = false;
}

void GroundStation::check_revision(uint32_t revision) {
  if (revision != revision_ + 1) {
    ++counters_.revision_gaps;
    want_resend(tl::ResendReason::kRevisionGap);
  }
  revision_ = revision;
}

void GroundStation::on_map_line(const tl::MapLine& m) {
  const uint16_t id = m.line.id;
  if (m.op == tl::MapOp::kSnapshot) {
    if (!in_snapshot_ || m.revision != snapshot_revision_) {
      ++counters_.snapshot_strays;
      return;
    }
    if (map_.count(id) != 0) ++counters_.add_existing;
    map_[id] = m.line;
    ++counters_.snapshot_lines;
    if (++snapshot_received_ == snapshot_expected_) {
      in_snapshot_ = false;
      revision_ = snapshot_revision_;
      ++counters_.snapshots_completed;
    }
    return;
  }
  if (in_snapshot_) end_snapshot_early();
  check_revision(m.revision);
  const bool exists = map_.count(id) != 0;
  if (m.op == tl::MapOp::kAdd) {
    ++counters_.map_adds;
    if (exists) ++counters_.add_existing;
  } else {
    ++counters_.map_updates;
    if (!exists) ++counters_.update_missing;
  }
  map_[id] = m.line;  // either way the board holds this line now
}

void GroundStation::on_remove(const tl::MapLineRemove& m) {
  if (in_snapshot_) end_snapshot_early();
  check_revision(m.revision);
  ++counters_.map_removes;
  if (map_.erase(m.id) == 0) ++counters_.remove_missing;
}

void GroundStation::on_snapshot_begin(const tl::MapSnapshotBegin& m) {
  if (in_snapshot_) end_snapshot_early();
  ++counters_.snapshots_started;
  map_.clear();
  in_snapshot_ = true;
  snapshot_revision_ = m.revision;
  snapshot_expected_ = m.line_count;
  snapshot_received_ = 0;
  if (m.line_count == 0) {
    in_snapshot_ = false;
    revision_ = m.revision;
    ++counters_.snapshots_completed;
  }
}

void GroundStation::on_checksum(const tl::MapChecksum& m) {
  if (in_snapshot_) {
    // The board sends the snapshot's lines over several steps; its periodic checksum may
    // come in between. Nothing to compare yet: the snapshot ends with its own checksum.
    ++counters_.checksums_during_snapshot;
    return;
  }
  MapCheck c;
  c.received_s = now_s_;
  c.board_revision = m.revision;
  c.our_revision = revision_;
  c.board_lines = m.line_count;
  c.our_lines = static_cast<uint16_t>(std::min<size_t>(map_.size(), 0xFFFF));
  c.board_crc = m.crc32;
  c.our_crc = map_crc32();
  if (m.revision < revision_) {
    ++counters_.checksum_stale;  // out of date, says nothing about our map
  } else if (m.revision > revision_) {
    ++counters_.revision_gaps;   // changes after our last one never arrived
    want_resend(tl::ResendReason::kRevisionGap);
  } else if (c.board_lines == c.our_lines && c.board_crc == c.our_crc) {
    c.matched = true;
    ++counters_.checksum_matches;
    in_sync_ = true;
    pending_resend_.reset();  // whatever we missed, our map equals the board's now
  } else {
    ++counters_.checksum_mismatches;
    want_resend(tl::ResendReason::kChecksumMismatch);
  }
  checks_.push_back(c);
}

std::string fault_name(std::size_t index) {
  // One name table: protocol/telemetry's (the README's names); an index beyond it is a newer
  // board's counter, named by its number rather than dropped.
  const char* name = index < tl::kFaultCount ? tl::fault_name(static_cast<tl::Fault>(index)) : nullptr;
  return name != nullptr ? name : "fault_" + std::to_string(index);
}

}  // namespace rig::devices::ground_station
