// Injected field failures, seen through the client's reply parser as the board would see
// them: each gives its typed fault, and the stream carries on cleanly afterwards.
#include <gtest/gtest.h>

#include "protocol/scip/command_builder.h"
#include "protocol/scip/reply_parser.h"
#include "tests/rig/devices/hokuyo/bench.h"

using namespace hokuyo_test;
namespace scip = icam::scip;

namespace {

struct Client {
  std::vector<uint32_t> ranges = std::vector<uint32_t>(1081);
  scip::ReplyParser parser{ranges.data(), nullptr, ranges.size()};
  std::vector<scip::ReplyResult> results;
  void feed(const std::string& s) {
    const auto* p = reinterpret_cast<const uint8_t*>(s.data());
    size_t n = s.size();
    while (n > 0) {
      const size_t k = parser.feed(p, n);
      p += k;
      n -= k;
      if (parser.has_result()) results.push_back(parser.result());
    }
  }
  size_t ok_blocks() const {
    size_t n = 0;
    for (const auto& r : results) n += r.ok && r.reply.kind == scip::ReplyKind::kStreamScan;
    return n;
  }
  size_t faults(scip::ReplyError e) const {
    size_t n = 0;
    for (const auto& r : results) n += !r.ok && r.fault.error == e;
    return n;
  }
};

const scip::Command kMd = scip::make_stream(scip::CommandKind::kMD, 0, 1080, 1, 0, 0);

}  // namespace

TEST(HokuyoFaults, DataChecksumErrorsAreCaughtPerLine) {
  Bench b(quiet_options());
  Client c;
  ASSERT_TRUE(c.parser.expect(kMd));
  b.send("MD0000108001000\n");
  b.dev.faults().data_checksum_error_probability = 0.02;  // about one line in 50
  b.run_until(1.0);
  c.feed(b.take());
  const size_t bad = c.faults(scip::ReplyError::kChecksum);
  EXPECT_GT(bad, 10u);           // 39 scans x 51 data lines x 2 %
  EXPECT_GT(c.ok_blocks(), 5u);  // the others still parse
  // Scans starting at 25, 50, ... 975 ms complete before 1 s: 39 blocks, each good or not.
  EXPECT_EQ(c.ok_blocks() + bad, 39u);
}

TEST(HokuyoFaults, RepeatedStampsReachTheClient) {
  Bench b(quiet_options());
  Client c;
  ASSERT_TRUE(c.parser.expect(kMd));
  b.send("MD0000108001000\n");
  b.run_until(0.05);
  b.dev.faults().repeat_stamp_scans = 2;
  b.run_until(0.2);
  c.feed(b.take());
  std::vector<uint32_t> stamps;
  for (const auto& r : c.results)
    if (r.ok && r.reply.kind == scip::ReplyKind::kStreamScan) stamps.push_back(r.reply.scan.stamp_ms);
  ASSERT_GE(stamps.size(), 6u);
  size_t repeats = 0;
  for (size_t i = 1; i < stamps.size(); ++i) repeats += stamps[i] == stamps[i - 1];
  EXPECT_EQ(repeats, 2u);
  EXPECT_EQ(b.dev.faults().repeated_stamps_sent, 2u);  // what the fault plan reports as injected
  EXPECT_EQ(b.dev.faults().stamp_jumps_sent, 0u);
}

TEST(HokuyoFaults, StampJumpShiftsLaterScansAndIsCountedOnce) {
  Bench b(quiet_options());
  Client c;
  ASSERT_TRUE(c.parser.expect(kMd));
  b.send("MD0000108001000\n");
  b.run_until(0.1);
  b.dev.faults().stamp_offset_ms += 5000;
  b.run_until(0.3);
  c.feed(b.take());
  std::vector<int64_t> steps;
  uint32_t prev = 0;
  bool first = true;
  for (const auto& r : c.results) {
    if (!r.ok || r.reply.kind != scip::ReplyKind::kStreamScan) continue;
    if (!first) steps.push_back(static_cast<int64_t>(r.reply.scan.stamp_ms) - prev);
    prev = r.reply.scan.stamp_ms;
    first = false;
  }
  ASSERT_GE(steps.size(), 6u);
  size_t jumps = 0;
  for (int64_t d : steps) {
    if (d > 4000) {
      ++jumps;
      EXPECT_NEAR(static_cast<double>(d), 5025.0, 2.0);
    } else {
      EXPECT_NEAR(static_cast<double>(d), 25.0, 2.0);  // one 40 Hz scan period
    }
  }
  EXPECT_EQ(jumps, 1u);
  EXPECT_EQ(b.dev.faults().stamp_jumps_sent, 1u);
}

TEST(HokuyoFaults, SilenceMidStreamThenRecovery) {
  Bench b(quiet_options());
  Client c;
  ASSERT_TRUE(c.parser.expect(kMd));
  b.send("MD0000108001000\n");
  b.dev.faults().silent_from_s = 0.1;
  b.dev.faults().silent_until_s = 0.5;
  b.run_until(0.3);
  const std::string before = b.take();
  c.feed(before);
  const size_t blocks_before = c.ok_blocks();
  EXPECT_GE(blocks_before, 3u);
  EXPECT_LE(blocks_before, 4u);
  b.run_until(0.45);
  EXPECT_EQ(b.take(), "");  // silent
  b.run_until(0.6);
  c.feed(b.take());
  EXPECT_GE(c.ok_blocks(), blocks_before + 3);  // streaming again, whole blocks
}

TEST(HokuyoFaults, PartialReplyEndsAsTruncatedOnTimeout) {
  Bench b(quiet_options());
  Client c;
  b.dev.faults().cut_next_reply_after_bytes = 7;
  ASSERT_TRUE(c.parser.expect(scip::make_simple(scip::CommandKind::kPP)));
  c.feed(b.ask("PP\n"));
  EXPECT_TRUE(c.results.empty());
  EXPECT_TRUE(c.parser.timeout());
  EXPECT_EQ(c.parser.result().fault.error, scip::ReplyError::kTruncated);
  ASSERT_TRUE(c.parser.expect(scip::make_simple(scip::CommandKind::kPP)));
  c.feed(b.ask("PP\n"));
  ASSERT_EQ(c.results.size(), 1u);
  EXPECT_TRUE(c.results[0].ok);
}

TEST(HokuyoFaults, CrLfLineEndsBreakRealClients) {
  Bench b(quiet_options());
  b.dev.faults().crlf_line_ends = true;
  const std::string out = b.ask("QT\n");
  EXPECT_EQ(out, "QT\r\n00P\r\n\r\n");
  Client c;
  ASSERT_TRUE(c.parser.expect(scip::make_simple(scip::CommandKind::kQT)));
  c.feed(out);
  ASSERT_FALSE(c.results.empty());
  EXPECT_FALSE(c.results[0].ok);
  EXPECT_EQ(c.results[0].fault.error, scip::ReplyError::kTruncated);
}

TEST(HokuyoFaults, ConnectingClientSeesStreamThenDrainsWithQt) {
  // The board restarts while the sensor streams: QT, drain, then a clean PP.
  Bench b(quiet_options());
  b.send("MD0000108001000\n");
  b.run_until(0.2);
  b.take();
  Client c;
  ASSERT_TRUE(c.parser.expect(scip::make_simple(scip::CommandKind::kQT)));
  b.send("QT\n");
  b.run_until(0.3);
  c.feed(b.take());
  ASSERT_FALSE(c.results.empty());
  EXPECT_TRUE(c.results.back().ok);
  EXPECT_EQ(c.results.back().reply.command, scip::CommandKind::kQT);
  ASSERT_TRUE(c.parser.expect(scip::make_simple(scip::CommandKind::kPP)));
  c.feed(b.ask("PP\n"));
  EXPECT_TRUE(c.results.back().ok);
  EXPECT_EQ(c.results.back().reply.records.size(), 8u);
}
