// Minutes of streaming with a random field failure every few seconds (scip2.md "Field failure
// modes"): whatever happens, every published scan is one the sensor really sent intact, the
// unwrapped stamps only grow, and the stream is back within the recovery budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>

#include "tests/target/drivers/scip/scip_bench.h"

namespace icam::test {
namespace {

using drivers::ScipClientState;

constexpr uint32_t kRecoveryBudgetMs = 2000;

enum class Fault { kCorrupt, kRepeat, kNoise, kStall, kUnplug, kStampShift, kFlip, kCount };

class ScipClientSoak : public ::testing::TestWithParam<uint32_t> {};

TEST_P(ScipClientSoak, EveryFaultIsSurvivedAndNothingFalseIsPublished) {
  std::mt19937 rng(GetParam());
  ScriptedSensor::Options opt;
  opt.stamp_offset_ms = (1u << 24) - 60000u;  // the counter wraps a minute in
  ScipBench bench(opt, slam_params(), /*step_ms=*/1 + GetParam() % 10);
  ASSERT_TRUE(bench.run_until_scans(1, 3000));

  int faults = 0;
  // Longest time from the last good scan to the first scan begun after the fault, minus the
  // outage, per kind of fault: the measured recovery bound.
  uint32_t worst_ms[static_cast<int>(Fault::kCount)] = {};
  for (int round = 0; round < 80; ++round) {
    bench.run_for(std::uniform_int_distribution<uint32_t>(1000, 4000)(rng));
    const auto fault = static_cast<Fault>(
        std::uniform_int_distribution<int>(0, static_cast<int>(Fault::kCount) - 1)(rng));
    uint32_t outage_ms = 0;
    switch (fault) {
      case Fault::kCorrupt: bench.sensor->corrupt_blocks = 1; break;
      case Fault::kRepeat: bench.sensor->repeat_stamps = 1; break;
      case Fault::kNoise: {
        std::string noise;
        const int n = std::uniform_int_distribution<int>(1, 40)(rng);
        for (int i = 0; i < n; ++i) {
          noise += static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
        }
        bench.sensor->send_raw(noise);
        break;
      }
      case Fault::kStall: bench.sensor->stream_stops_at_ms = bench.clock.true_ms(); break;
      case Fault::kUnplug:
        outage_ms = std::uniform_int_distribution<uint32_t>(200, 3000)(rng);
        bench.sensor->dead_from_ms = bench.clock.true_ms();
        bench.sensor->dead_until_ms = bench.clock.true_ms() + outage_ms;
        break;
      case Fault::kStampShift:
        bench.sensor->shift_stamps(std::uniform_int_distribution<int32_t>(-100000, 100000)(rng));
        break;
      case Fault::kFlip:
        bench.sensor->flip_rng.seed(GetParam() * 1000u + static_cast<uint32_t>(round));
        bench.sensor->flip_blocks = std::uniform_int_distribution<int>(1, 5)(rng);
        break;
      case Fault::kCount: break;
    }
    ++faults;
    // Measured from the last good scan: stricter than from the moment the stream was cut.
    const uint32_t from_ms = bench.scans.back().board_stamp_ms;
    // The first scan the sensor began sending after the fault was over (a block already on
    // the line when the cable was pulled still arrives, and proves nothing).
    const uint32_t over_ms = bench.clock.now_ms() + outage_ms;
    auto came_back = [&] { return bench.scans.back().board_stamp_ms > over_ms; };
    ASSERT_TRUE(bench.run_until(came_back, outage_ms + kRecoveryBudgetMs + 1000))
        << "round " << round << " fault " << static_cast<int>(fault);
    const uint32_t back_ms = bench.scans.back().published_ms;
    EXPECT_LT(back_ms - from_ms, outage_ms + kRecoveryBudgetMs)
        << "round " << round << " fault " << static_cast<int>(fault);
    uint32_t& worst = worst_ms[static_cast<int>(fault)];
    worst = std::max(worst, back_ms - from_ms - outage_ms);
  }
  std::printf("seed %u, step %u ms: worst ms from last good scan to the stream back (outage "
              "excluded): corrupt %u, repeat %u, noise %u, stall %u, unplug %u, stamp shift %u, "
              "byte flips %u\n",
              GetParam(), 1 + GetParam() % 10, worst_ms[0], worst_ms[1], worst_ms[2],
              worst_ms[3], worst_ms[4], worst_ms[5], worst_ms[6]);
  bench.run_for(1000);
  EXPECT_EQ(bench.client->state(), ScipClientState::kStreaming);
  ASSERT_GT(faults, 0);

  // Nothing false was published: every value is the one sent, or (a repaired line of a
  // damaged block) reads kRepairedValue, and the client counted each such scan.
  uint32_t repaired = 0;
  for (size_t k = 0; k < bench.scans.size(); ++k) {
    const GotScan& g = bench.scans[k];
    bool found = false;
    bool found_repaired = false;
    for (const SentBlock& b : bench.sensor->blocks) {
      if (b.stamp_raw != g.sensor_stamp_raw || b.repeated_stamp) continue;
      if (b.ranges_mm.size() != g.ranges_mm.size()) continue;
      bool same = true;
      bool same_but_repaired = true;
      for (size_t i = 0; i < b.ranges_mm.size(); ++i) {
        same = same && b.ranges_mm[i] == g.ranges_mm[i];
        same_but_repaired = same_but_repaired && (b.ranges_mm[i] == g.ranges_mm[i] ||
                                                  g.ranges_mm[i] == scip::kRepairedValue);
      }
      found = found || (same && !b.corrupted);
      found_repaired = found_repaired || (same_but_repaired && b.corrupted);
    }
    if (!found && found_repaired) ++repaired;
    EXPECT_TRUE(found || found_repaired) << "scan " << k << " was never sent (or repaired)";
    if (k > 0) {
      EXPECT_GT(g.sensor_stamp_ms, bench.scans[k - 1].sensor_stamp_ms) << "scan " << k;
    }
  }
  const auto& c = bench.counters();
  EXPECT_EQ(c.scans_good, bench.scans.size() + c.scans_missed);
  EXPECT_EQ(c.scans_missed, 0u);  // the test's consumer always releases at once
  EXPECT_EQ(c.recoveries, c.stalls);
  // A flipped byte may hit a data line without changing its values' meaning (its checksum
  // character) or a line the repair cannot place (the stamp): repaired scans are counted,
  // at least those seen with a value replaced.
  EXPECT_GE(c.scans_repaired, repaired);
}

INSTANTIATE_TEST_SUITE_P(Seeds, ScipClientSoak, ::testing::Values(1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 10u));

}  // namespace
}  // namespace icam::test
