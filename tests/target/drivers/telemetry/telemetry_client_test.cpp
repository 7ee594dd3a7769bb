// A board's telemetry client and the map publisher, checked with the telemetry codec against
// the README's rules (one revision per change, checksum of the whole map, snapshots).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <vector>

#include "protocol/telemetry/map_line.h"
#include "protocol/telemetry/messages.h"
#include "protocol/telemetry/receiver.h"
#include "target/drivers/telemetry/map_publisher.h"
#include "target/drivers/telemetry/telemetry_client.h"
#include "tests/target/drivers/quadlink/fake_uart.h"

using namespace icam;
namespace tl = icam::telemetry;

namespace {

// What the ground station would see, message by message.
struct Seen final : tl::Handler {
  std::vector<tl::MapLine> lines;
  std::vector<tl::MapLineRemove> removes;
  std::vector<tl::MapChecksum> checksums;
  std::vector<tl::MapSnapshotBegin> snapshots;
  std::vector<tl::Heartbeat> heartbeats;
  std::vector<uint32_t> revisions;  // of changes, in order
  tl::Receiver rx{*this};
  void on_map_line(const tl::MapLine& m) override {
    lines.push_back(m);
    if (m.op != tl::MapOp::kSnapshot) revisions.push_back(m.revision);
  }
  void on_map_line_remove(const tl::MapLineRemove& m) override {
    removes.push_back(m);
    revisions.push_back(m.revision);
  }
  void on_map_checksum(const tl::MapChecksum& m) override { checksums.push_back(m); }
  void on_map_snapshot_begin(const tl::MapSnapshotBegin& m) override { snapshots.push_back(m); }
  void on_heartbeat(const tl::Heartbeat& m, uint8_t) override { heartbeats.push_back(m); }
  void take(test::FakeUart& uart) {
    auto b = uart.take_tx();
    rx.push(ByteView(b.data(), b.size()));
  }
};

struct Fixture {
  test::FakeUart uart;
  test::FakeClock clock;
  drivers::TelemetryClient client{uart, clock, tl::kSourceSlamBoard};
  drivers::MapPublisher<32> publisher;
  Seen seen;
  void publish(const std::vector<tl::MapLineData>& map) {
    publisher.publish(map.data(), map.size(), client.port());
    seen.take(uart);
  }
};

tl::MapLineData line(uint16_t id, int32_t offset = 0, uint16_t points = 5) {
  return {id, tl::Axis::kX, offset, -100, 100, points};
}

TEST(MapPublisher, SendsAddsUpdatesRemovesWithOneRevisionEachThenTheChecksum) {
  Fixture f;
  f.publish({line(3), line(1)});
  f.publish({line(1, 50), line(3), line(7)});  // update 1, add 7
  f.publish({line(7), line(1, 50)});           // remove 3
  EXPECT_EQ(f.seen.revisions, (std::vector<uint32_t>{1, 2, 3, 4, 5}));
  ASSERT_EQ(f.seen.lines.size(), 4u);
  EXPECT_EQ(f.seen.lines[0].op, tl::MapOp::kAdd);
  EXPECT_EQ(f.seen.lines[0].line.id, 1u);  // in id order
  EXPECT_EQ(f.seen.lines[2].op, tl::MapOp::kUpdate);
  EXPECT_EQ(f.seen.lines[2].line.offset_mm, 50);
  ASSERT_EQ(f.seen.removes.size(), 1u);
  EXPECT_EQ(f.seen.removes[0].id, 3u);
  ASSERT_EQ(f.seen.checksums.size(), 3u);
  std::vector<tl::MapLineData> final_map = {line(1, 50), line(7)};
  EXPECT_EQ(f.seen.checksums.back().revision, 5u);
  EXPECT_EQ(f.seen.checksums.back().line_count, 2u);
  EXPECT_EQ(f.seen.checksums.back().crc32, tl::map_crc32(final_map.data(), final_map.size()));
}

TEST(MapPublisher, UnchangedMapSendsOnlyTheChecksum) {
  Fixture f;
  f.publish({line(1), line(2)});
  f.publish({line(2), line(1)});
  EXPECT_EQ(f.seen.lines.size(), 2u);
  EXPECT_EQ(f.seen.checksums.size(), 2u);
  EXPECT_EQ(f.publisher.revision(), 2u);
}

TEST(MapPublisher, NoRoomAdvancesTheRevisionAndSendsASnapshotLater) {
  Fixture f;
  f.publish({line(1)});
  f.uart.tx_room = 40;  // one frame fits, not three
  f.publish({line(1), line(2), line(3)});
  EXPECT_EQ(f.publisher.revision(), 3u);  // 1 + two changes not sent
  EXPECT_EQ(f.publisher.counters().changes_not_sent, 1u);
  EXPECT_TRUE(f.publisher.snapshot_in_progress());
  f.uart.tx_room = 1 << 20;
  f.publisher.service(f.client.port());
  f.seen.take(f.uart);
  ASSERT_EQ(f.seen.snapshots.size(), 1u);
  EXPECT_EQ(f.seen.snapshots[0].revision, 3u);
  EXPECT_EQ(f.seen.snapshots[0].line_count, 3u);
  EXPECT_EQ(f.seen.checksums.back().revision, 3u);
  EXPECT_EQ(f.publisher.counters().snapshots_completed, 1u);
}

TEST(MapPublisher, SnapshotGoesOutOverSeveralCallsWhenTheLineIsBusy) {
  Fixture f;
  std::vector<tl::MapLineData> map;
  for (uint16_t id = 1; id <= 10; ++id) map.push_back(line(id));
  f.publish(map);
  f.publisher.request_snapshot();
  for (int i = 0; i < 20 && f.publisher.snapshot_in_progress(); ++i) {
    f.uart.tx_room = 70;  // two lines per call
    f.publisher.service(f.client.port());
    f.seen.take(f.uart);
  }
  EXPECT_FALSE(f.publisher.snapshot_in_progress());
  size_t snapshot_lines = 0;
  for (const auto& l : f.seen.lines) snapshot_lines += l.op == tl::MapOp::kSnapshot;
  EXPECT_EQ(snapshot_lines, 10u);
  EXPECT_EQ(f.seen.checksums.back().revision, 10u);
}

TEST(MapPublisher, LinesReadThroughAFunctionGoOutAsFromABuffer) {
  // publish_from() reads the map through the caller's function (the SLAM board converts
  // its map lines there, with no copy of the map): the same messages, byte for byte, as
  // publish() from a buffer, and the buffer is not reordered.
  const std::vector<std::vector<tl::MapLineData>> maps = {
      {line(5), line(2), line(9, 30)}, {line(9, 40), line(2), line(5), line(1)}, {line(1), line(9, 40)}};
  test::FakeUart ua, ub;
  test::FakeClock clock;
  drivers::TelemetryClient ca{ua, clock, tl::kSourceSlamBoard}, cb{ub, clock, tl::kSourceSlamBoard};
  drivers::MapPublisher<32> pa, pb;
  int calls = 0;
  for (const auto& m : maps) {
    const std::vector<tl::MapLineData> before = m;
    pa.publish(m.data(), m.size(), ca.port());
    EXPECT_EQ(m, before);
    pb.publish_from([&](size_t i) { ++calls; return m[i]; }, m.size(), cb.port());
    EXPECT_EQ(ua.take_tx(), ub.take_tx());
  }
  EXPECT_GT(calls, 0);
  EXPECT_EQ(pa.checksum(), pb.checksum());
  EXPECT_EQ(pb.line_count(), 2u);
  EXPECT_EQ(pb.counters().adds, pa.counters().adds);
}

TEST(MapPublisher, DuplicateIdsAndOverCapacityAreCounted) {
  Fixture f;
  f.publish({line(1, 0), line(1, 99)});
  EXPECT_EQ(f.publisher.counters().duplicate_ids, 1u);
  EXPECT_EQ(f.publisher.line_count(), 1u);
  std::vector<tl::MapLineData> big;
  for (uint16_t id = 1; id <= 40; ++id) big.push_back(line(id));
  f.publish(big);
  EXPECT_EQ(f.publisher.counters().lines_refused, 8u);
  EXPECT_EQ(f.publisher.line_count(), 32u);
}

TEST(TelemetryClient, ResendRequestsAndGroundHeartbeatsAreSeen) {
  test::FakeUart uart;
  test::FakeClock clock;
  drivers::TelemetryClient client(uart, clock, tl::kSourceSlamBoard);
  auto ground = tl::make_encoder(tl::kSourceGroundStation);
  uint8_t buf[framing::kMaxFrame];
  size_t n = ground.encode(tl::MapResendRequest{tl::ResendReason::kChecksumMismatch}, buf, sizeof buf);
  uart.queue(std::vector<uint8_t>(buf, buf + n));
  n = ground.encode(tl::Heartbeat{5}, buf, sizeof buf);
  uart.queue(std::vector<uint8_t>(buf, buf + n));
  client.poll();
  tl::ResendReason reason{};
  EXPECT_TRUE(client.take_resend_request(&reason));
  EXPECT_EQ(reason, tl::ResendReason::kChecksumMismatch);
  EXPECT_FALSE(client.take_resend_request(&reason));
  EXPECT_TRUE(client.ground_station_alive());
  clock.ms = 3001;
  client.poll();
  EXPECT_FALSE(client.ground_station_alive());
}

TEST(TelemetryClient, SendsA1HzHeartbeat) {
  Fixture f;
  for (uint32_t t = 0; t <= 2500; t += 100) {
    f.clock.ms = t;
    f.client.poll();
  }
  f.seen.take(f.uart);
  EXPECT_EQ(f.seen.heartbeats.size(), 3u);  // 0, 1000, 2000 ms
}

}  // namespace
