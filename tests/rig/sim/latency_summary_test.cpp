// The per-port latency figures of a wall-clock run: nearest-rank percentiles of samples that
// happened, intervals, and the age of the newest cause at each event.
#include "rig/sim/latency_summary.h"

#include <gtest/gtest.h>

namespace rig::sim {
namespace {

TEST(LatencySummary, NearestRankPercentilesInMilliseconds) {
  std::vector<double> s;
  for (int i = 100; i >= 1; --i) s.push_back(i * 1e-3);  // 1..100 ms, unsorted
  const auto j = summarize_durations_ms(s);
  EXPECT_EQ(j["samples"], 100);
  EXPECT_DOUBLE_EQ(j["p50_ms"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(j["p90_ms"].get<double>(), 90.0);
  EXPECT_DOUBLE_EQ(j["p99_ms"].get<double>(), 99.0);
  EXPECT_DOUBLE_EQ(j["max_ms"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(j["mean_ms"].get<double>(), 50.5);
}

TEST(LatencySummary, OneSampleAndNone) {
  const auto one = summarize_durations_ms({0.004});
  EXPECT_DOUBLE_EQ(one["p50_ms"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(one["p99_ms"].get<double>(), 4.0);
  const auto none = summarize_durations_ms({});
  EXPECT_EQ(none["samples"], 0);
  EXPECT_FALSE(none.contains("p50_ms"));
}

TEST(LatencySummary, Intervals) {
  EXPECT_EQ(intervals({1.0, 1.5, 3.0}), (std::vector<double>{0.5, 1.5}));
  EXPECT_TRUE(intervals({2.0}).empty());
}

TEST(LatencySummary, AgeOfTheNewestCause) {
  // Scans end at 0.10, 0.125, 0.15; poses at 0.05 (before any scan: skipped), 0.12, 0.125, 0.2.
  const auto ages = ages_since_latest({0.10, 0.125, 0.15}, {0.05, 0.12, 0.125, 0.2});
  ASSERT_EQ(ages.size(), 3u);
  EXPECT_NEAR(ages[0], 0.02, 1e-12);
  EXPECT_NEAR(ages[1], 0.0, 1e-12);
  EXPECT_NEAR(ages[2], 0.05, 1e-12);
}

}  // namespace
}  // namespace rig::sim
