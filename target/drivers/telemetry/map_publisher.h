// Keeps the ground station's copy of the map equal to the board's (protocol/telemetry
// README "Rebuilding the map"): each publish() compares the board's current lines with what
// was sent before and sends the differences as removals, additions and updates, one map
// revision each, then the map checksum. When the differences do not fit on the line now, the
// revision still advances (the ground station sees the gap) and a snapshot follows. Snapshots
// (on request or after such a gap) go out over as many calls as the line needs.
//
// No journal needed from the map: the publisher keeps its own sorted copy of what it sent
// (Capacity lines). The map now is not copied at all: publish() reads it through the
// caller's line_at(i) in publish_from() (the SLAM board converts each map line to its wire form there) and
// sorts only an index (2 B a line): on the SLAM board every map-sized copy is 10 KiB of
// its RAM.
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
  // The board's map now: line_at(i) for i in [0, count) returns line i as
  // telemetry::MapLineData (any order, unique ids; a duplicate id is dropped and counted).
  // Sends the changes and the checksum. line_at is called only during this call.
  template <typename LineAt>
  void publish_from(const LineAt& line_at, size_t count, FramedPort& port) {
    sort_by_id(line_at, count);
    const size_t changes = count_changes(line_at);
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
        send_changes(line_at, port);
      }
      for (size_t i = 0; i < now_count_; ++i) sent_[i] = line_at(order_[i]);
      sent_count_ = now_count_;
    }
    service(port);
    if (!snapshot_active_ && !snapshot_pending_) send_checksum(port);
  }
  // The same from lines[0..count) (not modified).
  void publish(const telemetry::MapLineData* lines, size_t count, FramedPort& port) {
    publish_from([lines](size_t i) { return lines[i]; }, count, port);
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
  // order_[0..now_count_): the indices of the map now, by id.
  template <typename LineAt>
  void sort_by_id(const LineAt& line_at, size_t count) {
    if (count > Capacity) {
      counters_.lines_refused += static_cast<uint32_t>(count - Capacity);
      count = Capacity;
    }
    now_count_ = 0;
    for (size_t i = 0; i < count; ++i) {
      // Insertion by id: maps change little between steps and arrive nearly in order, so
      // this stays cheap.
      const uint16_t id = line_at(i).id;
      size_t k = now_count_;
      while (k > 0 && line_at(order_[k - 1]).id > id) --k;
      if (k > 0 && line_at(order_[k - 1]).id == id) {
        ++counters_.duplicate_ids;
        continue;
      }
      for (size_t j = now_count_; j > k; --j) order_[j] = order_[j - 1];
      order_[k] = static_cast<Index>(i);
      ++now_count_;
    }
  }

  // Walks sent_ and the map now (both by id) together; calls f(old, now) per id with
  // nullptr for a side without it.
  template <typename LineAt, typename F>
  void merge(const LineAt& line_at, F f) const {
    size_t a = 0, b = 0;
    while (a < sent_count_ || b < now_count_) {
      if (b == now_count_) {
        f(&sent_[a++], nullptr);
        continue;
      }
      const telemetry::MapLineData now = line_at(order_[b]);
      if (a < sent_count_ && sent_[a].id < now.id) {
        f(&sent_[a++], nullptr);
      } else if (a == sent_count_ || now.id < sent_[a].id) {
        f(nullptr, &now);
        ++b;
      } else {
        f(&sent_[a++], &now);
        ++b;
      }
    }
  }

  template <typename LineAt>
  size_t count_changes(const LineAt& line_at) const {
    size_t n = 0;
    merge(line_at, [&](const telemetry::MapLineData* old, const telemetry::MapLineData* now) {
      if (old == nullptr || now == nullptr || !(*old == *now)) ++n;
    });
    return n;
  }

  template <typename LineAt>
  void send_changes(const LineAt& line_at, FramedPort& port) {
    merge(line_at, [&](const telemetry::MapLineData* old, const telemetry::MapLineData* now) {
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
  using Index = uint16_t;
  static_assert(Capacity <= 0xFFFFu, "map indices are 16 bits");
  Index order_[Capacity] = {};  // the map now, by id: indices for line_at (in publish())
  size_t now_count_ = 0;
  uint32_t revision_ = 0;
  bool snapshot_pending_ = false;
  bool snapshot_active_ = false;
  size_t snapshot_next_ = 0;
  MapPublisherCounters counters_;
};

}  // namespace icam::drivers
