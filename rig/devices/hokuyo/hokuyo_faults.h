// Field failures the rig can inject on purpose (scip2.md "What real clients do": time-outs
// mid-stream, silence, checksum errors on data lines, partial lines, repeated stamps). All
// off by default; change them at any time through HokuyoDevice::faults().
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>

namespace rig::devices::hokuyo {

struct HokuyoFaults {
  // Bytes both ways are dropped while silent_from_s <= t < silent_until_s: a sensor that
  // stops answering after hours of streaming, or an unplugged cable.
  double silent_from_s = std::numeric_limits<double>::infinity();
  double silent_until_s = std::numeric_limits<double>::infinity();
  // Per data line of a scan reply: its checksum character is made wrong.
  double data_checksum_error_probability = 0.0;
  // The next this-many completed scans carry the previous scan's time stamp.
  uint32_t repeat_stamp_scans = 0;
  // The next reply stops after this many bytes (a partial line); cleared once used.
  std::optional<size_t> cut_next_reply_after_bytes;
  // Lines end in CR LF instead of LF (what breaks real clients, scip2.md "Framing").
  bool crlf_line_ends = false;
  // The stream in progress sends this many more scan blocks, then ends without a word (the
  // sensor still answers: QT and MD start a new one). Cleared once used.
  std::optional<uint32_t> stream_stops_after_scans;
  // The next forced_status_count commands whose letters are forced_status_command ("MD";
  // "**" any command) are answered with forced_status (two characters, e.g. "0E", "55").
  char forced_status_command[3] = {0, 0, 0};
  char forced_status[3] = {'0', '0', 0};
  uint32_t forced_status_count = 0;
  // The next this-many completed scans carry the previous scan's ranges (stuck values).
  uint32_t stuck_range_scans = 0;
  // Added to the time stamp of every scan completed from now on (a timer jump), ms.
  int32_t stamp_offset_ms = 0;
  // What the faults did (counts of replies forced, streams ended, scans held).
  uint64_t forced_statuses_sent = 0;
  uint64_t streams_stopped = 0;
  uint64_t stuck_scans_sent = 0;
  uint64_t repeated_stamps_sent = 0;  // scans completed with the previous scan's stamp
  uint64_t stamp_jumps_sent = 0;      // scans whose stamp_offset_ms differs from the scan before
  uint64_t scip11_replies_sent = 0;   // SCIP 1.1 replies (a power-up in SCIP 1.1, until SCIP2.0)
};

}  // namespace rig::devices::hokuyo
