// The SCIP client's one parameter table: what to ask the sensor for and how long to wait for
// it. Every time is in milliseconds of the board clock; the defaults are the SLAM board's
// (a UTM-30LX at about 5 scans/s and 1 degree per value) and the time-outs of Hokuyo's own
// client library (scip2.md "What real clients do").
#pragma once
#include <stdint.h>

namespace icam::drivers {

// The sensors the rig and the quadrotor carry (scip2.md "Real sensors' values").
enum class ScipModel : uint8_t {
  kUtm30lx,  // PP MODL "UTM-30LX"
  kUrg04lx,  // PP MODL "URG-04LX(Hokuyo Automatic Co.,Ltd.)"; may start in SCIP 1.1
};

// RS-232 models have a bit rate to find and set (SS); a USB CDC model (UTM-30LX) answers SS
// with 04 and is heard at whatever rate the host port is set to.
constexpr bool has_bit_rate(ScipModel model) { return model == ScipModel::kUrg04lx; }

// The SS rates of scip2.md (38400 on some models only), the power-up default 19200 first.
constexpr uint8_t kMaxSearchBitRates = 8;

struct ScipClientParams {
  // The model PP must report; any other stops the client in kFailedModelMismatch, because a
  // scan read with the wrong geometry would put every wall in the wrong place.
  ScipModel model = ScipModel::kUtm30lx;

  // --- what MD asks for ----------------------------------------------------------------
  // Steps, clamped to PP's AMIN..AMAX (the sensor would refuse them with 04/05 otherwise).
  uint16_t start_step = 0;     // 0..9999; UTM-30LX 0 = -135 degrees
  uint16_t end_step = 1080;    // 0..9999; UTM-30LX 1080 = +135 degrees
  uint8_t cluster = 4;         // 1..99 steps per value; 4 x 0.25 deg = 1 deg on a UTM-30LX
  uint8_t interval = 7;        // 0..9 scans skipped between sent ones: 40 / (7+1) = 5 scans/s

  // --- time-outs -------------------------------------------------------------------------
  // Longest wait for the first byte of an expected reply (Hokuyo's library: 140 ms).
  uint16_t reply_timeout_ms = 140;
  // Longest silence inside a reply or scan block once it has started: the sensor sends a
  // block back to back, so a gap this long means it stopped half way (a partial line).
  uint16_t byte_gap_timeout_ms = 100;
  // Longest a whole reply may take from the command being sent, stray scan blocks before its
  // echo included: QT to a sensor still streaming full-resolution scans at 115200 bit/s must
  // first finish a 3.3 kB block (about 290 ms).
  uint16_t command_timeout_ms = 600;
  // The start-up flush: after the empty line, discard until this much silence (Hokuyo: 140)...
  uint16_t flush_silence_ms = 140;
  // ...but no longer than this, because a sensor still streaming is never silent; QT stops it.
  uint16_t flush_max_ms = 300;
  // After QT's reply, discard until this much silence: bytes already in the sensor's or the
  // board's buffers must not be read as the reply to the next command.
  uint16_t drain_silence_ms = 60;
  // A stream with no accepted scan for this long is stalled and restarted (QT, drain, MD).
  // 0 derives it as stall_periods x the stream's period (from PP SCAN and `interval`).
  uint16_t stall_timeout_ms = 0;
  uint8_t stall_periods = 3;  // 1..20, used when stall_timeout_ms is 0

  // --- bit rate (RS-232 models only; has_bit_rate()) --------------------------------------
  // The rate the client runs the line at: set on the UART at start-up and, when the sensor
  // is heard at another rate, on the sensor with SS. 115200 carries the SLAM board's scan
  // (about 0.6 kB per URG-04LX block, 47 ms) where the 19200 default needs 0.3 s.
  uint32_t bit_rate_bps = 115200;
  // The rates tried in turn when QT is not answered at the current one (the configured rate
  // is always tried first and skipped here). 0 entries end the list early.
  uint32_t search_bit_rates_bps[kMaxSearchBitRates] = {19200, 38400, 57600, 115200,
                                                       250000, 500000, 750000, 0};
  uint8_t search_bit_rate_count = 7;  // 0..kMaxSearchBitRates; 0: no search (rate fixed)
  // A rate is given up when QT's reply has not started within reply_timeout_ms, or when
  // this many bytes no SCIP reply contains (control or 8-bit bytes, what a UART makes of a
  // wrong rate) arrive first, or at the latest after probe_timeout_ms: a sensor streaming at
  // the right rate delivers clean lines, which may delay QT's echo by a whole block.
  uint16_t probe_garbage_bytes = 8;  // 1..255
  uint16_t probe_timeout_ms = 600;   // 140..5000
  // After SS answered 00: the sensor switches once its reply has left; our UART follows, and
  // bytes are discarded until this much quiet before the next command.
  uint16_t bit_rate_settle_ms = 60;  // 10..1000

  // --- CPU budget -------------------------------------------------------------------------
  // Most bytes one step() reads, so one step never takes long; 1024 per 10 ms step is about
  // nine times what 115200 bit/s delivers.
  uint16_t max_rx_bytes_per_step = 1024;

  // --- damaged blocks ---------------------------------------------------------------------
  // A scan block with up to this many damaged data lines (checksum, length or encoding) is
  // kept, the values of those lines reading 0 (no measurement: below DMIN); more, and the
  // block is dropped (counted in scans_dropped_checksum). Range [0, 20]; 0: every damaged
  // block is dropped, as Hokuyo's library does. 3 lines of a 271-value UTM-30LX block (13
  // lines) are about 63 values, 23 % of the scan: the walls are still seen on either side.
  uint8_t max_repaired_lines = 3;

  // --- time stamps ------------------------------------------------------------------------
  // A sensor stamp whose advance differs from the board clock's advance between the same two
  // scans by more than this is a jump (counted; the unwrapped stamp follows the board clock
  // across it). It must exceed the board's read jitter: one main-loop period (up to 10 ms)
  // plus the receive buffering.
  uint16_t stamp_jump_tolerance_ms = 50;
};

}  // namespace icam::drivers
