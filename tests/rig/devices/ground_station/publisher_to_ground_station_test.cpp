// End to end on the telemetry link: the firmware's map publisher (target/drivers/telemetry)
// on one side, the ground station twin on the other, a lossy line between. Whatever the line
// loses, the ground station notices and, once the line is clean again, holds exactly the
// board's map.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "protocol/telemetry/map_line.h"
#include "rig/devices/ground_station/ground_station.h"
#include "target/drivers/telemetry/map_publisher.h"
#include "target/drivers/telemetry/telemetry_client.h"
#include "tests/target/drivers/quadlink/fake_uart.h"

using namespace rig::devices::ground_station;
namespace tl = icam::telemetry;

namespace {

constexpr size_t kCapacity = 64;

struct Board {
  std::map<uint16_t, tl::MapLineData> map;
  uint16_t next_id = 1;
  void step(std::mt19937& rng) {
    const int changes = int(rng() % 5);
    for (int c = 0; c < changes; ++c) {
      const uint32_t r = rng() % 10;
      if (map.empty() || (r < 4 && map.size() < kCapacity)) {
        tl::MapLineData l{next_id++, (rng() % 2) ? tl::Axis::kY : tl::Axis::kX, int32_t(rng() % 20000) - 10000,
                          -int32_t(rng() % 5000), int32_t(rng() % 5000), uint16_t(2 + rng() % 100)};
        map[l.id] = l;
      } else {
        auto it = map.begin();
        std::advance(it, rng() % map.size());
        if (r < 8) {
          it->second.to_mm += 50;
          it->second.points += 1;
        } else {
          map.erase(it);
        }
      }
    }
  }
  std::vector<tl::MapLineData> lines() const {
    std::vector<tl::MapLineData> v;
    for (auto& [id, l] : map) v.push_back(l);
    std::reverse(v.begin(), v.end());  // the publisher must not rely on the order
    return v;
  }
};

void run(uint32_t seed, double loss_per_byte, bool busy_line) {
  std::mt19937 rng(seed);
  icam::test::FakeUart uart;
  icam::test::FakeClock clock;
  icam::drivers::TelemetryClient client(uart, clock, tl::kSourceSlamBoard);
  icam::drivers::MapPublisher<kCapacity> publisher;
  GroundStation ground;
  Board board;
  auto exchange = [&](double lossy) {
    client.poll();
    if (client.take_resend_request(nullptr)) publisher.request_snapshot();
    publisher.service(client.port());
    std::vector<uint8_t> bytes = uart.take_tx();
    std::vector<uint8_t> delivered;
    for (uint8_t b : bytes) {
      if (std::uniform_real_distribution<double>(0, 1)(rng) >= lossy) delivered.push_back(b);
    }
    const double t = clock.ms / 1000.0;
    ground.receive(delivered, t);
    std::vector<uint8_t> back;
    ground.advance(t, back);
    uart.queue(back);
  };
  // 120 lossy SLAM steps at 1 Hz, polled every 100 ms, then 20 clean ones.
  for (int step = 0; step < 140; ++step) {
    const bool lossy = step < 120;
    board.step(rng);
    uart.tx_room = (busy_line && lossy && rng() % 4 == 0) ? 100 : (1 << 20);
    auto lines = board.lines();  // publish() sorts it in place
    publisher.publish(lines.data(), lines.size(), client.port());
    for (int k = 0; k < 10; ++k) {
      clock.ms = uint32_t(step * 1000 + k * 100);
      uart.tx_room = 1 << 20;
      exchange(lossy ? loss_per_byte : 0.0);
    }
  }
  EXPECT_EQ(ground.map(), board.map) << seed;
  EXPECT_TRUE(ground.map_in_sync()) << seed;
  EXPECT_EQ(ground.map_revision(), publisher.revision()) << seed;
  EXPECT_EQ(ground.map_crc32(), publisher.checksum()) << seed;
  if (loss_per_byte > 0.0) {
    // Lost frames are noticed by the ground station, which asks for the map again.
    EXPECT_GT(ground.link_stats().errors() + ground.link_stats().frames_lost, 0u) << seed;
    EXPECT_GT(ground.counters().resend_requests_sent, 0u) << seed;
    EXPECT_GT(publisher.counters().snapshots_completed, 0u) << seed;
  } else if (busy_line) {
    // Changes that did not fit are replaced by a snapshot the board starts by itself.
    EXPECT_GT(publisher.counters().changes_not_sent, 0u) << seed;
    EXPECT_GT(publisher.counters().snapshots_completed, 0u) << seed;
    EXPECT_EQ(ground.counters().snapshots_completed, publisher.counters().snapshots_completed) << seed;
  } else {
    EXPECT_EQ(ground.counters().map_errors(), 0u) << seed;
    EXPECT_EQ(ground.counters().resend_requests_sent, 0u) << seed;
  }
}

TEST(PublisherToGroundStation, CleanLineNeverNeedsASnapshot) { run(1, 0.0, false); }
TEST(PublisherToGroundStation, LossyLineIsRepairedBySnapshots) {
  for (uint32_t seed = 2; seed < 6; ++seed) run(seed, 0.002, false);
}
TEST(PublisherToGroundStation, BusyLineIsRepairedBySnapshots) { run(7, 0.0, true); }

}  // namespace
