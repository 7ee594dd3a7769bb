// Line repair (ReplyParser::set_line_repair): a damaged scan data line costs only the values
// it carried. The blocks are written here from the definition (scip2.md: 3-character values,
// 64 data characters per line, each line + its checksum + LF), never by the codec.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "protocol/scip/command_builder.h"
#include "protocol/scip/reply_parser.h"
#include "tests/protocol/scip/support.h"

using namespace icam::scip;
using namespace scip_test;

namespace {

constexpr size_t kValues = 101;  // MD steps 0..100, cluster 1: 303 characters, 5 data lines
const Command kMd = make_stream(CommandKind::kMD, 0, 100, 1, 0, 0);

std::string enc3(uint32_t v) {
  std::string s(3, '0');
  for (int i = 2; i >= 0; --i) {
    s[static_cast<size_t>(i)] = static_cast<char>((v & 0x3F) + 0x30);
    v >>= 6;
  }
  return s;
}

uint32_t value_at(size_t i) { return static_cast<uint32_t>(500 + 37 * i); }

// The data lines of the block (each with checksum and LF), the values value_at(i).
std::vector<std::string> data_lines() {
  std::string chars;
  for (size_t i = 0; i < kValues; ++i) chars += enc3(value_at(i));
  std::vector<std::string> lines;
  for (size_t at = 0; at < chars.size(); at += 64) {
    const std::string t = chars.substr(at, 64);
    lines.push_back(t + definition_checksum(t) + "\n");
  }
  return lines;
}

std::string block(const std::vector<std::string>& lines) {
  std::string b = "MD0000010001000\n99b\n";  // MD, 0000-0100, cluster 01, interval 0, 00 left
  const std::string stamp = "0A0A";
  b += stamp + definition_checksum(stamp) + "\n";
  for (const std::string& l : lines) b += l;
  return b + "\n";
}

struct Harness {
  std::vector<uint32_t> ranges = std::vector<uint32_t>(1081);
  ReplyParser parser{ranges.data(), nullptr, ranges.size()};
  std::vector<ReplyResult> results;
  std::vector<std::vector<uint32_t>> scans;  // the values of each good result, copied
  explicit Harness(bool repair) {
    parser.set_line_repair(repair);
    EXPECT_TRUE(parser.expect(kMd));
  }
  void feed(const std::string& s, Feeding how = Feeding::kWhole) {
    feed_all(parser, s, how, [&](const ReplyResult& r) {
      results.push_back(r);
      scans.emplace_back(r.ok ? std::vector<uint32_t>(ranges.begin(), ranges.begin() + r.reply.scan.count)
                              : std::vector<uint32_t>{});
    });
  }
};

// Values whose characters lie (partly) in data line k read kRepairedValue; all others are
// exact.
void expect_line_repaired(const std::vector<uint32_t>& got, size_t k) {
  ASSERT_EQ(got.size(), kValues);
  for (size_t i = 0; i < kValues; ++i) {
    const size_t first = 3 * i, last = 3 * i + 2;
    const bool touched = last >= 64 * k && first < 64 * (k + 1);
    EXPECT_EQ(got[i], touched ? kRepairedValue : value_at(i)) << "value " << i;
  }
}

}  // namespace

TEST(ScipReplyRepair, CleanBlockIsExactWithRepairOnOrOff) {
  for (bool repair : {false, true}) {
    Harness h(repair);
    h.feed(block(data_lines()));
    ASSERT_EQ(h.results.size(), 1u);
    ASSERT_TRUE(h.results[0].ok);
    EXPECT_EQ(h.results[0].reply.scan.repaired_lines, 0u);
    EXPECT_EQ(h.results[0].reply.scan.stamp_ms, (0x11u << 12) | 0x11u);  // "0A0A": 0, 0x11, 0, 0x11
    expect_line_repaired(h.scans[0], 99);  // no line touched
  }
}

TEST(ScipReplyRepair, OffABadLineFailsTheBlockAsBefore) {
  std::vector<std::string> lines = data_lines();
  lines[1][10] ^= 0x01;
  Harness h(false);
  h.feed(block(lines));
  ASSERT_EQ(h.results.size(), 1u);
  ASSERT_FALSE(h.results[0].ok);
  EXPECT_EQ(h.results[0].fault.error, ReplyError::kChecksum);
  EXPECT_EQ(h.results[0].fault.line, 4u);  // 0 echo, 1 status, 2 stamp, 3.. data
  EXPECT_EQ(h.parser.counters().lines_repaired, 0u);
}

TEST(ScipReplyRepair, BitFlipDroppedOrAddedByteCostsOnlyThatLine) {
  struct Damage {
    const char* what;
    size_t line;
    void (*apply)(std::string&);
  };
  const Damage damages[] = {
      {"bit flip", 1, [](std::string& l) { l[10] ^= 0x04; }},
      {"byte lost", 2, [](std::string& l) { l.erase(20, 1); }},
      {"byte added", 0, [](std::string& l) { l.insert(5, 1, 'A'); }},
      {"checksum char hit", 3, [](std::string& l) { l[64] ^= 0x01; }},
      {"char outside the encoding", 2, [](std::string& l) { l[7] = static_cast<char>(l[7] ^ 0x40); }},
      {"last, short line", 4, [](std::string& l) { l[3] ^= 0x02; }},
  };
  for (const Damage& d : damages) {
    for (Feeding how : kAllFeedings) {
      SCOPED_TRACE(d.what);
      std::vector<std::string> lines = data_lines();
      d.apply(lines[d.line]);
      Harness h(true);
      h.feed(block(lines) + block(data_lines()), how);
      ASSERT_EQ(h.results.size(), 2u);
      ASSERT_TRUE(h.results[0].ok);
      EXPECT_EQ(h.results[0].reply.scan.repaired_lines, 1u);
      expect_line_repaired(h.scans[0], d.line);
      ASSERT_TRUE(h.results[1].ok);  // the next block is untouched
      EXPECT_EQ(h.results[1].reply.scan.repaired_lines, 0u);
      EXPECT_EQ(h.parser.counters().lines_repaired, 1u);
    }
  }
}

TEST(ScipReplyRepair, AGoodLineOfTheWrongLengthFailsTheBlockRatherThanShiftIt) {
  for (size_t k : {size_t{1}, size_t{4}}) {  // a full line, and the last (short) one
    std::vector<std::string> lines = data_lines();
    // drop one character and fix the checksum: only the length tells (a short scan, or a
    // lost byte the checksum missed)
    std::string t = lines[k].substr(0, lines[k].size() - 2);
    t.erase(2, 1);
    lines[k] = t + definition_checksum(t) + "\n";
    Harness h(true);
    h.feed(block(lines) + block(data_lines()));
    ASSERT_EQ(h.results.size(), 2u);
    EXPECT_FALSE(h.results[0].ok) << "line " << k;
    EXPECT_EQ(h.results[0].fault.error, ReplyError::kBadEncoding);
    EXPECT_TRUE(h.results[1].ok);
    EXPECT_EQ(h.parser.counters().lines_repaired, 0u);
  }
}

TEST(ScipReplyRepair, TwoBadLinesAreBothCountedInTheResult) {
  std::vector<std::string> lines = data_lines();
  lines[0][1] ^= 0x01;
  lines[3][1] ^= 0x01;
  Harness h(true);
  h.feed(block(lines));
  ASSERT_EQ(h.results.size(), 1u);
  ASSERT_TRUE(h.results[0].ok);
  EXPECT_EQ(h.results[0].reply.scan.repaired_lines, 2u);
  EXPECT_EQ(h.scans[0][0], kRepairedValue);
  EXPECT_EQ(h.scans[0][64], kRepairedValue);  // line 3 starts at character 192 = value 64
  EXPECT_EQ(h.scans[0][30], value_at(30));
}

TEST(ScipReplyRepair, WhatCannotBePlacedStillFailsTheBlock) {
  {  // a bad stamp line: the scan's time is unknown
    std::string b = block(data_lines());
    b[b.find("0A0A") + 1] ^= 0x01;
    Harness h(true);
    h.feed(b + block(data_lines()));
    ASSERT_EQ(h.results.size(), 2u);
    EXPECT_FALSE(h.results[0].ok);
    EXPECT_EQ(h.results[0].fault.error, ReplyError::kChecksum);
    EXPECT_TRUE(h.results[1].ok);
  }
  {  // a lost LF merges two lines into one too long for any line
    std::vector<std::string> lines = data_lines();
    lines[1].pop_back();
    Harness h(true);
    h.feed(block(lines) + block(data_lines()));
    ASSERT_EQ(h.results.size(), 2u);
    EXPECT_FALSE(h.results[0].ok);
    EXPECT_EQ(h.results[0].fault.error, ReplyError::kLineTooLong);
    EXPECT_TRUE(h.results[1].ok);
  }
  {  // an added LF splits a line: one line too many for the scan, however it is repaired
    std::vector<std::string> lines = data_lines();
    lines[2].insert(30, 1, '\n');
    Harness h(true);
    h.feed(block(lines) + block(data_lines()));
    ASSERT_EQ(h.results.size(), 2u);
    EXPECT_FALSE(h.results[0].ok);
    EXPECT_TRUE(h.results[1].ok);
  }
}
