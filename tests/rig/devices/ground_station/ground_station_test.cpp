// The ground station twin against a scripted SLAM board that keeps its own map and speaks the
// telemetry link as its README says (revisions +1 per change, checksum of the whole map,
// snapshot on request).
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "protocol/telemetry/map_line.h"
#include "protocol/telemetry/messages.h"
#include "protocol/telemetry/receiver.h"
#include "rig/devices/ground_station/ground_station.h"

using namespace rig::devices::ground_station;
namespace tl = icam::telemetry;

namespace {

struct FakeBoard final : tl::Handler {
  std::map<uint16_t, tl::MapLineData> lines;
  uint32_t revision = 0;
  icam::framing::Encoder enc = tl::make_encoder(tl::kSourceSlamBoard);
  tl::Receiver rx{*this};
  std::vector<uint8_t> out;
  std::vector<tl::ResendReason> requests;
  bool answer_requests = true;

  template <typename M>
  std::vector<uint8_t> frame(const M& m) {
    uint8_t buf[icam::framing::kMaxFrame];
    size_t n = enc.encode(m, buf, sizeof buf);
    EXPECT_GT(n, 0u);
    return std::vector<uint8_t>(buf, buf + n);
  }
  template <typename M>
  void send(const M& m) {
    auto f = frame(m);
    out.insert(out.end(), f.begin(), f.end());
  }
  void add(const tl::MapLineData& l) {
    lines[l.id] = l;
    send(tl::MapLine{++revision, tl::MapOp::kAdd, l});
  }
  void update(const tl::MapLineData& l) {
    lines[l.id] = l;
    send(tl::MapLine{++revision, tl::MapOp::kUpdate, l});
  }
  void remove(uint16_t id) {
    lines.erase(id);
    send(tl::MapLineRemove{++revision, id});
  }
  uint32_t crc() const {
    std::vector<tl::MapLineData> v;
    for (auto& [id, l] : lines) v.push_back(l);
    return tl::map_crc32(v.data(), v.size());
  }
  void checksum() { send(tl::MapChecksum{revision, uint16_t(lines.size()), crc()}); }
  void snapshot() {
    send(tl::MapSnapshotBegin{revision, uint16_t(lines.size())});
    for (auto& [id, l] : lines) send(tl::MapLine{revision, tl::MapOp::kSnapshot, l});
    checksum();
  }
  void on_map_resend_request(const tl::MapResendRequest& m) override {
    requests.push_back(m.reason);
    if (answer_requests) snapshot();
  }
  std::vector<uint8_t> take() { return std::exchange(out, {}); }
};

tl::MapLineData random_line(std::mt19937& rng, uint16_t id) {
  tl::MapLineData l;
  l.id = id;
  l.axis = (rng() % 2) ? tl::Axis::kY : tl::Axis::kX;
  l.offset_mm = int32_t(rng() % 40000) - 20000;
  l.from_mm = int32_t(rng() % 20000) - 10000;
  l.to_mm = l.from_mm + int32_t(rng() % 8000);
  l.points = uint16_t(2 + rng() % 300);
  return l;
}

// One SLAM step of random map changes.
void random_step(FakeBoard& board, std::mt19937& rng, uint16_t& next_id) {
  const int changes = 1 + int(rng() % 4);
  for (int c = 0; c < changes; ++c) {
    const uint32_t r = rng() % 10;
    if (board.lines.empty() || r < 5) {
      board.add(random_line(rng, next_id++));
    } else {
      auto it = board.lines.begin();
      std::advance(it, rng() % board.lines.size());
      if (r < 8) {
        tl::MapLineData l = it->second;
        l.to_mm += 100;
        l.points += 3;
        board.update(l);
      } else {
        board.remove(it->first);
      }
    }
  }
}

// Runs board and station together: each 1 s step the board changes its map and sends a
// checksum; the station's output (requests) goes back to the board.
struct Link {
  FakeBoard board;
  GroundStation station;
  double t = 0.0;
  explicit Link(const GroundStationOptions& o = {}) : station(o) {}
  void exchange(double t_s, const std::vector<uint8_t>& board_bytes) {
    t = t_s;
    station.receive(board_bytes, t);
    std::vector<uint8_t> back;
    station.advance(t, back);
    board.rx.push(icam::ByteView(back.data(), back.size()));
    auto reply = board.take();
    if (!reply.empty()) station.receive(reply, t + 0.05);
  }
};

TEST(GroundStation, RebuildsExactlyTheBoardsMap) {
  Link link;
  std::mt19937 rng(1);
  uint16_t next_id = 1;
  for (int step = 1; step <= 60; ++step) {
    random_step(link.board, rng, next_id);
    link.board.checksum();
    link.exchange(step, link.board.take());
    ASSERT_TRUE(link.station.map_in_sync()) << step;
  }
  EXPECT_EQ(link.station.map(), link.board.lines);
  EXPECT_EQ(link.station.map_revision(), link.board.revision);
  EXPECT_EQ(link.station.map_crc32(), link.board.crc());
  EXPECT_EQ(link.station.counters().checksum_matches, 60u);
  EXPECT_EQ(link.station.counters().map_errors(), 0u);
  EXPECT_EQ(link.station.counters().resend_requests_sent, 0u);
  EXPECT_EQ(link.station.link_stats().errors(), 0u);
}

TEST(GroundStation, WholeByteByByteAndChunkedGiveTheSameMap) {
  FakeBoard board;
  std::mt19937 rng(2);
  uint16_t next_id = 1;
  for (int step = 0; step < 30; ++step) {
    random_step(board, rng, next_id);
    board.checksum();
  }
  const auto bytes = board.take();
  GroundStation whole, single, chunked;
  whole.receive(bytes, 0.0);
  for (uint8_t b : bytes) single.receive(std::span<const uint8_t>(&b, 1), 0.0);
  std::mt19937 crng(3);
  for (size_t pos = 0; pos < bytes.size();) {
    size_t n = std::min<size_t>(1 + crng() % 60, bytes.size() - pos);
    chunked.receive(std::span<const uint8_t>(bytes.data() + pos, n), 0.0);
    pos += n;
  }
  for (const GroundStation* g : {&whole, &single, &chunked}) {
    EXPECT_EQ(g->map(), board.lines);
    EXPECT_EQ(g->counters().checksum_matches, 30u);
    EXPECT_TRUE(g->map_in_sync());
  }
}

TEST(GroundStation, LostChangeIsNoticedAndRepairedBySnapshot) {
  Link link;
  std::mt19937 rng(4);
  uint16_t next_id = 1;
  for (int step = 1; step <= 5; ++step) {
    random_step(link.board, rng, next_id);
    link.board.checksum();
    link.exchange(step, link.board.take());
  }
  ASSERT_TRUE(link.station.map_in_sync());
  // Step 6: the first change's frame is lost on the WLAN.
  link.board.add(random_line(rng, next_id++));
  const size_t lost = link.board.take().size();
  EXPECT_GT(lost, 0u);
  link.board.add(random_line(rng, next_id++));
  link.board.checksum();
  link.exchange(6.0, link.board.take());
  EXPECT_EQ(link.station.counters().revision_gaps, 1u);
  EXPECT_EQ(link.station.counters().resend_requests_sent, 1u);
  ASSERT_EQ(link.board.requests.size(), 1u);
  EXPECT_EQ(link.board.requests[0], tl::ResendReason::kRevisionGap);
  // The board's snapshot arrived right after the request.
  EXPECT_EQ(link.station.counters().snapshots_completed, 1u);
  EXPECT_TRUE(link.station.map_in_sync());
  EXPECT_EQ(link.station.map(), link.board.lines);
}

TEST(GroundStation, LostLastChangeIsCaughtByTheChecksumRevision) {
  Link link;
  link.board.answer_requests = false;
  link.board.add({1, tl::Axis::kX, 0, 0, 1000, 10});
  link.board.checksum();
  link.exchange(1.0, link.board.take());
  ASSERT_TRUE(link.station.map_in_sync());
  link.board.remove(1);
  link.board.take();  // lost
  link.board.checksum();
  link.exchange(2.0, link.board.take());
  EXPECT_FALSE(link.station.map_in_sync());
  EXPECT_EQ(link.station.counters().revision_gaps, 1u);
  EXPECT_EQ(link.station.counters().checksum_mismatches, 0u);  // a different revision, not a mismatch
  ASSERT_EQ(link.station.map_checks().size(), 2u);
  EXPECT_FALSE(link.station.map_checks().back().matched);
}

TEST(GroundStation, DivergingMapAtTheSameRevisionIsAChecksumMismatch) {
  Link link;
  std::mt19937 rng(5);
  uint16_t next_id = 1;
  for (int step = 1; step <= 3; ++step) {
    random_step(link.board, rng, next_id);
    link.board.checksum();
    link.exchange(step, link.board.take());
  }
  // A board bug: a line changes without a MapLine and without a new revision.
  link.board.lines.begin()->second.points += 1;
  link.board.checksum();
  link.exchange(4.0, link.board.take());
  EXPECT_EQ(link.station.counters().checksum_mismatches, 1u);
  ASSERT_GE(link.board.requests.size(), 1u);
  EXPECT_EQ(link.board.requests[0], tl::ResendReason::kChecksumMismatch);
  const auto& c = link.station.map_checks()[3];
  EXPECT_FALSE(c.matched);
  EXPECT_EQ(c.board_revision, c.our_revision);
  EXPECT_NE(c.board_crc, c.our_crc);
  // Repaired by the snapshot.
  EXPECT_TRUE(link.station.map_in_sync());
  EXPECT_EQ(link.station.map(), link.board.lines);
}

TEST(GroundStation, ResendRequestsAreHeldOff) {
  GroundStationOptions o;
  o.resend_holdoff_s = 2.0;
  Link link(o);
  link.board.answer_requests = false;
  for (int step = 1; step <= 6; ++step) {
    link.board.add({uint16_t(step), tl::Axis::kX, 0, 0, 1000, 10});
    link.board.take();  // every change lost
    link.board.checksum();
    link.exchange(step * 0.5, link.board.take());
  }
  // Requests at 0.5 s, 2.5 s (holdoff 2 s); at 3.0 s still pending until 4.5 s.
  EXPECT_EQ(link.station.counters().resend_requests_sent, 2u);
  EXPECT_EQ(link.board.requests.size(), 2u);
}

TEST(GroundStation, AddExistingUpdateMissingRemoveMissingAreCounted) {
  FakeBoard board;
  GroundStation g;
  auto send = [&](auto m) { board.send(m); };
  send(tl::MapLine{1, tl::MapOp::kAdd, {1, tl::Axis::kX, 0, 0, 100, 2}});
  send(tl::MapLine{2, tl::MapOp::kAdd, {1, tl::Axis::kX, 5, 0, 100, 2}});     // id 1 again
  send(tl::MapLine{3, tl::MapOp::kUpdate, {9, tl::Axis::kY, 0, 0, 100, 2}});  // id 9 unknown
  send(tl::MapLineRemove{4, 42});                                             // id 42 unknown
  g.receive(board.take(), 0.0);
  EXPECT_EQ(g.counters().add_existing, 1u);
  EXPECT_EQ(g.counters().update_missing, 1u);
  EXPECT_EQ(g.counters().remove_missing, 1u);
  EXPECT_EQ(g.counters().revision_gaps, 0u);
  EXPECT_EQ(g.map().size(), 2u);
  EXPECT_EQ(g.map().at(1).offset_mm, 5);
}

TEST(GroundStation, SnapshotWithALostLineIsCaughtByItsChecksumAndAskedAgain) {
  FakeBoard board;
  for (uint16_t id = 1; id <= 3; ++id) board.lines[id] = {id, tl::Axis::kX, id, 0, 100, 2};
  board.revision = 7;
  board.snapshot();
  auto bytes = board.take();
  // Drop the second snapshot line (frames: begin 16 B, then 32 B per line).
  bytes.erase(bytes.begin() + 16 + 32, bytes.begin() + 16 + 64);
  GroundStation g;
  g.receive(bytes, 0.0);
  EXPECT_EQ(g.counters().snapshots_started, 1u);
  EXPECT_EQ(g.counters().snapshots_completed, 0u);
  EXPECT_EQ(g.counters().checksums_during_snapshot, 1u);  // the snapshot is still open
  EXPECT_EQ(g.map().size(), 2u);
  EXPECT_FALSE(g.map_in_sync());
  // The next change closes the snapshot as incomplete; its checksum shows the hole.
  board.add({4, tl::Axis::kY, 0, 0, 100, 2});
  board.checksum();
  g.receive(board.take(), 1.0);
  EXPECT_EQ(g.counters().snapshots_incomplete, 1u);
  EXPECT_EQ(g.counters().revision_gaps, 0u);
  EXPECT_EQ(g.counters().checksum_mismatches, 1u);
  std::vector<uint8_t> out;
  g.advance(1.1, out);
  EXPECT_EQ(g.counters().resend_requests_sent, 1u);
}

TEST(GroundStation, SnapshotSpreadOverStepsWithAChecksumInBetweenIsWhole) {
  FakeBoard board;
  for (uint16_t id = 1; id <= 3; ++id) board.lines[id] = {id, tl::Axis::kX, id, 0, 100, 2};
  board.revision = 3;
  board.send(tl::MapSnapshotBegin{3, 3});
  board.send(tl::MapLine{3, tl::MapOp::kSnapshot, board.lines[1]});
  board.checksum();  // the board's 1 Hz checksum while the snapshot is half sent
  board.send(tl::MapLine{3, tl::MapOp::kSnapshot, board.lines[2]});
  board.send(tl::MapLine{3, tl::MapOp::kSnapshot, board.lines[3]});
  board.checksum();
  GroundStation g;
  g.receive(board.take(), 0.0);
  EXPECT_EQ(g.counters().snapshots_completed, 1u);
  EXPECT_EQ(g.counters().checksum_matches, 1u);
  EXPECT_EQ(g.counters().map_errors(), 0u);
  EXPECT_TRUE(g.map_in_sync());
  EXPECT_EQ(g.map(), board.lines);
}

TEST(GroundStation, AbandonedSnapshotThenANewOneEndsInSync) {
  FakeBoard board;
  for (uint16_t id = 1; id <= 3; ++id) board.lines[id] = {id, tl::Axis::kX, id, 0, 100, 2};
  board.revision = 3;
  board.send(tl::MapSnapshotBegin{3, 3});
  board.send(tl::MapLine{3, tl::MapOp::kSnapshot, board.lines[1]});
  board.add({4, tl::Axis::kY, 0, 0, 100, 2});  // the map changed: the board starts over
  board.snapshot();
  GroundStation g;
  g.receive(board.take(), 0.0);
  EXPECT_EQ(g.counters().snapshots_incomplete, 1u);
  EXPECT_EQ(g.counters().snapshots_completed, 1u);
  EXPECT_EQ(g.counters().map_errors(), 0u);
  EXPECT_TRUE(g.map_in_sync());
  EXPECT_EQ(g.map(), board.lines);
}

TEST(GroundStation, StraySnapshotLineIsCountedAndIgnored) {
  FakeBoard board;
  board.send(tl::MapLine{0, tl::MapOp::kSnapshot, {1, tl::Axis::kX, 0, 0, 100, 2}});
  GroundStation g;
  g.receive(board.take(), 0.0);
  EXPECT_EQ(g.counters().snapshot_strays, 1u);
  EXPECT_TRUE(g.map().empty());
}

TEST(GroundStation, JoiningLateAsksForTheMapAtStart) {
  GroundStationOptions o;
  o.request_map_at_start = true;
  Link link(o);
  for (uint16_t id = 1; id <= 4; ++id) link.board.add({id, tl::Axis::kY, id * 100, 0, 100, 2});
  link.board.take();  // sent before the station listened
  link.exchange(0.0, {});
  ASSERT_EQ(link.board.requests.size(), 1u);
  EXPECT_EQ(link.board.requests[0], tl::ResendReason::kStartUp);
  EXPECT_TRUE(link.station.map_in_sync());
  EXPECT_EQ(link.station.map(), link.board.lines);
  EXPECT_EQ(link.station.map_revision(), 4u);
}

TEST(GroundStation, KeepsPoseTrackStatsTextsAndFaults) {
  FakeBoard board;
  icam::framing::Encoder nav = tl::make_encoder(tl::kSourceNavBoard);
  std::vector<uint8_t> bytes;
  for (uint32_t i = 0; i < 5; ++i) board.send(tl::Pose{i * 200, int32_t(i * 250), -1000, 1571, 1500, 80});
  board.send(tl::SlamStats{1000, 1, 270, 8, 10, 7, 12, 420000});
  tl::TextEvent t;
  t.stamp_ms = 1100;
  t.severity = tl::Severity::kWarning;
  (void)t.set_text("opening on the left");
  board.send(t);
  tl::FaultCounters f;
  f.stamp_ms = 1200;
  f[tl::Fault::kLaserTimeouts] = 3;
  board.send(f);
  bytes = board.take();
  uint8_t buf[icam::framing::kMaxFrame];
  tl::ControllerState cs{1000, tl::FlightPhase::kWallFollow, 100, 0, 2000, 0, 1490, 1500, 1900, 2000, 0};
  size_t n = nav.encode(cs, buf, sizeof buf);
  bytes.insert(bytes.end(), buf, buf + n);
  n = nav.encode(tl::Heartbeat{5}, buf, sizeof buf);
  bytes.insert(bytes.end(), buf, buf + n);
  GroundStation g;
  g.receive(bytes, 2.0);
  ASSERT_EQ(g.pose_track().size(), 5u);
  EXPECT_DOUBLE_EQ(g.pose_track()[4].x_m, 1.0);
  EXPECT_DOUBLE_EQ(g.pose_track()[4].y_m, -1.0);
  EXPECT_DOUBLE_EQ(g.pose_track()[4].yaw_rad, 1.571);
  EXPECT_DOUBLE_EQ(g.pose_track()[4].altitude_m, 1.5);
  EXPECT_EQ(g.pose_track()[4].source, tl::kSourceSlamBoard);
  ASSERT_TRUE(g.slam_stats().has_value());
  EXPECT_EQ(g.slam_stats()->cycle_time_us, 420000u);
  ASSERT_EQ(g.texts().size(), 1u);
  EXPECT_EQ(g.texts()[0].text, "opening on the left");
  EXPECT_EQ(g.texts()[0].severity, tl::Severity::kWarning);
  ASSERT_EQ(g.fault_counters().count(tl::kSourceSlamBoard), 1u);
  EXPECT_EQ(g.fault_counters().at(tl::kSourceSlamBoard)[tl::Fault::kLaserTimeouts], 3u);
  ASSERT_TRUE(g.controller_state().has_value());
  EXPECT_EQ(g.controller_state()->wall_left_mm, 1900u);
  EXPECT_EQ(g.heartbeats().count(tl::kSourceNavBoard), 1u);
}

TEST(GroundStation, GarbageAndCorruptFramesAreCounted) {
  FakeBoard board;
  board.add({1, tl::Axis::kX, 0, 0, 1000, 10});
  auto good = board.take();
  auto bad = good;
  bad[12] ^= 0x80;
  std::vector<uint8_t> bytes = {0x13, 0x37, 0xA5};
  bytes.insert(bytes.end(), bad.begin(), bad.end());
  bytes.insert(bytes.end(), good.begin(), good.end());
  GroundStation g;
  g.receive(bytes, 0.0);
  EXPECT_EQ(g.link_stats().crc_errors, 1u);
  EXPECT_EQ(g.link_stats().bytes_dropped, 3u + bad.size());
  EXPECT_EQ(g.map().size(), 1u);
}

TEST(GroundStation, SendsItsHeartbeatAt1Hz) {
  GroundStation g;
  std::vector<uint8_t> out;
  g.advance(3.5, out);
  struct Count final : tl::Handler {
    int n = 0;
    void on_heartbeat(const tl::Heartbeat&, uint8_t source) override { n += source == tl::kSourceGroundStation; }
  } count;
  tl::Receiver rx(count);
  rx.push(icam::ByteView(out.data(), out.size()));
  EXPECT_EQ(count.n, 4);  // 0, 1, 2, 3 s
}

TEST(FaultName, NamesEachTelemetryFaultAndNumbersUnknownOnes) {
  EXPECT_EQ(fault_name(static_cast<std::size_t>(tl::Fault::kLaserErrors)), "laser_errors");
  EXPECT_EQ(fault_name(static_cast<std::size_t>(tl::Fault::kLaserFrozenScans)), "laser_frozen_scans");
  EXPECT_EQ(fault_name(static_cast<std::size_t>(tl::Fault::kVehicleYawJumps)), "vehicle_yaw_jumps");
  EXPECT_EQ(fault_name(tl::kFaultCount), "fault_" + std::to_string(tl::kFaultCount));
}

}  // namespace
