// The client's side: bytes from the sensor in, typed replies or typed faults out. Fed one
// byte or any chunk at a time; never reads a port and keeps no clock (the caller reports
// silence with timeout()).
//
// The parser is told which command it sent (expect()); it checks the echo against it, so a
// reply to something else, or an MD scan block still streaming from an earlier session, is
// reported as such. After any fault it discards bytes up to the next reply boundary (a blank
// line, or the echo it is waiting for, whichever comes first) and carries on: one fault per
// damaged reply, each counted by kind. So a noise line directly followed by the awaited
// reply costs nothing but the one fault.
//
// Line ends: LF, and CR as well, because that is what real clients do (scip2.md): a sensor
// sending CR LF therefore shows up as truncated replies, which is what it would cause.
// Lines longer than kMaxReplyLine (71) characters are a fault.
//
// Expectations: a reply to a non-streaming command consumes the expectation once its echo
// matched (whether the rest was good or not). An MD/MS/ME expectation stays after its 00
// acknowledgement and its scan blocks until the block with remaining count 00 of a finite
// request, or until expect() is called again (e.g. for QT).
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/common/fixed_vector.h"
#include "protocol/scip/command.h"
#include "protocol/scip/reply.h"

namespace icam::scip {

class ReplyParser {
 public:
  // Scan values land in the caller's buffers (capacity values each); intensities may be
  // null when GE/ME are never used.
  ReplyParser(uint32_t* ranges_mm, uint32_t* intensities, size_t capacity);

  // The command just sent. Returns false (and expects nothing) if it cannot be formatted.
  // A reply still being parsed is abandoned (skipped to its end, counted in `abandoned`).
  bool expect(const Command& cmd);
  void clear_expectation();
  bool expecting() const { return has_expectation_; }
  // Line repair (off by default): a scan data line that fails its checksum or has a
  // character outside the encoding no longer fails the scan. Its place in the
  // value stream is known (every line but the last carries 64 characters, scip2.md "Framing"), so
  // the values it touched read kRepairedValue and the rest of the scan is kept; the result
  // says how many lines were repaired (ScanResult::repaired_lines). On a noisy line
  // (1e-3 byte errors, a 0.8 kB block) most blocks have one bad line: without repair more
  // than half the scans are lost, with it a few degrees of one.
  void set_line_repair(bool on) { repair_lines_ = on; }
  bool streaming() const { return streaming_; }

  // Consumes bytes until a result is complete or the input ends; returns bytes consumed.
  size_t feed(const uint8_t* data, size_t n);
  bool push(uint8_t b);
  // The line went quiet: a reply in progress ends as kTruncated. True if that made a result.
  bool timeout();

  // Valid from the feed/push/timeout that completed it until the next byte is fed.
  bool has_result() const { return has_result_; }
  const ReplyResult& result() const { return result_; }
  const ReplyCounters& counters() const { return counters_; }

 private:
  enum class Phase : uint8_t { kIdle, kStatus, kBody, kEnd, kDiscard };
  enum class Body : uint8_t { kNone, kRecords, kScan, kTime };

  void on_line();
  void on_echo();
  void on_status();
  void on_body();
  void on_scan_data();
  void begin_reply();
  void succeed();
  void fault(ReplyError e, bool boundary_reached);
  bool echo_matches_stream(uint8_t* remaining) const;
  bool looks_like_stream_echo() const;
  bool line_is_expected_echo() const;
  void add_value(uint32_t v);
  bool repair_data_line();
  size_t expected_line_chars() const;
  bool store_value(uint32_t v);

  uint32_t* ranges_;
  uint32_t* intensities_;
  size_t capacity_;

  FixedVector<uint8_t, kMaxCommandLine> expected_echo_;
  Command expected_;
  bool has_expectation_ = false;
  bool streaming_ = false;

  FixedVector<uint8_t, kMaxReplyLine> line_;
  bool overflow_ = false;
  Phase phase_ = Phase::kIdle;
  Body body_ = Body::kNone;
  uint16_t line_index_ = 0;
  bool have_stamp_ = false;
  uint16_t expected_values_ = 0;
  uint32_t acc_ = 0;
  uint8_t acc_chars_ = 0;
  bool next_is_intensity_ = false;
  bool repair_lines_ = false;
  bool value_damaged_ = false;  // the value being accumulated lost characters to a bad line
  size_t data_chars_ = 0;       // data characters of this scan so far (repaired ones included)

  bool has_result_ = false;
  // The reply is built in place in result_ (one Reply of RAM, not two): a result is valid
  // only until the next byte is fed, as has_result() says.
  ReplyResult result_;
  ReplyCounters counters_;
};

}  // namespace icam::scip
