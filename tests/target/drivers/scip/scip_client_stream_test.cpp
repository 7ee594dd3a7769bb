// Streaming against the scripted sensor: what is accepted, what is dropped and counted, and
// how the client gets a stalled stream back (scip2.md "Field failure modes").
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "tests/target/drivers/scip/scip_bench.h"

namespace icam::test {
namespace {

using drivers::ScipClientState;
using drivers::ScipFault;
using Lines = std::vector<std::string>;

const std::string kSlamMd = "MD0000108004700";
constexpr uint32_t kStreamPeriodMs = 200;  // (7 + 1) x 25 ms
constexpr uint32_t kRecoveryBudgetMs = 2000;

Lines commands_after(const ScriptedSensor& s, uint32_t t_ms) {
  Lines out;
  for (const auto& c : s.commands) {
    if (c.first > t_ms) out.push_back(c.second);
  }
  return out;
}

TEST(ScipClientStream, ScansCarryTheSensorsRangesAndBothStamps) {
  ScipBench bench;
  ASSERT_TRUE(bench.run_until_scans(10, 4000));
  for (size_t k = 0; k < bench.scans.size(); ++k) {
    const GotScan& g = bench.scans[k];
    const SentBlock& b = bench.sensor->blocks[k];
    EXPECT_EQ(g.sensor_stamp_raw, b.stamp_raw);
    ASSERT_EQ(g.ranges_mm.size(), 271u);
    for (size_t i = 0; i < g.ranges_mm.size(); ++i) ASSERT_EQ(g.ranges_mm[i], b.ranges_mm[i]);
    // Error codes below DMIN are kept as they are.
    EXPECT_EQ(g.ranges_mm[7], 1);
    // Board stamp: the step that read the block's first byte.
    EXPECT_GE(g.board_stamp_ms, b.queued_ms);
    EXPECT_LE(g.board_stamp_ms, b.queued_ms + 1u);
    EXPECT_EQ(g.sequence, k + 1);
    if (k > 0) {
      EXPECT_EQ(g.sensor_stamp_ms - bench.scans[k - 1].sensor_stamp_ms, kStreamPeriodMs);
    }
  }
  EXPECT_EQ(bench.counters().stamp_jumps, 0u);
}

TEST(ScipClientStream, CorruptedChecksumDropsThatScanAndTakesTheNext) {
  drivers::ScipClientParams params = slam_params();
  params.max_repaired_lines = 0;  // no line repair: Hokuyo's library's behaviour
  ScipBench bench({}, params);
  ASSERT_TRUE(bench.run_until_scans(3, 3000));
  bench.sensor->corrupt_blocks = 1;
  ASSERT_TRUE(bench.run_until_scans(6, 2000));
  EXPECT_EQ(bench.counters().scans_dropped_checksum, 1u);
  EXPECT_EQ(bench.client->last_fault(), ScipFault::kChecksum);
  // The corrupted block's stamp never appears; the one after it does, 400 ms after the last.
  const SentBlock* bad = nullptr;
  for (const SentBlock& b : bench.sensor->blocks) {
    if (b.corrupted) bad = &b;
  }
  ASSERT_NE(bad, nullptr);
  for (const GotScan& g : bench.scans) EXPECT_NE(g.sensor_stamp_raw, bad->stamp_raw);
  EXPECT_EQ(bench.scans[3].sensor_stamp_raw, bad->stamp_raw + kStreamPeriodMs);
  EXPECT_EQ(bench.scans[3].sensor_stamp_ms - bench.scans[2].sensor_stamp_ms, 2 * kStreamPeriodMs);
  // No recovery for one bad line: the stream is fine.
  EXPECT_EQ(bench.counters().stalls, 0u);
  EXPECT_EQ(bench.client->state(), ScipClientState::kStreaming);
}

TEST(ScipClientStream, DamagedBlocksKeepTheStreamAliveWithoutARestart) {
  // Five damaged blocks in a row (1 s, beyond the 600 ms stall time-out) with repair off:
  // each is dropped, but each proves the stream runs, so no QT/MD restart (which would
  // lose the blocks after them too).
  drivers::ScipClientParams params = slam_params();
  params.max_repaired_lines = 0;
  ScipBench bench({}, params);
  ASSERT_TRUE(bench.run_until_scans(3, 3000));
  const uint32_t from_ms = bench.clock.true_ms();
  bench.sensor->corrupt_blocks = 5;
  ASSERT_TRUE(bench.run_until_scans(5, 3000));
  const auto& c = bench.counters();
  EXPECT_EQ(c.scans_dropped_checksum, 5u);
  EXPECT_EQ(c.stalls, 0u);
  EXPECT_TRUE(commands_after(*bench.sensor, from_ms).empty());
  EXPECT_EQ(bench.scans[3].sensor_stamp_ms - bench.scans[2].sensor_stamp_ms, 6 * kStreamPeriodMs);
}

TEST(ScipClientStream, CorruptedLineIsRepairedAndTheRestOfTheScanKept) {
  ScipBench bench;  // default: up to max_repaired_lines damaged lines kept
  ASSERT_TRUE(bench.run_until_scans(3, 3000));
  bench.sensor->corrupt_blocks = 1;  // the first data line's checksum character
  ASSERT_TRUE(bench.run_until_scans(6, 2000));
  const auto& c = bench.counters();
  EXPECT_EQ(c.scans_dropped_checksum, 0u);
  EXPECT_EQ(c.scans_repaired, 1u);
  EXPECT_EQ(c.lines_repaired, 1u);
  EXPECT_EQ(bench.client->last_fault(), ScipFault::kChecksum);
  const SentBlock* bad = nullptr;
  for (const SentBlock& b : bench.sensor->blocks) {
    if (b.corrupted) bad = &b;
  }
  ASSERT_NE(bad, nullptr);
  const GotScan& g = bench.scans[3];
  ASSERT_EQ(g.sensor_stamp_raw, bad->stamp_raw);  // the damaged block was published
  ASSERT_EQ(g.ranges_mm.size(), bad->ranges_mm.size());
  // The first data line holds 64 characters: values 0..20 whole and value 21 in part.
  for (size_t i = 0; i < g.ranges_mm.size(); ++i) {
    EXPECT_EQ(g.ranges_mm[i], i <= 21 ? scip::kRepairedValue : bad->ranges_mm[i]) << "value " << i;
  }
  EXPECT_EQ(c.stalls, 0u);
  EXPECT_EQ(bench.client->state(), ScipClientState::kStreaming);
}

TEST(ScipClientStream, StallIsRecoveredWithQtAndMdWithinTwoSeconds) {
  ScipBench bench;
  ASSERT_TRUE(bench.run_until_scans(5, 3000));
  const uint32_t stop_ms = bench.clock.true_ms();
  bench.sensor->stream_stops_at_ms = stop_ms;  // silence after streaming; commands still work
  const uint32_t last_good_ms = bench.scans.back().board_stamp_ms;
  ASSERT_TRUE(bench.run_until(
      [&] { return bench.client->state() == ScipClientState::kRecovering; }, 2000));
  ASSERT_TRUE(bench.run_until_scans(6, 3000));
  const uint32_t back_ms = bench.scans[5].published_ms;
  // The stall starts when the next block was due.
  const uint32_t stall_start_ms = last_good_ms + kStreamPeriodMs;
  std::printf("stall recovery: %u ms from the missing block to the next published scan "
              "(%u ms from the last good one)\n",
              back_ms - stall_start_ms, back_ms - last_good_ms);
  EXPECT_LT(back_ms - stall_start_ms, kRecoveryBudgetMs);
  EXPECT_LT(back_ms - last_good_ms, kRecoveryBudgetMs);
  EXPECT_EQ(commands_after(*bench.sensor, stop_ms), (Lines{"QT", kSlamMd}));
  const auto& c = bench.counters();
  EXPECT_EQ(c.stalls, 1u);
  EXPECT_EQ(c.recoveries, 1u);
  EXPECT_EQ(c.reconnects, 0u);
  EXPECT_EQ(bench.client->state(), ScipClientState::kStreaming);
  // The stream after the recovery is the same stream: stamps keep counting.
  EXPECT_GT(bench.scans[5].sensor_stamp_ms, bench.scans[4].sensor_stamp_ms);
  EXPECT_EQ(c.stamp_jumps, 0u);
}

TEST(ScipClientStream, RepeatedStallsAreEachRecovered) {
  ScipBench bench;
  ASSERT_TRUE(bench.run_until_scans(2, 3000));
  for (int k = 0; k < 3; ++k) {
    bench.sensor->stream_stops_at_ms = bench.clock.true_ms();
    const size_t before = bench.scans.size();
    const uint32_t last_good_ms = bench.scans.back().board_stamp_ms;
    ASSERT_TRUE(bench.run_until_scans(before + 2, 3000));
    EXPECT_LT(bench.scans[before].published_ms - last_good_ms, kRecoveryBudgetMs);
  }
  EXPECT_EQ(bench.counters().stalls, 3u);
  EXPECT_EQ(bench.counters().recoveries, 3u);
}

TEST(ScipClientStream, UnpluggedCableMidStreamFallsBackToReconnect) {
  ScipBench bench;
  ASSERT_TRUE(bench.run_until_scans(3, 3000));
  const uint32_t unplug_ms = bench.clock.true_ms();
  bench.sensor->dead_from_ms = unplug_ms;
  bench.sensor->dead_until_ms = unplug_ms + 3000;
  bench.run_for(2500);
  EXPECT_EQ(bench.counters().stalls, 1u);
  EXPECT_GE(bench.counters().reconnects, 1u);  // QT unanswered: start over
  EXPECT_NE(bench.client->state(), ScipClientState::kStreaming);
  ASSERT_TRUE(bench.run_until_scans(4, 3000));
  // Back within about one connect of the cable returning.
  EXPECT_LT(bench.scans[3].published_ms - (unplug_ms + 3000), 1200u);
  EXPECT_EQ(bench.counters().recoveries, 1u);
  const Lines after = commands_after(*bench.sensor, unplug_ms + 3000);
  ASSERT_GE(after.size(), 3u);
  EXPECT_EQ(Lines(after.end() - 3, after.end()), (Lines{"QT", "PP", kSlamMd}));
}

TEST(ScipClientStream, PowerCycledUrgComesBackInScip11AndIsSwitchedAgain) {
  ScriptedSensor::Options opt;
  opt.scip11 = true;
  opt.pp_reply = wire::kPpUrg04lx;
  opt.motor_period_ms = 100;
  opt.bit_rate_bps = 19200;  // its default, at power-up and after the power cycle
  opt.stamp_offset_ms = 50000;
  drivers::ScipClientParams p = slam_params();
  p.model = drivers::ScipModel::kUrg04lx;
  p.interval = 1;  // 2 x 100 ms: 5 scans/s
  ScipBench bench(opt, p);
  ASSERT_TRUE(bench.run_until_scans(3, 3000));
  const uint32_t off_ms = bench.clock.true_ms();
  bench.sensor->power_cycle(1000);
  ASSERT_TRUE(bench.run_until_scans(5, 5000));
  const Lines after = commands_after(*bench.sensor, off_ms + 1000);
  ASSERT_GE(after.size(), 5u);
  // Found at 19200 (the empty line + QT of the search), switched to SCIP 2.0 and to 115200.
  ASSERT_GE(after.size(), 7u);
  EXPECT_EQ(Lines(after.end() - 7, after.end()),
            (Lines{"", "QT", "SCIP2.0", "QT", "SS115200", "PP", "MD0044072504100"}));
  EXPECT_EQ(bench.sensor->bit_rate_bps(), 115200u);
  EXPECT_EQ(bench.counters().bit_rate_changes, 2u);  // at power-up and after the cycle
  // Its timer restarted from 0: a jump, yet the unwrapped stamps keep growing.
  EXPECT_EQ(bench.counters().stamp_jumps, 1u);
  EXPECT_LT(bench.scans[3].sensor_stamp_raw, bench.scans[2].sensor_stamp_raw);
  EXPECT_GT(bench.scans[3].sensor_stamp_ms, bench.scans[2].sensor_stamp_ms);
  EXPECT_EQ(bench.counters().stalls, 1u);
  EXPECT_EQ(bench.counters().recoveries, 1u);
  EXPECT_LT(bench.scans[3].published_ms - (off_ms + 1000), kRecoveryBudgetMs);
}

TEST(ScipClientStream, TimeStampWrapAt2To24IsUnwrapped) {
  ScriptedSensor::Options opt;
  opt.stamp_offset_ms = (1u << 24) - 3000u;  // the sensor's counter wraps at board time 3000
  ScipBench bench(opt);
  ASSERT_TRUE(bench.run_until_scans(12, 5000));
  bool wrapped = false;
  for (size_t k = 1; k < bench.scans.size(); ++k) {
    const GotScan& a = bench.scans[k - 1];
    const GotScan& b = bench.scans[k];
    if (b.sensor_stamp_raw < a.sensor_stamp_raw) {
      wrapped = true;
      EXPECT_EQ(b.sensor_stamp_ms, uint64_t{b.sensor_stamp_raw} + (1u << 24));
    }
    EXPECT_EQ(b.sensor_stamp_ms - a.sensor_stamp_ms, kStreamPeriodMs);
  }
  EXPECT_TRUE(wrapped);
  EXPECT_EQ(bench.counters().stamp_jumps, 0u);
  EXPECT_EQ(bench.counters().scans_good, bench.scans.size());
}

TEST(ScipClientStream, BoardClockWrapAt2To32IsHarmless) {
  // The board clock wraps after 49.7 days; the board starts 1.5 s before it does.
  ScipBench bench({}, slam_params(), 1, /*board_offset_ms=*/0xFFFFFFFFu - 2500u);
  ASSERT_TRUE(bench.run_until_scans(10, 5000));
  bool crossed = false;
  for (size_t k = 1; k < bench.scans.size(); ++k) {
    crossed = crossed || bench.scans[k].board_stamp_ms < bench.scans[k - 1].board_stamp_ms;
    EXPECT_EQ(bench.scans[k].sensor_stamp_ms - bench.scans[k - 1].sensor_stamp_ms, kStreamPeriodMs);
    EXPECT_EQ(bench.scans[k].board_stamp_ms - bench.scans[k - 1].board_stamp_ms, kStreamPeriodMs);
  }
  EXPECT_TRUE(crossed);
  const auto& c = bench.counters();
  EXPECT_EQ(c.timeouts + c.stalls + c.reconnects + c.stamp_jumps, 0u);
}

TEST(ScipClientStream, RepeatedTimeStampDropsTheScan) {
  ScipBench bench;
  ASSERT_TRUE(bench.run_until_scans(3, 3000));
  bench.sensor->repeat_stamps = 1;
  ASSERT_TRUE(bench.run_until_scans(5, 2000));
  EXPECT_EQ(bench.counters().scans_dropped_repeated_stamp, 1u);
  EXPECT_EQ(bench.client->last_fault(), ScipFault::kRepeatedStamp);
  for (size_t k = 1; k < bench.scans.size(); ++k) {
    EXPECT_GT(bench.scans[k].sensor_stamp_raw, bench.scans[k - 1].sensor_stamp_raw);
  }
  // The scan after the repeat follows the last accepted one by two periods.
  EXPECT_EQ(bench.scans[3].sensor_stamp_ms - bench.scans[2].sensor_stamp_ms, 2 * kStreamPeriodMs);
  EXPECT_EQ(bench.counters().stamp_jumps, 0u);
}

TEST(ScipClientStream, StampJumpIsCountedAndTheUnwrappedStampStaysMonotonic) {
  ScriptedSensor::Options opt;
  opt.stamp_offset_ms = 100000;  // room to step back without wrapping
  ScipBench bench(opt);
  ASSERT_TRUE(bench.run_until_scans(3, 3000));
  bench.sensor->shift_stamps(-5000);  // the sensor's timer steps back 5 s
  ASSERT_TRUE(bench.run_until_scans(6, 2000));
  EXPECT_EQ(bench.counters().stamp_jumps, 1u);
  EXPECT_EQ(bench.counters().scans_good, 6u);  // the scans are kept
  EXPECT_LT(bench.scans[3].sensor_stamp_raw, bench.scans[2].sensor_stamp_raw);
  for (size_t k = 1; k < bench.scans.size(); ++k) {
    // Across the jump the board clock's advance is used: the same 200 ms.
    EXPECT_EQ(bench.scans[k].sensor_stamp_ms - bench.scans[k - 1].sensor_stamp_ms, kStreamPeriodMs);
  }
}

TEST(ScipClientStream, BlockWithAnErrorStatusRestartsTheStreamAtOnce) {
  ScriptedSensor::Options opt;
  opt.auto_blocks = false;
  drivers::ScipClientParams p = slam_params();
  p.start_step = 540;
  p.end_step = 555;
  ScipBench bench(opt, p);
  ASSERT_TRUE(bench.run_until(
      [&] { return bench.client->state() == ScipClientState::kStreaming; }, 2000));
  const uint32_t t = bench.clock.true_ms();
  bench.sensor->send_raw("MD0540055504700\n50U\n\n");  // 50: a hardware error (checksum U)
  bench.run_for(20);
  EXPECT_EQ(bench.counters().unexpected_statuses, 1u);
  EXPECT_EQ(bench.client->last_fault(), ScipFault::kUnexpectedStatus);
  bench.run_for(200);
  EXPECT_EQ(commands_after(*bench.sensor, t), (Lines{"QT", "MD0540055504700"}));
}

TEST(ScipClientStream, PartialBlockThenSilenceIsATimeoutAndTheNextBlockIsTaken) {
  ScriptedSensor::Options opt;
  opt.auto_blocks = false;
  drivers::ScipClientParams p = slam_params();
  p.start_step = 540;
  p.end_step = 555;
  ScipBench bench(opt, p);
  ASSERT_TRUE(bench.run_until(
      [&] { return bench.client->state() == ScipClientState::kStreaming; }, 2000));
  bench.sensor->send_raw("MD0540055504700\n99b\nm2@0?\n0CB1D");  // cut mid-line
  bench.run_for(150);
  EXPECT_EQ(bench.counters().timeouts, 1u);
  EXPECT_TRUE(bench.scans.empty());
  // Typed: stamp 16000200 = m2C8 (+ checksum), values 1000 2000 3000 and error code 4.
  bench.sensor->send_raw("MD0540055504700\n99b\nm2C8J\n0?X0O@0^h004@\n\n");
  bench.run_for(20);
  ASSERT_EQ(bench.scans.size(), 1u);
  EXPECT_EQ(bench.scans[0].ranges_mm, (std::vector<uint16_t>{1000, 2000, 3000, 4}));
  EXPECT_EQ(bench.scans[0].sensor_stamp_raw, 16000200u);
  EXPECT_EQ(bench.counters().scans_dropped_checksum + bench.counters().scans_dropped_malformed, 0u);
}

// A client configured for one narrow literal scan, streaming, with the test sending blocks.
class LiteralStream : public ::testing::Test {
 protected:
  void SetUp() override {
    ScriptedSensor::Options opt;
    opt.auto_blocks = false;
    drivers::ScipClientParams p = slam_params();
    p.start_step = 540;
    p.end_step = 555;
    bench = std::make_unique<ScipBench>(opt, p);
    ASSERT_TRUE(bench->run_until(
        [&] { return bench->client->state() == ScipClientState::kStreaming; }, 2000));
  }
  std::unique_ptr<ScipBench> bench;
};

// Typed from scip2.md: stamp 16000000 (m2@0), values 1234 5432 60000 1.
const char* const kLiteralBlock = "MD0540055504700\n99b\nm2@0?\n0CB1Dh>YP001:\n\n";

TEST_F(LiteralStream, NoiseBytesAreCountedAndSkipped) {
  bench->sensor->send_raw(std::string("\x00\xff\x13\n\n", 5));  // a burst of noise, then quiet
  bench->sensor->send_raw(kLiteralBlock);
  bench->run_for(20);
  EXPECT_EQ(bench->counters().malformed_bytes, 3u);
  EXPECT_EQ(bench->counters().resyncs, 1u);
  ASSERT_EQ(bench->scans.size(), 1u);
  EXPECT_EQ(bench->scans[0].ranges_mm, (std::vector<uint16_t>{1234, 5432, 60000, 1}));
}

TEST_F(LiteralStream, NoiseLineDoesNotCostTheNextBlock) {
  // Noise ended by a single LF, then at once a good block: only the noise is lost.
  bench->sensor->send_raw(std::string("\x00\xff\x13\n", 4) + kLiteralBlock);
  bench->run_for(20);
  EXPECT_EQ(bench->counters().malformed_bytes, 3u);
  EXPECT_EQ(bench->counters().resyncs, 1u);
  EXPECT_EQ(bench->scans.size(), 1u);
}

TEST_F(LiteralStream, BlockOfAnotherRequestIsNotTaken) {
  // Cluster 02 instead of 04: not our stream (the remaining-count digits may differ, these
  // may not).
  bench->sensor->send_raw("MD0540055502700\n99b\nm2@0?\n0CB1Dh>YP001:\n\n");
  bench->run_for(20);
  EXPECT_TRUE(bench->scans.empty());
  EXPECT_EQ(bench->counters().resyncs, 1u);
  bench->sensor->send_raw(kLiteralBlock);
  bench->run_for(20);
  EXPECT_EQ(bench->scans.size(), 1u);
}

TEST_F(LiteralStream, RangeBeyond16BitsDropsTheScan) {
  // 65536 = "G00": a value no uint16 holds (the 3-character encoding reaches 262143).
  bench->sensor->send_raw("MD0540055504700\n99b\nm2@0?\n0CB1DhG00001" +
                          std::string(1, wire::checksum("0CB1DhG00001")) + "\n\n");
  bench->run_for(20);
  EXPECT_TRUE(bench->scans.empty());
  EXPECT_EQ(bench->counters().scans_dropped_malformed, 1u);
  EXPECT_EQ(bench->client->last_fault(), ScipFault::kMalformed);
}

TEST_F(LiteralStream, ShortScanIsDroppedAsMalformed) {
  // Three values where four are due.
  bench->sensor->send_raw("MD0540055504700\n99b\nm2@0?\n0CB1Dh>YP" +
                          std::string(1, wire::checksum("0CB1Dh>YP")) + "\n\n");
  bench->run_for(20);
  EXPECT_TRUE(bench->scans.empty());
  EXPECT_EQ(bench->counters().scans_dropped_malformed, 1u);
}

TEST(ScipClientStream, HeldScanIsNeverOverwrittenAndMissesAreCounted) {
  ScipBench bench;
  ASSERT_TRUE(bench.run_until_scans(2, 3000));
  bench.hold = true;
  ASSERT_TRUE(bench.run_until([&] { return bench.client->scan_ready(); }, 1000));
  const drivers::ScanView held = bench.client->latest_scan();
  const std::vector<uint16_t> copy(held.ranges_mm, held.ranges_mm + held.count);
  bench.run_for(1000);  // about 5 more scans arrive meanwhile
  const drivers::ScanView& now = bench.client->latest_scan();
  EXPECT_EQ(now.sequence, held.sequence);
  EXPECT_EQ(now.sensor_stamp_ms, held.sensor_stamp_ms);
  EXPECT_EQ(std::vector<uint16_t>(now.ranges_mm, now.ranges_mm + now.count), copy);
  EXPECT_GE(bench.counters().scans_missed, 4u);
  // After release, the next scan published is a fresh one.
  const uint32_t release_ms = bench.clock.now_ms();
  bench.hold = false;
  bench.client->release();
  const size_t before = bench.scans.size();
  ASSERT_TRUE(bench.run_until_scans(before + 1, 1000));
  EXPECT_GT(bench.scans[before].board_stamp_ms, release_ms);
  EXPECT_EQ(bench.scans[before].sequence, held.sequence + 1);
}

// One scenario with every fault, run under several deliveries; the results must not depend
// on how the bytes were cut. Slower hand-over can move the moment MD goes out past a motor
// turn, which shifts every stamp by 25 ms, so stamps are compared relative to the first scan.
struct Outcome {
  std::vector<std::vector<uint16_t>> ranges;
  std::vector<uint32_t> raw_stamps;  // minus the first, mod 2^24
  std::vector<uint64_t> stamps;      // minus the first
  drivers::ScipClientCounters counters;
};

Outcome run_faulty_scenario(size_t max_per_read, size_t max_step_bytes, uint32_t seed) {
  ScriptedSensor::Options opt;
  opt.old_stream = "MD0000108004300";
  opt.stamp_offset_ms = (1u << 24) - 4000u;
  ScipBench bench(opt);
  bench.uart.max_bytes_per_read = max_per_read;
  bench.uart.max_random_step_bytes = max_step_bytes;
  bench.uart.seed(seed);
  bench.run_for(2000);
  bench.sensor->corrupt_blocks = 1;
  bench.run_for(600);
  bench.sensor->repeat_stamps = 1;
  bench.run_for(600);
  bench.sensor->stream_stops_at_ms = bench.clock.true_ms();
  bench.run_for(3000);
  Outcome o;
  for (const GotScan& g : bench.scans) {
    o.ranges.push_back(g.ranges_mm);
    o.raw_stamps.push_back((g.sensor_stamp_raw - bench.scans[0].sensor_stamp_raw) & 0xFFFFFFu);
    o.stamps.push_back(g.sensor_stamp_ms - bench.scans[0].sensor_stamp_ms);
  }
  o.counters = bench.counters();
  return o;
}

void expect_same(const Outcome& a, const Outcome& b) {
  EXPECT_EQ(a.ranges, b.ranges);
  EXPECT_EQ(a.raw_stamps, b.raw_stamps);
  EXPECT_EQ(a.stamps, b.stamps);
  const auto& x = a.counters;
  const auto& y = b.counters;
  EXPECT_EQ(x.scans_good, y.scans_good);
  EXPECT_EQ(x.scans_dropped_checksum, y.scans_dropped_checksum);
  EXPECT_EQ(x.scans_repaired, y.scans_repaired);
  EXPECT_EQ(x.lines_repaired, y.lines_repaired);
  EXPECT_EQ(x.scans_dropped_malformed, y.scans_dropped_malformed);
  EXPECT_EQ(x.scans_dropped_repeated_stamp, y.scans_dropped_repeated_stamp);
  EXPECT_EQ(x.stamp_jumps, y.stamp_jumps);
  EXPECT_EQ(x.timeouts, y.timeouts);
  EXPECT_EQ(x.stalls, y.stalls);
  EXPECT_EQ(x.recoveries, y.recoveries);
  EXPECT_EQ(x.reconnects, y.reconnects);
  EXPECT_EQ(x.unexpected_statuses, y.unexpected_statuses);
}

TEST(ScipClientStream, ByteByByteAndChunkedDeliveryGiveTheSameScans) {
  const Outcome whole = run_faulty_scenario(SIZE_MAX, 0, 1);
  // The scenario did exercise every fault.
  ASSERT_GE(whole.ranges.size(), 15u);
  EXPECT_EQ(whole.counters.scans_repaired, 1u);  // the corrupted block, its line repaired
  EXPECT_EQ(whole.counters.scans_dropped_repeated_stamp, 1u);
  EXPECT_EQ(whole.counters.stalls, 1u);
  EXPECT_EQ(whole.counters.recoveries, 1u);
  EXPECT_GE(whole.counters.resyncs, 1u);
  {
    SCOPED_TRACE("one byte per read");
    expect_same(whole, run_faulty_scenario(1, 0, 1));
  }
  for (uint32_t seed : {2u, 3u, 4u}) {
    SCOPED_TRACE("random chunks, seed " + std::to_string(seed));
    expect_same(whole, run_faulty_scenario(7, 64, seed));
  }
}

}  // namespace
}  // namespace icam::test
