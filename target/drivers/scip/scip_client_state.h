// Where the SCIP client is, for telemetry and for the board app to decide whether scans can
// be expected. The two kFailed states are final until restart(): retrying cannot fix a wrong
// sensor or a sensor whose geometry the configuration cannot use.
#pragma once
#include <stdint.h>

namespace icam::drivers {

enum class ScipClientState : uint8_t {
  kConnecting,           // empty line + flush, QT (with SCIP2.0 / TM2 if needed; at each rate
                         // of the bit-rate search), drain, SS if the rate was wrong
  kConfiguring,          // PP, then MD until its 00 acknowledgement
  kStreaming,            // MD acknowledged; scan blocks expected
  kRecovering,           // after a stall or a bad status: QT, drain, MD again
  kFailedModelMismatch,  // PP MODL is not the configured model
  kFailedGeometry,       // PP values unusable, or the configured scan does not fit the buffers
};

// What went wrong last (telemetry's one-word explanation next to the counters).
enum class ScipFault : uint8_t {
  kNone,
  kReplyTimeout,      // no reply, or a reply that stopped half way
  kStall,             // a stream with no accepted scan for stall_timeout
  kChecksum,          // a line's checksum was wrong
  kEchoMismatch,      // a reply's echo was not our command
  kUnexpectedStatus,  // a status the step did not expect (e.g. MD refused)
  kMalformed,         // bytes that do not form a reply (bad lengths, encodings, ...)
  kRepeatedStamp,     // a scan with the previous scan's time stamp
  kStampJump,         // a time stamp that does not follow the board clock
  kModelMismatch,
  kBadGeometry,
  kTxFull,            // the UART refused a command's bytes for a whole reply time-out
  kNoBitRate,         // QT went unanswered at every rate of the search
  kBitRateRefused,    // SS refused (the stream runs at the rate found), or the UART refused a rate
};

constexpr bool is_failed(ScipClientState s) {
  return s == ScipClientState::kFailedModelMismatch || s == ScipClientState::kFailedGeometry;
}

}  // namespace icam::drivers
