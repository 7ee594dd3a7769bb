// The SCIP client's counters, copied into telemetry as they are. Each counts events since
// construction (restart() keeps them: telemetry wants totals); all wrap at 2^32.
#pragma once
#include <stdint.h>

namespace icam::drivers {

struct ScipClientCounters {
  uint32_t scans_good = 0;               // accepted and published (or missed, below)
  uint32_t scans_dropped_checksum = 0;   // a line of the block failed its checksum
  uint32_t scans_dropped_malformed = 0;  // wrong value count, bad encoding, range > 65535 mm
  uint32_t scans_dropped_repeated_stamp = 0;
  uint32_t scans_repaired = 0;           // accepted with damaged lines (max_repaired_lines)
  uint32_t lines_repaired = 0;           // damaged data lines in accepted scans
  uint32_t scans_missed = 0;             // good, but the consumer still held the previous one
  uint32_t stamp_jumps = 0;              // sensor stamp did not follow the board clock
  uint32_t timeouts = 0;                 // no reply in time, or a reply/block stopped half way
  uint32_t stalls = 0;                   // streams found stalled (each starts a recovery)
  uint32_t recoveries = 0;               // recoveries that brought the stream back
  uint32_t reconnects = 0;               // full restarts (empty line, QT, PP, MD) after failures
  uint32_t resyncs = 0;                  // runs of unexpected lines skipped to find our reply
  uint32_t unexpected_statuses = 0;      // a status the current step did not expect
  uint32_t malformed_bytes = 0;          // bytes of replies the parser rejected as malformed
  uint32_t replies_damaged = 0;          // a reply to our command failed a checksum or its form
  uint32_t tx_refusals = 0;              // steps in which the UART refused part of a command
  // Bit-rate search (RS-232 models). A rate given up is also counted in `timeouts`.
  uint32_t bit_rate_probes = 0;          // rates tried after QT went unanswered at another
  uint32_t bit_rate_sweeps = 0;          // searches that went through every rate unheard
  uint32_t bit_rate_changes = 0;         // SS answered 00 and the UART followed
  uint32_t bit_rate_refusals = 0;        // SS answered 01/02/03/04 (or another status), or
                                         // a rate the UART refused
  uint32_t bit_rate_found_bps = 0;       // not a count: the rate QT was last answered at
};

}  // namespace icam::drivers
