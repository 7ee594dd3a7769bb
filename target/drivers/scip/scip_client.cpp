#include "target/drivers/scip/scip_client.h"

#include "protocol/scip/command_builder.h"
#include "protocol/scip/status.h"
#include "target/drivers/scip/sensor_spec_reader.h"

namespace icam::drivers {
namespace {

using scip::CommandKind;
using scip::ReplyError;
using scip::ReplyKind;

constexpr size_t kReadChunk = 64;
// Resends of one command after a damaged reply before starting over from the empty line.
constexpr uint8_t kMaxAttempts = 3;
// SCIP2.0 / TM2 detours in one connect: a sensor that keeps answering QT with E or 0E after
// being switched is not going to switch, and the connect starts over.
constexpr uint8_t kMaxHandshakeRounds = 3;
constexpr uint16_t kMaxRangeMm = 0xFFFFu;
constexpr uint32_t kCharsPerValue = 3;  // MD: 3-character ranges
constexpr uint32_t kLineChars = 64;     // data characters per block line (scip2.md "Framing")
constexpr char kScip11Refusal = 'E';
constexpr uint8_t kTm2Leave = 2;
constexpr uint8_t kUnlimitedScans = 0;
// MD/MS block status 98: the sensor resumed after an error by itself; the stream goes on, so
// it is counted but needs no recovery. (The codec reads a 98 block that carries data as
// malformed, so such a block is dropped and counted there.)
constexpr scip::Status kStreamResumed{'9', '8'};

// A probe that heard at least this many SCIP bytes per malformed one heard clean text: the
// rate is right. Random bytes (a wrong rate) are 96 of 256 printable or LF, a ratio near
// 0.6; a right rate with one noise byte in a block gives hundreds.
constexpr uint16_t kCleanBytesPerGarbageByte = 8;

// Bytes no SCIP reply contains: the sensor sends printable ASCII and LF only.
bool is_malformed_byte(uint8_t b) { return b != '\n' && (b < 0x20 || b > 0x7E); }

}  // namespace

ScipClient::ScipClient(const ScipClientParams& params, hal::Uart& uart, const hal::Clock& clock)
    : params_(params),
      uart_(uart),
      clock_(clock),
      stamps_(params.stamp_jump_tolerance_ms),
      parser_(in_flight_, nullptr, kMaxValues) {
  parser_.set_line_repair(params_.max_repaired_lines != 0);
  rate_control_ = has_bit_rate(params_.model) && params_.bit_rate_bps != 0;
  if (rate_control_) {
    if (uart_.set_bit_rate(params_.bit_rate_bps)) {
      uart_rate_bps_ = params_.bit_rate_bps;
    } else {
      // The port cannot run at the configured rate: it stays at the rate it was opened at,
      // and the client cannot search either (it would not know where it stands).
      ++counters_.bit_rate_refusals;
      last_fault_ = ScipFault::kBitRateRefused;
      rate_control_ = false;
    }
  }
  begin_connect(false, clock_.now_ms());
}

ScipClientState ScipClient::state() const {
  switch (phase_) {
    case Phase::kFailed: return failed_state_;
    case Phase::kFlush:
    case Phase::kAwaitQt:
    case Phase::kAwaitScip20:
    case Phase::kAwaitTm2:
    case Phase::kDrain:
    case Phase::kAwaitSs:
      return recovering_ ? ScipClientState::kRecovering : ScipClientState::kConnecting;
    case Phase::kAwaitPp:
    case Phase::kAwaitMdAck:
      return recovering_ ? ScipClientState::kRecovering : ScipClientState::kConfiguring;
    case Phase::kStreaming:
      return recovering_ ? ScipClientState::kRecovering : ScipClientState::kStreaming;
  }
  return ScipClientState::kConnecting;
}

void ScipClient::restart() { begin_connect(false, clock_.now_ms()); }

// ---- transitions ---------------------------------------------------------------------------

void ScipClient::begin_connect(bool after_failure, uint32_t now_ms) {
  if (after_failure) ++counters_.reconnects;
  recovering_ = false;
  handshake_rounds_ = 0;
  // Every connect starts at the configured rate: where a working sensor is after our SS.
  probe_index_ = 0;
  ss_refused_ = false;
  if (rate_control_ && uart_rate_bps_ != params_.bit_rate_bps) {
    // Accepted at start-up, so accepted now; a refusal would leave the rate found.
    if (set_uart_rate(params_.bit_rate_bps)) uart_rate_bps_ = params_.bit_rate_bps;
  }
  // Whatever the parser held belongs to the abandoned exchange.
  (void)parser_.timeout();
  parser_.clear_expectation();
  in_reply_ = false;
  // The empty line ends any partial command the sensor holds; its reply is nothing.
  tx_.start_empty_line();
  tx_pending_ = true;
  enter_discard(Phase::kFlush, now_ms, params_.flush_silence_ms);
}

void ScipClient::begin_recovery(uint32_t now_ms) {
  recovering_ = true;
  handshake_rounds_ = 0;
  (void)parser_.timeout();
  in_reply_ = false;
  send(scip::make_simple(CommandKind::kQT), Phase::kAwaitQt, now_ms);
}

void ScipClient::enter_discard(Phase phase, uint32_t now_ms, uint16_t quiet_ms) {
  phase_ = phase;
  phase_start_ms_ = now_ms;
  last_rx_ms_ = now_ms;
  discard_quiet_ms_ = quiet_ms;
}

void ScipClient::send(const scip::Command& cmd, Phase next, uint32_t now_ms) {
  const bool same = phase_ == next && current_.kind == cmd.kind;
  attempts_ = same ? static_cast<uint8_t>(attempts_ + 1u) : uint8_t{1};
  current_ = cmd;
  phase_ = next;
  phase_start_ms_ = now_ms;
  rx_since_send_ = false;
  garbage_since_send_ = 0;
  clean_since_send_ = 0;
  // Both fail only for a command that cannot be written, which the geometry check rules
  // out; the time-out then restarts the connect.
  (void)parser_.expect(cmd);
  (void)tx_.start(cmd);
  tx_pending_ = true;
}

void ScipClient::resend(uint32_t now_ms) {
  if (attempts_ >= kMaxAttempts) {
    begin_connect(true, now_ms);
    return;
  }
  const scip::Command cmd = current_;
  send(cmd, phase_, now_ms);
}

void ScipClient::after_drain(uint32_t now_ms) {
  if (rate_control_ && !ss_refused_ && uart_rate_bps_ != params_.bit_rate_bps) {
    send(scip::make_ss(params_.bit_rate_bps), Phase::kAwaitSs, now_ms);
    return;
  }
  if (recovering_ && have_spec_) {
    send(md_, Phase::kAwaitMdAck, now_ms);
  } else {
    send(scip::make_simple(CommandKind::kPP), Phase::kAwaitPp, now_ms);
  }
}

void ScipClient::fail(ScipClientState state, ScipFault fault) {
  last_fault_ = fault;
  failed_state_ = state;
  phase_ = Phase::kFailed;
  recovering_ = false;
  parser_.clear_expectation();
}

void ScipClient::command_failed(ScipFault fault, uint32_t now_ms) {
  last_fault_ = fault;
  begin_connect(true, now_ms);
}

bool ScipClient::awaiting_reply() const {
  return phase_ == Phase::kAwaitQt || phase_ == Phase::kAwaitScip20 ||
         phase_ == Phase::kAwaitTm2 || phase_ == Phase::kAwaitPp ||
         phase_ == Phase::kAwaitMdAck || phase_ == Phase::kAwaitSs;
}

// ---- bit rate ------------------------------------------------------------------------------

uint8_t ScipClient::probe_count() const {
  const uint8_t listed = params_.search_bit_rate_count < kMaxSearchBitRates
                             ? params_.search_bit_rate_count
                             : kMaxSearchBitRates;
  uint8_t n = 1;  // the configured rate
  for (uint8_t i = 0; i < listed; ++i) {
    const uint32_t r = params_.search_bit_rates_bps[i];
    if (r != 0 && r != params_.bit_rate_bps) ++n;
  }
  return n;
}

uint32_t ScipClient::probe_rate(uint8_t index) const {
  if (index == 0) return params_.bit_rate_bps;
  const uint8_t listed = params_.search_bit_rate_count < kMaxSearchBitRates
                             ? params_.search_bit_rate_count
                             : kMaxSearchBitRates;
  uint8_t k = 0;
  for (uint8_t i = 0; i < listed; ++i) {
    const uint32_t r = params_.search_bit_rates_bps[i];
    if (r == 0 || r == params_.bit_rate_bps) continue;
    if (++k == index) return r;
  }
  return params_.bit_rate_bps;
}

bool ScipClient::set_uart_rate(uint32_t rate_bps) {
  if (!uart_.set_bit_rate(rate_bps)) {
    ++counters_.bit_rate_refusals;
    last_fault_ = ScipFault::kBitRateRefused;
    return false;
  }
  uart_rate_bps_ = rate_bps;
  return true;
}

void ScipClient::next_probe(uint32_t now_ms) {
  // Rates the UART refuses are passed over (counted); the loop ends with the list.
  for (;;) {
    ++probe_index_;
    if (probe_index_ >= probe_count()) {
      // Unheard at every rate (unplugged, powered off): start over, from the configured rate.
      ++counters_.bit_rate_sweeps;
      last_fault_ = ScipFault::kNoBitRate;
      begin_connect(true, now_ms);
      return;
    }
    if (set_uart_rate(probe_rate(probe_index_))) break;
  }
  ++counters_.bit_rate_probes;
  // Bytes of the exchange at the previous rate mean nothing at this one.
  (void)parser_.timeout();
  in_reply_ = false;
  skipping_ = false;
  attempts_ = 0;
  send(scip::make_simple(CommandKind::kQT), Phase::kAwaitQt, now_ms);
  // The empty line first: what we sent at the wrong rate reached the sensor as garbage,
  // possibly a partial line it still holds.
  (void)tx_.start_after_empty_line(current_);
}

// ---- step ----------------------------------------------------------------------------------

void ScipClient::step() {
  const uint32_t now_ms = clock_.now_ms();
  if (tx_pending_) {
    if (tx_.pump(uart_)) ++counters_.tx_refusals;
    if (tx_.done()) {
      tx_pending_ = false;
      // Reply time-outs run from the moment the sensor can have the whole command.
      phase_start_ms_ = now_ms;
      if (discarding()) last_rx_ms_ = now_ms;
    }
  }
  read_uart(now_ms);
  check_timers(now_ms);
}

void ScipClient::read_uart(uint32_t now_ms) {
  uint8_t chunk[kReadChunk];
  size_t budget = params_.max_rx_bytes_per_step;
  while (budget > 0) {
    const size_t want = budget < kReadChunk ? budget : kReadChunk;
    const size_t n = uart_.read(chunk, want);
    if (n == 0) break;
    budget -= n;
    last_rx_ms_ = now_ms;
    if (!tx_pending_) rx_since_send_ = true;
    for (size_t i = 0; i < n; ++i) {
      // Counted only once the command is out: earlier bytes answer the previous exchange.
      const bool counted = !tx_pending_;
      if (is_malformed_byte(chunk[i])) {
        ++counters_.malformed_bytes;
        if (counted && garbage_since_send_ < 0xFFFFu) ++garbage_since_send_;
      } else if (counted && clean_since_send_ < 0xFFFFu) {
        ++clean_since_send_;
      }
    }
    on_bytes(chunk, n, now_ms);
  }
}

void ScipClient::on_bytes(const uint8_t* data, size_t n, uint32_t now_ms) {
  while (n > 0) {
    // The flush, the drain and a failed client read nothing: the bytes are dropped whole.
    if (discarding() || phase_ == Phase::kFailed) return;
    if (!in_reply_) {
      in_reply_ = true;
      reply_start_ms_ = now_ms;
    }
    const size_t used = parser_.feed(data, n);
    data += used;
    n -= used;
    if (parser_.has_result()) {
      in_reply_ = false;
      on_result(parser_.result(), now_ms);
    }
  }
}

void ScipClient::check_timers(uint32_t now_ms) {
  if (tx_pending_) {
    if (now_ms - phase_start_ms_ >= params_.command_timeout_ms) {
      command_failed(ScipFault::kTxFull, now_ms);
    }
    return;
  }
  // At a wrong rate the reply is garbage: give the rate up as soon as that is clear.
  if (probing() && garbage_since_send_ >= params_.probe_garbage_bytes) {
    ++counters_.timeouts;
    last_fault_ = ScipFault::kReplyTimeout;
    next_probe(now_ms);
    return;
  }
  // A reply or block that stopped half way: the parser ends it as truncated.
  if (in_reply_ && now_ms - last_rx_ms_ >= params_.byte_gap_timeout_ms) {
    in_reply_ = false;
    if (parser_.timeout()) {
      ++counters_.timeouts;
      last_fault_ = ScipFault::kReplyTimeout;
      // Only a command's own reply is worth a retry; a block's loss is left to the stall.
      if (awaiting_reply()) {
        resend(now_ms);
        return;
      }
    }
  }
  switch (phase_) {
    case Phase::kFlush:
      if (now_ms - last_rx_ms_ >= discard_quiet_ms_ ||
          now_ms - phase_start_ms_ >= params_.flush_max_ms) {
        send(scip::make_simple(CommandKind::kQT), Phase::kAwaitQt, now_ms);
      }
      break;
    case Phase::kDrain:
      if (now_ms - last_rx_ms_ >= discard_quiet_ms_) {
        after_drain(now_ms);
      } else if (now_ms - phase_start_ms_ >= params_.command_timeout_ms) {
        // QT was answered but the bytes do not stop: start over.
        ++counters_.timeouts;
        command_failed(ScipFault::kReplyTimeout, now_ms);
      }
      break;
    case Phase::kAwaitQt:
    case Phase::kAwaitScip20:
    case Phase::kAwaitTm2:
    case Phase::kAwaitPp:
    case Phase::kAwaitMdAck:
    case Phase::kAwaitSs: {
      const uint32_t waited_ms = now_ms - phase_start_ms_;
      const uint32_t limit_ms = probing() ? params_.probe_timeout_ms : params_.command_timeout_ms;
      if ((!rx_since_send_ && waited_ms >= params_.reply_timeout_ms) || waited_ms >= limit_ms) {
        ++counters_.timeouts;
        if (probing()) {
          last_fault_ = ScipFault::kReplyTimeout;
          // Clean SCIP text at this rate (a stream still running, our QT lost in a gap of
          // the line): the rate is right, so QT is asked again here, not at the next rate.
          const bool clean = clean_since_send_ >= params_.probe_garbage_bytes &&
                             uint32_t{clean_since_send_} >=
                                 uint32_t{kCleanBytesPerGarbageByte} * garbage_since_send_;
          if (clean && attempts_ < kMaxAttempts) {
            resend(now_ms);
          } else {
            next_probe(now_ms);
          }
        } else {
          command_failed(ScipFault::kReplyTimeout, now_ms);
        }
      }
      break;
    }
    case Phase::kStreaming:
      if (now_ms - last_progress_ms_ >= stall_timeout_ms_) {
        ++counters_.stalls;
        stalled_ = true;
        last_fault_ = ScipFault::kStall;
        begin_recovery(now_ms);
      }
      break;
    case Phase::kFailed: break;
  }
}

// ---- replies -------------------------------------------------------------------------------

void ScipClient::on_result(const scip::ReplyResult& result, uint32_t now_ms) {
  if (!result.ok) {
    on_fault(result.fault, now_ms);
    return;
  }
  skipping_ = false;
  const scip::Reply& reply = result.reply;
  switch (phase_) {
    case Phase::kAwaitQt: on_qt_reply(reply, now_ms); break;
    case Phase::kAwaitScip20:
    case Phase::kAwaitTm2:
      // Any answer ('0', 0E "already SCIP 2.0", 00, 03 "not in adjust mode") means the sensor
      // heard it; QT tells whether it worked.
      send(scip::make_simple(CommandKind::kQT), Phase::kAwaitQt, now_ms);
      break;
    case Phase::kAwaitPp: on_pp_reply(reply, now_ms); break;
    case Phase::kAwaitMdAck: on_md_reply(reply, now_ms); break;
    case Phase::kAwaitSs: on_ss_reply(reply, now_ms); break;
    case Phase::kStreaming: on_stream_reply(reply, now_ms); break;
    case Phase::kFlush:
    case Phase::kDrain:
    case Phase::kFailed: break;
  }
}

void ScipClient::on_fault(const scip::ReplyFault& fault, uint32_t now_ms) {
  // Line 0 is an echo that was not ours: a stray reply, a block of an old stream, or noise.
  // The parser would skip everything up to the next blank line, and after a noise line that
  // blank line is the end of the *next* block, which would be lost too. So the parser is put
  // back to idle at once (timeout() is its only reset) and every following line is tried as
  // our echo: resynchronising on the next line, as MAVLink does on the next start byte. A run
  // of such lines counts as one resync.
  if (fault.line == 0 && fault.error != ReplyError::kTruncated) {
    (void)parser_.timeout();
    if (!skipping_) ++counters_.resyncs;
    skipping_ = true;
    return;
  }
  skipping_ = false;
  const bool checksum = fault.error == ReplyError::kChecksum;
  if (phase_ == Phase::kStreaming) {
    // A block whose echo matched is our stream, alive: damage on the line (noise, a byte
    // lost) is not a stall, and restarting MD would only lose the next blocks too.
    last_progress_ms_ = now_ms;
    if (checksum) {
      ++counters_.scans_dropped_checksum;
      last_fault_ = ScipFault::kChecksum;
    } else {
      ++counters_.scans_dropped_malformed;
      last_fault_ = ScipFault::kMalformed;
    }
    return;
  }
  if (awaiting_reply()) {
    // Our own reply, damaged: ask again.
    ++counters_.replies_damaged;
    last_fault_ = checksum ? ScipFault::kChecksum : ScipFault::kMalformed;
    if (phase_ == Phase::kAwaitMdAck) {
      // The sensor may be streaming already; its blocks (or the stall) will tell.
      phase_ = Phase::kStreaming;
      last_progress_ms_ = now_ms;
      return;
    }
    resend(now_ms);
  }
}

void ScipClient::on_qt_reply(const scip::Reply& reply, uint32_t now_ms) {
  const bool ok = reply.kind == ReplyKind::kStatus && reply.status == scip::status::kOk;
  const bool scip11 = reply.kind == ReplyKind::kScip11 && reply.scip11_status == kScip11Refusal;
  const bool adjust = reply.kind == ReplyKind::kStatus && reply.status == scip::status::kUndefined2;
  // Any of these is the sensor's voice: the line is at its rate.
  if (rate_control_ && (ok || scip11 || adjust)) counters_.bit_rate_found_bps = uart_rate_bps_;
  if (ok) {
    parser_.clear_expectation();
    enter_discard(Phase::kDrain, now_ms, params_.drain_silence_ms);
    return;
  }
  if ((scip11 || adjust) && handshake_rounds_ < kMaxHandshakeRounds) {
    ++handshake_rounds_;
    if (scip11) {
      send(scip::make_simple(CommandKind::kScip20), Phase::kAwaitScip20, now_ms);
    } else {
      send(scip::make_tm(kTm2Leave), Phase::kAwaitTm2, now_ms);
    }
    return;
  }
  ++counters_.unexpected_statuses;
  command_failed(ScipFault::kUnexpectedStatus, now_ms);
}

void ScipClient::on_pp_reply(const scip::Reply& reply, uint32_t now_ms) {
  if (reply.kind != ReplyKind::kInfo) {
    ++counters_.unexpected_statuses;
    last_fault_ = ScipFault::kUnexpectedStatus;
    resend(now_ms);
    return;
  }
  SensorSpec spec;
  switch (read_sensor_spec(reply.records, params_.model, &spec)) {
    case SpecError::kNone: break;
    case SpecError::kModelMismatch:
      fail(ScipClientState::kFailedModelMismatch, ScipFault::kModelMismatch);
      return;
    case SpecError::kMissingKey:
    case SpecError::kBadNumber:
      ++counters_.replies_damaged;
      last_fault_ = ScipFault::kMalformed;
      resend(now_ms);
      return;
  }
  ScanGeometry geometry;
  if (derive_geometry(spec, params_, kMaxValues, &geometry) != GeometryError::kNone) {
    fail(ScipClientState::kFailedGeometry, ScipFault::kBadGeometry);
    return;
  }
  spec_ = spec;
  geometry_ = geometry;
  have_spec_ = true;
  const uint32_t periods = params_.stall_periods == 0 ? 1u : params_.stall_periods;
  stall_timeout_ms_ = params_.stall_timeout_ms != 0 ? params_.stall_timeout_ms
                                                    : geometry.stream_period_ms * periods;
  md_ = scip::make_stream(CommandKind::kMD, geometry.start_step, geometry.end_step,
                          geometry.cluster, geometry.interval, kUnlimitedScans);
  // Fixed for the session: only the ranges and stamps change from scan to scan.
  view_.ranges_mm = complete_;
  view_.count = geometry.values;
  view_.first_angle_rad = geometry.first_angle_rad;
  view_.step_angle_rad = geometry.step_angle_rad;
  view_.dmin_mm = spec.dmin_mm;
  view_.dmax_mm = spec.dmax_mm;
  send(md_, Phase::kAwaitMdAck, now_ms);
}

void ScipClient::on_md_reply(const scip::Reply& reply, uint32_t now_ms) {
  if (reply.kind == ReplyKind::kStreamAck || reply.kind == ReplyKind::kStreamScan) {
    phase_ = Phase::kStreaming;
    last_progress_ms_ = now_ms;
    // The acknowledgement was lost but the stream runs: take the block.
    if (reply.kind == ReplyKind::kStreamScan) on_stream_reply(reply, now_ms);
    return;
  }
  // MD refused (10 laser off, 5x hardware, 0x parameters, ...): start over.
  ++counters_.unexpected_statuses;
  command_failed(ScipFault::kUnexpectedStatus, now_ms);
}

void ScipClient::on_ss_reply(const scip::Reply& reply, uint32_t now_ms) {
  parser_.clear_expectation();
  if (reply.kind == ReplyKind::kStatus && reply.status == scip::status::kOk) {
    // The sensor switches once its reply has left, and the whole reply is in: follow it.
    if (!set_uart_rate(params_.bit_rate_bps)) {
      command_failed(ScipFault::kBitRateRefused, now_ms);
      return;
    }
    ++counters_.bit_rate_changes;
    enter_discard(Phase::kDrain, now_ms, params_.bit_rate_settle_ms);
    return;
  }
  // 01 not numeric, 02 invalid rate, 04 not supported (USB), anything else, and 03 "already
  // at that rate", which contradicts the line (SS goes out only when the sensor answered at
  // another rate: following the claim would lose a sensor that works where it is heard). The
  // sensor stays where it was heard, and so does this session: slower, but streaming.
  ++counters_.bit_rate_refusals;
  last_fault_ = ScipFault::kBitRateRefused;
  ss_refused_ = true;
  enter_discard(Phase::kDrain, now_ms, params_.drain_silence_ms);
}

void ScipClient::on_stream_reply(const scip::Reply& reply, uint32_t now_ms) {
  if (reply.kind == ReplyKind::kStreamScan) {
    accept_scan(reply.scan, now_ms);
    return;
  }
  if (reply.kind == ReplyKind::kStreamAck) return;  // a repeated 00: harmless
  // A block carrying another status: 21-49 processing stopped, 50-97 hardware; the stream
  // has ended, so restart it now rather than wait for the stall.
  ++counters_.unexpected_statuses;
  last_fault_ = ScipFault::kUnexpectedStatus;
  if (reply.status != kStreamResumed) begin_recovery(now_ms);
}

void ScipClient::accept_scan(const scip::ScanResult& scan, uint32_t now_ms) {
  if (scan.count != geometry_.values) {
    ++counters_.scans_dropped_malformed;
    last_fault_ = ScipFault::kMalformed;
    return;
  }
  // At least half of the block's lines must be the sensor's: a small scan with its one line
  // repaired would be nothing but zeros.
  const uint32_t lines = (uint32_t{geometry_.values} * kCharsPerValue + kLineChars - 1u) / kLineChars;
  if (scan.repaired_lines > params_.max_repaired_lines || 2u * scan.repaired_lines > lines) {
    ++counters_.scans_dropped_checksum;
    last_fault_ = ScipFault::kChecksum;
    return;
  }
  for (size_t i = 0; i < scan.count; ++i) {
    if (scan.ranges_mm[i] > kMaxRangeMm) {
      ++counters_.scans_dropped_malformed;
      last_fault_ = ScipFault::kMalformed;
      return;
    }
  }
  uint64_t unwrapped_ms = 0;
  switch (stamps_.push(scan.stamp_ms, reply_start_ms_, &unwrapped_ms)) {
    case StampUnwrapper::Verdict::kRepeated:
      ++counters_.scans_dropped_repeated_stamp;
      last_fault_ = ScipFault::kRepeatedStamp;
      return;
    case StampUnwrapper::Verdict::kJump:
      ++counters_.stamp_jumps;
      last_fault_ = ScipFault::kStampJump;
      break;
    case StampUnwrapper::Verdict::kFirst:
    case StampUnwrapper::Verdict::kOk: break;
  }
  ++counters_.scans_good;
  if (scan.repaired_lines != 0) {
    ++counters_.scans_repaired;
    counters_.lines_repaired += scan.repaired_lines;
    last_fault_ = ScipFault::kChecksum;
  }
  last_progress_ms_ = now_ms;
  recovering_ = false;
  if (stalled_) {
    stalled_ = false;
    ++counters_.recoveries;
  }
  if (ready_) {
    ++counters_.scans_missed;
    return;
  }
  for (size_t i = 0; i < scan.count; ++i) complete_[i] = static_cast<uint16_t>(scan.ranges_mm[i]);
  view_.sensor_stamp_ms = unwrapped_ms;
  view_.sensor_stamp_raw = scan.stamp_ms & StampUnwrapper::kRawMask;
  view_.board_stamp_ms = reply_start_ms_;
  ++view_.sequence;
  ready_ = true;
}

}  // namespace icam::drivers
