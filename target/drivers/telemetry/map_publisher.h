// Keeps the ground station's copy of the map equal to the board's (protocol/telemetry
// README "Rebuilding the map"): each publish() compares the board's current lines with what
// was sent before and sends the differences as removals, additions and updates, one map
// revision each, then the map checksum. When the differences do not fit on the line now, the
// revision still advances (the ground station sees the gap) and a snapshot follows. Snapshots
// (on request or after such a gap) go out over as many calls as the line needs.
//
// No journal needed from the map: the publisher keeps its own sorted copy of what it sent
// (Capacity lines). The map now is sorted in the caller's buffer, not in a second copy of
// the map here: on the SLAM board every map-sized copy is 10 KiB of its RAM.
// Header-only template: the capacity is the map's.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/telemetry/map_line.h"
#include "protocol/telemetry/messages.h"
#include "target/drivers/framed_port/framed_port.h"

namespace icam::drivers {

struct MapPublisherCounters {
  uint32_t adds = 0, updates = 0, removes = 0;
  uint32_t changes_not_sent = 0;  // no room on the line: revision advanced, snapshot pending
  uint32_t snapshots_started = 0, snapshots_completed = 0, snapshots_restarted = 0;
  uint32_t checksums_sent = 0;
  uint32_t lines_refused = 0;     // beyond Capacity (the map passed more lines than fit)
  uint32_t duplicate_ids = 0;     // the map passed one id twice: the later one is dropped
};

template <size_t Capacity>
class MapPublisher {
 public:
  // The board's map now, in lines[0..count) (any order, unique ids): sorted by id in place
  // (the buffer is the caller's scratch), a duplicate id dropped and counted. Sends the
  // changes and the checksum.
  void publish(telemetry::MapLineData* lines, size_t count, FramedPort& port) {
    scratch_ = lines;
    sort_in_place(count);
    const size_t changes = count_changes();
    if (changes > 0 && snapshot_active_) {
      snapshot_active_ = false;  // the map changed under it: start over at the new revision
      snapshot_pending_ = true;
      ++counters_.snapshots_restarted;
    }
    if (changes > 0) {
      if (!port.room_for(changes + 1, telemetry::MapLine::kMaxLength)) {
        revision_ += static_cast<uint32_t>(changes);
        ++counters_.changes_not_sent;
        snapshot_pending_ = true;
      } else {
        send_changes(port);
      }
      for (size_t i = 0; i < scratch_count_; ++i) sent_[i] = scratch_[i];
      sent_count_ = scratch_count_;
    }
    service(port);
    if (!snapshot_active_ && !snapshot_pending_) send_checksum(port);
  }

  // The ground station asked for the whole map.
  void request_snapshot() { snapshot_pending_ = true; }

  // Continues a snapshot in progress; call every loop (publish() calls it too).
  void service(FramedPort& port) {
    if (snapshot_pending_ && !snapshot_active_) {
      telemetry::MapSnapshotBegin b;
      b.revision = revision_;
      b.line_count = static_cast<uint16_t>(sent_count_);
      if (!port.send(b)) return;  // next time
      snapshot_pending_ = false;
      snapshot_active_ = true;
      snapshot_next_ = 0;
      ++counters_.snapshots_started;
    }
    if (!snapshot_active_) return;
    while (snapshot_next_ < sent_count_) {
      telemetry::MapLine m;
      m.revision = revision_;
      m.op = telemetry::MapOp::kSnapshot;
      m.line = sent_[snapshot_next_];
      if (!port.send(m)) return;
      ++snapshot_next_;
    }
    if (!port.room_for(1, telemetry::MapChecksum::kMaxLength)) return;
    snapshot_active_ = false;
    ++counters_.snapshots_completed;
    send_checksum(port);
  }

  uint32_t revision() const { return revision_; }
  uint32_t checksum() const { return telemetry::map_crc32(sent_, sent_count_); }
  size_t line_count() const { return sent_count_; }
  bool snapshot_in_progress() const { return snapshot_active_ || snapshot_pending_; }
  const MapPublisherCounters& counters() const { return counters_; }

 private:
  void sort_in_place(size_t count) {
    if (count > Capacity) {
      counters_.lines_refused += static_cast<uint32_t>(count - Capacity);
      count = Capacity;
    }
    scratch_count_ = 0;
    for (size_t i = 0; i < count; ++i) {
      // Insertion by id into scratch_[0..scratch_count_), which never passes i: maps change
      // little between steps and arrive nearly in order, so this stays cheap.
      const telemetry::MapLineData line = scratch_[i];
      size_t k = scratch_count_;
      while (k > 0 && scratch_[k - 1].id > line.id) --k;
      if (k > 0 && scratch_[k - 1].id == line.id) {
        ++counters_.duplicate_ids;
        continue;
      }
      for (size_t j = scratch_count_; j > k; --j) scratch_[j] = scratch_[j - 1];
      scratch_[k] = line;
      ++scratch_count_;
    }
  }

  // Walks sent_ and scratch_ (both sorted by id) together; calls f(old, now) per id with
  // nullptr for a side without it.
  template <typename F>
  void merge(F f) const {
    size_t a = 0, b = 0;
    while (a < sent_count_ || b < scratch_count_) {
      if (b == scratch_count_ || (a < sent_count_ && sent_[a].id < scratch_[b].id)) {
        f(&sent_[a++], nullptr);
      } else if (a == sent_count_ || scratch_[b].id < sent_[a].id) {
        f(nullptr, &scratch_[b++]);
      } else {
        f(&sent_[a++], &scratch_[b++]);
      }
    }
  }

  size_t count_changes() const {
    size_t n = 0;
    merge([&](const telemetry::MapLineData* old, const telemetry::MapLineData* now) {
      if (old == nullptr || now == nullptr || !(*old == *now)) ++n;
    });
    return n;
  }

  void send_changes(FramedPort& port) {
    merge([&](const telemetry::MapLineData* old, const telemetry::MapLineData* now) {
      if (now == nullptr) {
        telemetry::MapLineRemove m;
        m.revision = ++revision_;
        m.id = old->id;
        port.send(m);
        ++counters_.removes;
      } else if (old == nullptr || !(*old == *now)) {
        telemetry::MapLine m;
        m.revision = ++revision_;
        m.op = old == nullptr ? telemetry::MapOp::kAdd : telemetry::MapOp::kUpdate;
        m.line = *now;
        port.send(m);
        ++(old == nullptr ? counters_.adds : counters_.updates);
      }
    });
  }

  void send_checksum(FramedPort& port) {
    telemetry::MapChecksum c;
    c.revision = revision_;
    c.line_count = static_cast<uint16_t>(sent_count_);
    c.crc32 = checksum();
    if (port.send(c)) ++counters_.checksums_sent;
  }

  telemetry::MapLineData sent_[Capacity] = {};     // what the ground station holds, by id
  size_t sent_count_ = 0;
  telemetry::MapLineData* scratch_ = nullptr;  // the map now, by id (the caller's buffer, in publish())
  size_t scratch_count_ = 0;
  uint32_t revision_ = 0;
  bool snapshot_pending_ = false;
  bool snapshot_active_ = false;
  size_t snapshot_next_ = 0;
  MapPublisherCounters counters_;
};

}  // namespace icam::drivers
