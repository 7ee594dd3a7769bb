// ScanHealth: frozen ranges and stamps that do not advance make the laser's pose untrusted
// until good scans return; each fault counted once.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "target/apps/scan_health.h"

using icam::apps::ScanHealth;
using icam::apps::ScanHealthParams;

namespace {

constexpr uint16_t kValues = 271;

// A scan of a room with a little sensor noise: scan k differs from scan k-1.
std::vector<uint16_t> scan(uint32_t k) {
  std::vector<uint16_t> r(kValues);
  for (uint16_t i = 0; i < kValues; ++i) r[i] = static_cast<uint16_t>(1500 + i + ((k * 7 + i * 13) % 11));
  return r;
}

bool feed(ScanHealth& h, const std::vector<uint16_t>& r, uint32_t drops = 0) {
  return h.on_scan(r.data(), static_cast<uint16_t>(r.size()), drops);
}

}  // namespace

TEST(ScanHealth, ChangingScansAreHealthyAndUsed) {
  ScanHealth h;
  for (uint32_t k = 0; k < 20; ++k) {
    EXPECT_TRUE(feed(h, scan(k)));
    EXPECT_TRUE(h.healthy());
  }
  EXPECT_EQ(h.counters().frozen_scans, 0u);
  EXPECT_EQ(h.counters().frozen_faults + h.counters().stamp_faults, 0u);
}

TEST(ScanHealth, FrozenRangesAreAFaultAfterNCopiesAndEndAfterGoodScans) {
  ScanHealthParams p;
  p.frozen_scans = 2;
  p.recover_scans = 3;
  ScanHealth h(p);
  for (uint32_t k = 0; k < 5; ++k) feed(h, scan(k));
  const std::vector<uint16_t> stuck = scan(4);
  EXPECT_FALSE(feed(h, stuck));  // copy 1: not used, not yet a fault
  EXPECT_TRUE(h.healthy());
  EXPECT_FALSE(feed(h, stuck));  // copy 2: a fault
  EXPECT_FALSE(h.healthy());
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(feed(h, stuck));
  EXPECT_FALSE(h.healthy());
  EXPECT_EQ(h.counters().frozen_scans, 12u);
  EXPECT_EQ(h.counters().frozen_faults, 1u);  // one fault, however long
  EXPECT_TRUE(feed(h, scan(10)));
  EXPECT_TRUE(feed(h, scan(11)));
  EXPECT_FALSE(h.healthy());  // 2 good scans of 3
  EXPECT_TRUE(feed(h, scan(12)));
  EXPECT_TRUE(h.healthy());
  EXPECT_EQ(h.counters().recoveries, 1u);
}

TEST(ScanHealth, ACopyDuringRecoveryStartsTheCountAgain) {
  ScanHealth h;  // defaults: 2 copies, 3 good scans
  feed(h, scan(0));
  feed(h, scan(0));
  feed(h, scan(0));
  ASSERT_FALSE(h.healthy());
  feed(h, scan(1));
  feed(h, scan(2));
  feed(h, scan(2));  // a copy again
  feed(h, scan(3));
  feed(h, scan(4));
  EXPECT_FALSE(h.healthy());
  feed(h, scan(5));
  EXPECT_TRUE(h.healthy());
}

TEST(ScanHealth, OneCopyIsSkippedButNotAFault) {
  ScanHealth h;
  feed(h, scan(0));
  EXPECT_FALSE(feed(h, scan(0)));
  EXPECT_TRUE(feed(h, scan(1)));
  EXPECT_TRUE(h.healthy());
  EXPECT_EQ(h.counters().frozen_scans, 1u);
  EXPECT_EQ(h.counters().frozen_faults, 0u);
}

TEST(ScanHealth, ScansDroppedForRepeatedStampsAreAFaultUntilStampsAdvance) {
  ScanHealth h;
  uint32_t drops = 0;
  for (uint32_t k = 0; k < 3; ++k) feed(h, scan(k), drops);
  drops += 4;  // the client dropped 4 scans whose stamp did not advance
  EXPECT_TRUE(feed(h, scan(3), drops));  // a real scan: used (for the map's sake, not the pose)
  EXPECT_FALSE(h.healthy());
  drops += 3;  // and still more: the fault goes on, still one fault
  feed(h, scan(4), drops);
  feed(h, scan(5), drops);
  feed(h, scan(6), drops);
  EXPECT_FALSE(h.healthy());  // 2 good of 3
  feed(h, scan(7), drops);
  EXPECT_TRUE(h.healthy());
  EXPECT_EQ(h.counters().stamp_faults, 1u);
  EXPECT_EQ(h.counters().recoveries, 1u);
}

TEST(ScanHealth, HashSeesEveryValueAndItsBothBytes) {
  std::vector<uint16_t> a = scan(0);
  const uint32_t h0 = ScanHealth::hash(a.data(), kValues);
  a[kValues - 1] ^= 0x0100;  // high byte of the last value
  EXPECT_NE(ScanHealth::hash(a.data(), kValues), h0);
  a = scan(0);
  a[0] ^= 0x0001;
  EXPECT_NE(ScanHealth::hash(a.data(), kValues), h0);
}
