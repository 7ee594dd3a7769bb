#include "protocol/scip/reply_parser.h"

#include <string.h>

#include "protocol/scip/command_builder.h"
#include "protocol/scip/encoding.h"
#include "protocol/scip/reply_formatter.h"  // kDataLineChars: the sensor's line length

namespace icam::scip {

ReplyParser::ReplyParser(uint32_t* ranges_mm, uint32_t* intensities, size_t capacity)
    : ranges_(ranges_mm), intensities_(intensities), capacity_(capacity) {}

bool ReplyParser::expect(const Command& cmd) {
  uint8_t line[kMaxCommandLine];
  const size_t n = format_command_line(cmd, line, sizeof line);
  clear_expectation();
  // A reply still in progress belongs to a command the client has given up on: skip the
  // rest of it (up to its blank line) rather than read it as the new command's reply.
  if (phase_ == Phase::kStatus || phase_ == Phase::kBody || phase_ == Phase::kEnd) {
    phase_ = Phase::kDiscard;
    ++counters_.abandoned;
  }
  if (n == 0) return false;
  for (size_t i = 0; i < n; ++i) (void)expected_echo_.push_back(line[i]);
  expected_ = cmd;
  has_expectation_ = true;
  return true;
}

void ReplyParser::clear_expectation() {
  expected_echo_.clear();
  has_expectation_ = false;
  streaming_ = false;
}

size_t ReplyParser::feed(const uint8_t* data, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (push(data[i])) return i + 1;
  }
  return n;
}

bool ReplyParser::push(uint8_t b) {
  has_result_ = false;
  if (b == '\n' || b == '\r') {
    on_line();
    line_.clear();
    overflow_ = false;
    return has_result_;
  }
  if (!line_.push_back(b)) overflow_ = true;
  return false;
}

bool ReplyParser::timeout() {
  has_result_ = false;
  const bool partial = !line_.empty() || overflow_;
  line_.clear();
  overflow_ = false;
  if (phase_ == Phase::kStatus || phase_ == Phase::kBody || phase_ == Phase::kEnd ||
      (phase_ == Phase::kIdle && partial)) {
    fault(ReplyError::kTruncated, true);
    return true;
  }
  phase_ = Phase::kIdle;  // silence is a boundary too
  return false;
}

void ReplyParser::begin_reply() {
  result_.reply = Reply{};
  result_.reply.command = expected_.kind;
  body_ = Body::kNone;
  have_stamp_ = false;
  acc_ = 0;
  acc_chars_ = 0;
  next_is_intensity_ = false;
  value_damaged_ = false;
  data_chars_ = 0;
  line_index_ = 0;
}

void ReplyParser::succeed() {
  result_.ok = true;
  result_.fault = ReplyFault{};
  has_result_ = true;
  ++counters_.replies;
  phase_ = Phase::kIdle;
}

// boundary_reached: the fault was found on the blank line that ends the reply (or on
// silence), so the next byte already starts the next reply.
void ReplyParser::fault(ReplyError e, bool boundary_reached) {
  result_.ok = false;
  result_.fault.error = e;
  result_.fault.line = line_index_;
  has_result_ = true;
  ++counters_.errors[static_cast<size_t>(e)];
  phase_ = boundary_reached ? Phase::kIdle : Phase::kDiscard;
}

void ReplyParser::on_line() {
  const bool blank = line_.empty() && !overflow_;
  if (phase_ == Phase::kDiscard) {
    // Skipping to the boundary; but the awaited echo itself is a boundary too, so a noise
    // line or a lost blank line does not cost the reply that follows it.
    if (blank) {
      phase_ = Phase::kIdle;
      return;
    }
    if (overflow_ || !line_is_expected_echo()) return;
    phase_ = Phase::kIdle;
  }
  if (phase_ == Phase::kIdle) {
    if (blank) {
      ++counters_.blank_lines_skipped;
      return;
    }
    begin_reply();
  } else {
    ++line_index_;
  }
  if (overflow_) {
    fault(ReplyError::kLineTooLong, false);
    return;
  }
  switch (phase_) {
    case Phase::kIdle: on_echo(); break;
    case Phase::kStatus: on_status(); break;
    case Phase::kBody: on_body(); break;
    case Phase::kEnd:
      if (blank) succeed();
      else fault(ReplyError::kDataLength, false);
      break;
    case Phase::kDiscard: break;
  }
}

bool ReplyParser::line_is_expected_echo() const {
  if (!has_expectation_) return false;
  uint8_t remaining = 0;
  if (is_stream(expected_.kind)) return echo_matches_stream(&remaining);
  return line_.size() == expected_echo_.size() &&
         memcmp(line_.data(), expected_echo_.data(), line_.size()) == 0;
}

bool ReplyParser::looks_like_stream_echo() const {
  return line_.size() >= kRemainingOffset + 2 && line_[0] == 'M' &&
         (line_[1] == 'D' || line_[1] == 'S' || line_[1] == 'E');
}

// A stream's echo is the command with its last two parameter digits replaced by the
// remaining-scan count; everything else must match.
bool ReplyParser::echo_matches_stream(uint8_t* remaining) const {
  if (line_.size() != expected_echo_.size()) return false;
  for (size_t i = 0; i < line_.size(); ++i) {
    if (i == kRemainingOffset || i == kRemainingOffset + 1) continue;
    if (line_[i] != expected_echo_[i]) return false;
  }
  const uint8_t a = line_[kRemainingOffset], b = line_[kRemainingOffset + 1];
  if (a < '0' || a > '9' || b < '0' || b > '9') return false;
  *remaining = static_cast<uint8_t>((a - '0') * 10 + (b - '0'));
  return true;
}

void ReplyParser::on_echo() {
  if (!has_expectation_) {
    fault(ReplyError::kUnsolicited, false);
    return;
  }
  const bool match = line_is_expected_echo();
  if (match && is_stream(expected_.kind)) (void)echo_matches_stream(&result_.reply.scan.remaining);
  if (!match) {
    // The expectation stays: the awaited reply may still follow the stray one.
    fault(!is_stream(expected_.kind) && looks_like_stream_echo() ? ReplyError::kStreamInsteadOfReply
                                                                 : ReplyError::kEchoMismatch,
          false);
    return;
  }
  result_.reply.scan.params = expected_.scan;
  phase_ = Phase::kStatus;
  // From here on the reply is ours: a fault consumes a one-shot expectation.
  if (!is_stream(expected_.kind)) has_expectation_ = false;
}

void ReplyParser::on_status() {
  const size_t n = line_.size();
  if (n == 0) {
    fault(ReplyError::kTruncated, true);
    return;
  }
  if (n == 1) {
    result_.reply.kind = ReplyKind::kScip11;
    result_.reply.scip11_status = static_cast<char>(line_[0]);
    phase_ = Phase::kEnd;
    return;
  }
  if (n != 3) {
    fault(ReplyError::kMalformedStatus, false);
    return;
  }
  if (checksum(line_.data(), 2) != line_[2]) {
    fault(ReplyError::kChecksum, false);
    return;
  }
  result_.reply.status = Status{static_cast<char>(line_[0]), static_cast<char>(line_[1])};
  const CommandKind k = expected_.kind;
  if (result_.reply.status == status::kStreamData) {
    if (!is_stream(k)) {
      fault(ReplyError::kUnexpectedStatus, false);
      return;
    }
    result_.reply.kind = ReplyKind::kStreamScan;
    body_ = Body::kScan;
  } else if (result_.reply.status == status::kOk) {
    if (k == CommandKind::kVV || k == CommandKind::kPP || k == CommandKind::kII) {
      result_.reply.kind = ReplyKind::kInfo;
      body_ = Body::kRecords;
    } else if (is_scan_get(k)) {
      result_.reply.kind = ReplyKind::kScan;
      body_ = Body::kScan;
    } else if (is_stream(k)) {
      result_.reply.kind = ReplyKind::kStreamAck;
      streaming_ = true;
    } else if (k == CommandKind::kTM && expected_.code == 1) {
      result_.reply.kind = ReplyKind::kTime;
      body_ = Body::kTime;
    } else {
      result_.reply.kind = ReplyKind::kStatus;
    }
  } else {
    result_.reply.kind = ReplyKind::kStatus;
    // A refused MD does not stream.
    if (is_stream(k) && !streaming_) has_expectation_ = false;
  }
  if (body_ == Body::kScan) {
    expected_values_ = values_in_scan(expected_.scan);
    result_.reply.scan.ranges_mm = ranges_;
    result_.reply.scan.intensities = has_intensity(k) ? intensities_ : nullptr;
    if (has_intensity(k) && intensities_ == nullptr) {
      fault(ReplyError::kScanTooLarge, false);
      return;
    }
    if (result_.reply.kind == ReplyKind::kStreamScan && expected_.scan.scans != 0 &&
        result_.reply.scan.remaining == 0) {
      // The last block of a finite request: nothing more to expect after it.
      has_expectation_ = false;
      streaming_ = false;
    }
  }
  phase_ = body_ == Body::kNone ? Phase::kEnd : Phase::kBody;
}

void ReplyParser::on_body() {
  const size_t n = line_.size();
  if (body_ == Body::kRecords) {
    if (n == 0) {
      succeed();
      return;
    }
    // KEY:value;c, c over KEY:value.
    if (n < 4 || line_[n - 2] != ';') {
      fault(ReplyError::kBadKeyLine, false);
      return;
    }
    if (checksum(line_.data(), n - 2) != line_[n - 1]) {
      fault(ReplyError::kChecksum, false);
      return;
    }
    size_t colon = 0;
    while (colon < n - 2 && line_[colon] != ':') ++colon;
    if (colon == 0 || colon >= n - 2 || colon > kMaxKeyChars || n - 3 - colon > kMaxValueChars) {
      fault(ReplyError::kBadKeyLine, false);
      return;
    }
    KeyRecord r;
    memcpy(r.key, line_.data(), colon);
    memcpy(r.value, line_.data() + colon + 1, n - 3 - colon);
    if (!result_.reply.records.push_back(r)) fault(ReplyError::kTooManyRecords, false);
    return;
  }
  if (body_ == Body::kTime || (body_ == Body::kScan && !have_stamp_)) {
    if (n == 0) {
      fault(ReplyError::kTruncated, true);
      return;
    }
    if (n != 5) {
      fault(ReplyError::kBadEncoding, false);
      return;
    }
    if (checksum(line_.data(), 4) != line_[4]) {
      fault(ReplyError::kChecksum, false);
      return;
    }
    uint32_t v = 0;
    if (!decode(line_.data(), 4, &v)) {
      fault(ReplyError::kBadEncoding, false);
      return;
    }
    if (body_ == Body::kTime) {
      result_.reply.time_ms = v;
      phase_ = Phase::kEnd;
    } else {
      result_.reply.scan.stamp_ms = v;
      have_stamp_ = true;
    }
    return;
  }
  on_scan_data();
}

void ReplyParser::on_scan_data() {
  const size_t n = line_.size();
  if (n == 0) {
    if (acc_chars_ != 0 || next_is_intensity_) fault(ReplyError::kBadEncoding, true);
    else if (result_.reply.scan.count < expected_values_) fault(ReplyError::kTruncated, true);
    else succeed();
    return;
  }
  bool damaged = n < 2 || checksum(line_.data(), n - 1) != line_[n - 1];
  for (size_t i = 0; !damaged && i + 1 < n; ++i) damaged = !is_encoded_char(line_[i]);
  // With repair on, a line that passes its checks but has a length other than the one the
  // sensor sends there is not repaired but fails the scan: it is a short or long scan (or a
  // byte lost or added whose checksum matched by chance, 1 in 64), and decoding it would
  // shift every later value.
  if (!damaged && repair_lines_ && n - 1 != expected_line_chars()) {
    fault(ReplyError::kBadEncoding, false);
    return;
  }
  if (damaged) {
    if (repair_lines_ && repair_data_line()) return;
    if (repair_lines_ && expected_line_chars() == 0) {
      fault(ReplyError::kDataLength, false);  // a line beyond the scan's last one
      return;
    }
    fault(n >= 2 && checksum(line_.data(), n - 1) != line_[n - 1] ? ReplyError::kChecksum
                                                                  : ReplyError::kBadEncoding,
          false);
    return;
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    acc_ = (acc_ << 6) | static_cast<uint32_t>(line_[i] - kCharOffset);
    ++acc_chars_;
    ++data_chars_;
    if (!store_value(acc_)) return;
  }
}

// Once a value's characters are all in: store it (kRepairedValue if any came from a bad
// line). False after a fault.
bool ReplyParser::store_value(uint32_t v) {
  const uint8_t width = next_is_intensity_ ? 3 : range_chars(expected_.kind);
  if (acc_chars_ < width) return true;
  if (value_damaged_) v = kRepairedValue;
  if (next_is_intensity_) {
    intensities_[result_.reply.scan.count - 1] = v;
    next_is_intensity_ = false;
  } else {
    if (result_.reply.scan.count >= expected_values_) {
      fault(ReplyError::kDataLength, false);
      return false;
    }
    if (result_.reply.scan.count >= capacity_) {
      fault(ReplyError::kScanTooLarge, false);
      return false;
    }
    ranges_[result_.reply.scan.count++] = v;
    next_is_intensity_ = has_intensity(expected_.kind);
  }
  acc_ = 0;
  acc_chars_ = 0;
  value_damaged_ = false;
  return true;
}

// A damaged data line stands for the characters the sensor sent in it: kDataLineChars, or
// what is left of the scan when fewer. False when nothing can be left (the scan is already
// complete: the line is surplus, not damaged).
size_t ReplyParser::expected_line_chars() const {
  const size_t per_value = range_chars(expected_.kind) + (has_intensity(expected_.kind) ? 3u : 0u);
  const size_t total = static_cast<size_t>(expected_values_) * per_value;
  if (data_chars_ >= total) return 0;
  const size_t left = total - data_chars_;
  return left < kDataLineChars ? left : kDataLineChars;
}

bool ReplyParser::repair_data_line() {
  const size_t chars = expected_line_chars();
  if (chars == 0) return false;
  for (size_t i = 0; i < chars; ++i) {
    value_damaged_ = true;
    ++acc_chars_;
    ++data_chars_;
    if (!store_value(kRepairedValue)) return true;  // store_value reported the fault
  }
  ++result_.reply.scan.repaired_lines;
  ++counters_.lines_repaired;
  return true;
}

}  // namespace icam::scip
