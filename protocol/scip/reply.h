// What the client's reply parser produces: a typed reply or a typed fault saying what went
// wrong and on which line of the reply (0 = echo, 1 = status, 2 = first data line, ...).
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/common/fixed_vector.h"
#include "protocol/scip/command.h"

namespace icam::scip {

// The longest line a reply may hold (observed client buffer, scip2.md "Framing").
constexpr size_t kMaxReplyLine = 71;
constexpr size_t kMaxKeyChars = 8;
constexpr size_t kMaxValueChars = 64;
// PP has 8 records, II 7, VV 5; room for a model that adds a few.
constexpr size_t kMaxRecords = 12;

enum class ReplyKind : uint8_t {
  kStatus,      // echo + status (every command without data, and every refusal)
  kInfo,        // VV/PP/II key records
  kScan,        // GD/GS/GE
  kStreamAck,   // MD/MS/ME first reply (00)
  kStreamScan,  // MD/MS/ME scan block (99)
  kTime,        // TM1
  kScip11,      // one-character status: SCIP 1.1 sensor ('E') or the SCIP2.0 answer ('0')
};

enum class ReplyError : uint8_t {
  kChecksum,             // a line's checksum character is wrong (line says which)
  kEchoMismatch,         // the echo is not the command we sent
  kStreamInsteadOfReply, // an MD/MS/ME scan block arrived where another reply was expected
  kUnsolicited,          // a reply arrived while none was expected
  kMalformedStatus,      // status line of the wrong length
  kUnexpectedStatus,     // e.g. 99 for a command that does not stream
  kLineTooLong,          // a line over kMaxReplyLine characters
  kTruncated,            // the reply ended (blank line or time-out) before all its parts
  kBadKeyLine,           // a VV/PP/II line is not KEY:value;c
  kTooManyRecords,       // more records than kMaxRecords
  kBadEncoding,          // a data character outside '0'..'o' or a value split at the end
  kDataLength,           // more values than the echo's start/end/cluster imply
  kScanTooLarge,         // more values than the caller's buffers hold
  kCount,
};

struct KeyRecord {
  char key[kMaxKeyChars + 1] = {};      // NUL-terminated
  char value[kMaxValueChars + 1] = {};  // NUL-terminated
};

// What a value from a repaired line reads: 0, below every sensor's DMIN, so consumers
// treat it like the sensor's own error codes (no measurement).
constexpr uint32_t kRepairedValue = 0;

struct ScanResult {
  uint32_t stamp_ms = 0;
  ScanParams params;          // of the command the reply answers (start, end, cluster, ...)
  uint8_t remaining = 0;      // MD blocks: the count in the echo
  size_t count = 0;           // values received
  // Data lines that failed their checksum, length or encoding and were repaired (only with
  // ReplyParser::set_line_repair): the values they carried read kRepairedValue.
  uint16_t repaired_lines = 0;
  const uint32_t* ranges_mm = nullptr;    // the caller's buffer
  const uint32_t* intensities = nullptr;  // null unless GE/ME
};

struct Reply {
  ReplyKind kind = ReplyKind::kStatus;
  CommandKind command = CommandKind::kVV;
  Status status;
  char scip11_status = 0;
  FixedVector<KeyRecord, kMaxRecords> records;
  ScanResult scan;
  uint32_t time_ms = 0;
};

struct ReplyFault {
  ReplyError error = ReplyError::kTruncated;
  uint16_t line = 0;
};

struct ReplyResult {
  bool ok = false;
  Reply reply;       // when ok
  ReplyFault fault;  // when !ok
};

struct ReplyCounters {
  uint32_t replies = 0;
  uint32_t blank_lines_skipped = 0;
  uint32_t abandoned = 0;  // replies cut short by a new expect() (the client gave up on them)
  uint32_t lines_repaired = 0;  // scan data lines replaced by kRepairedValue (line repair on)
  uint32_t errors[static_cast<size_t>(ReplyError::kCount)] = {};
  uint32_t error(ReplyError e) const { return errors[static_cast<size_t>(e)]; }
};

}  // namespace icam::scip
