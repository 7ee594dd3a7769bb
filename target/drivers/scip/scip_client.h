// The SLAM board's Hokuyo driver: a SCIP 2.0 client driven by step() from the main loop
// (every 1-10 ms). It never blocks: each step() sends what is due, reads what has arrived,
// and checks its time-outs against the board clock.
//
// Sequence (scip2.md "What real clients do"):
//   connect:   empty line, discard until flush_silence_ms of quiet (at most flush_max_ms),
//              QT   -> 00: drain until drain_silence_ms of quiet
//                   -> 1-character E (SCIP 1.1): SCIP2.0, then QT again
//                   -> 0E (time-adjust mode): TM2, then QT again
//                   -> scan blocks first (still streaming): skipped, counted as resyncs
//   configure: PP (MODL must be the configured model; DMIN..SCAN give the geometry), MD with
//              the configured steps, cluster, interval and unlimited scans, until its 00
//   stream:    every block's lines checksum-checked, its echo checked, its stamp unwrapped
//   bit rate:  RS-232 models (has_bit_rate) only. The UART starts at bit_rate_bps. When
//              the connect's QT is not answered (nothing within reply_timeout_ms, or
//              probe_garbage_bytes of bytes no reply contains, or probe_timeout_ms), the next
//              rate of search_bit_rates_bps is set on the UART and an empty line + QT sent
//              (unless what came was clean SCIP text: then QT is asked again at this rate);
//              a sweep through every rate unheard starts the connect over at bit_rate_bps.
//              Once QT is answered (after SCIP2.0 / TM2 if needed) at another rate: drain,
//              SS<bit_rate_bps>; 00: the UART follows, quiet for bit_rate_settle_ms, then
//              PP; 01/02/04 (and 03 "already there", which contradicts the line): counted,
//              and the session runs at the rate found.
//   recover:   no accepted scan for stall_timeout_ms, or a block status that is not 99:
//              QT, drain, MD (PP is kept); if QT itself gets no answer: reconnect from the
//              empty line (and so the bit-rate search). A failed step of connect/configure
//              reconnects too.
// Search bound (URG-04LX defaults, 7 rates): a sensor that is silent at a wrong rate costs
// 140 ms per rate, one that answers with garbage (streaming) about the time 8 bytes take;
// the worst is probe_timeout_ms per rate, 6 x 600 ms = 3.6 s, plus the flush.
// Worst case from the last good scan to the next one after a stall, with the default
// parameters at 5 scans/s: stall 600 + QT reply + drain 60 + MD ack + up to one stream
// period 200 + the block's transmission (78 ms at 115200) = about 0.95 s (tests measure it).
//
// Output: a double buffer. One scan is decoded in flight (the codec's buffer); a good one is
// published into the complete buffer unless the consumer still holds the previous one
// (then it is counted in scans_missed), so a view stays valid until release().
#pragma once
#include <stdint.h>

#include "protocol/scip/command.h"
#include "protocol/scip/reply_parser.h"
#include "target/drivers/scip/command_sender.h"
#include "target/drivers/scip/scan_geometry.h"
#include "target/drivers/scip/scan_view.h"
#include "target/drivers/scip/scip_client_counters.h"
#include "target/drivers/scip/scip_client_params.h"
#include "target/drivers/scip/scip_client_state.h"
#include "target/drivers/scip/stamp_unwrapper.h"
#include "target/hal/clock.h"
#include "target/hal/uart.h"

namespace icam::drivers {

class ScipClient {
 public:
  // Values of one scan (compile time: it sizes the driver's two scan buffers, 6 B a value).
  // The SLAM board's capacity (target/apps/slam_board.h kScanCapacity): it asks the
  // UTM-30LX for 271 values (cluster 4) and the URG-04LX for at most 681; a configuration
  // asking for more fails at connection (kFailedGeometry, GeometryError::kTooManyValues).
  static constexpr uint16_t kMaxValues = 768;

  ScipClient(const ScipClientParams& params, hal::Uart& uart, const hal::Clock& clock);
  ScipClient(const ScipClient&) = delete;
  ScipClient& operator=(const ScipClient&) = delete;

  void step();

  ScipClientState state() const;
  ScipFault last_fault() const { return last_fault_; }
  const ScipClientCounters& counters() const { return counters_; }

  // A scan is published and not yet released.
  bool scan_ready() const { return ready_; }
  // The published scan; its ranges stay valid until release(). Meaningless unless ready.
  const ScanView& latest_scan() const { return view_; }
  // The consumer is done with the scan: the next good scan may be published.
  void release() { ready_ = false; }

  // Starts over from the empty line (the way out of a kFailed state). Counters are kept.
  void restart();

  // What PP said and the scan it implies; valid once has_sensor_spec().
  bool has_sensor_spec() const { return have_spec_; }
  const SensorSpec& sensor_spec() const { return spec_; }
  const ScanGeometry& geometry() const { return geometry_; }
  // The stall time-out in use (derived from PP unless set in the parameters).
  uint32_t stall_timeout_ms() const { return stall_timeout_ms_; }
  // The rate the client last set on the UART (0: it never sets one: a USB model, or a
  // UART that refused bit_rate_bps at start-up).
  uint32_t uart_bit_rate_bps() const { return rate_control_ ? uart_rate_bps_ : 0; }

 private:
  enum class Phase : uint8_t {
    kFlush,        // empty line sent; discarding until quiet
    kAwaitQt,
    kAwaitScip20,  // SCIP 1.1 sensor asked to switch
    kAwaitTm2,     // leaving time-adjust mode
    kDrain,        // QT (or SS) answered; discarding until quiet
    kAwaitSs,      // the sensor asked to move to bit_rate_bps
    kAwaitPp,
    kAwaitMdAck,
    kStreaming,
    kFailed,       // model mismatch or bad geometry: idle until restart()
  };

  void begin_connect(bool after_failure, uint32_t now_ms);
  void begin_recovery(uint32_t now_ms);
  void send(const scip::Command& cmd, Phase next, uint32_t now_ms);
  void resend(uint32_t now_ms);
  void enter_discard(Phase phase, uint32_t now_ms, uint16_t quiet_ms);
  void after_drain(uint32_t now_ms);
  void fail(ScipClientState state, ScipFault fault);
  void command_failed(ScipFault fault, uint32_t now_ms);

  void read_uart(uint32_t now_ms);
  void on_bytes(const uint8_t* data, size_t n, uint32_t now_ms);
  void on_result(const scip::ReplyResult& result, uint32_t now_ms);
  void on_fault(const scip::ReplyFault& fault, uint32_t now_ms);
  void on_qt_reply(const scip::Reply& reply, uint32_t now_ms);
  void on_pp_reply(const scip::Reply& reply, uint32_t now_ms);
  void on_md_reply(const scip::Reply& reply, uint32_t now_ms);
  void on_ss_reply(const scip::Reply& reply, uint32_t now_ms);
  void on_stream_reply(const scip::Reply& reply, uint32_t now_ms);
  void accept_scan(const scip::ScanResult& scan, uint32_t now_ms);
  void check_timers(uint32_t now_ms);

  bool awaiting_reply() const;
  bool discarding() const { return phase_ == Phase::kFlush || phase_ == Phase::kDrain; }

  // Bit-rate search. Probe 0 is bit_rate_bps, probe i >= 1 the i-th other listed rate.
  bool probing() const { return rate_control_ && !recovering_ && phase_ == Phase::kAwaitQt; }
  uint8_t probe_count() const;
  uint32_t probe_rate(uint8_t index) const;
  bool set_uart_rate(uint32_t rate_bps);
  void next_probe(uint32_t now_ms);

  ScipClientParams params_;
  hal::Uart& uart_;
  const hal::Clock& clock_;

  Phase phase_ = Phase::kFlush;
  ScipClientState failed_state_ = ScipClientState::kConnecting;
  ScipFault last_fault_ = ScipFault::kNone;
  ScipClientCounters counters_;

  // Connection progress.
  bool recovering_ = false;      // a recovery's QT/drain/MD in progress
  bool stalled_ = false;         // a stall not yet followed by a good scan
  uint8_t handshake_rounds_ = 0; // SCIP2.0 / TM2 detours in this connect
  uint8_t attempts_ = 0;         // sends of the current command
  scip::Command current_;        // the command awaited (for resend)
  scip::Command md_;             // the stream request built from the geometry

  // Time-keeping (board clock, wrapping: compared by differences only).
  CommandSender tx_;
  bool tx_pending_ = false;      // the command's bytes are not all accepted yet
  uint32_t phase_start_ms_ = 0;  // when the current phase began (or its command went out)
  uint32_t last_rx_ms_ = 0;      // last byte received
  bool rx_since_send_ = false;
  bool in_reply_ = false;        // bytes fed since the last result
  bool skipping_ = false;        // inside a run of lines that were not our reply
  uint32_t reply_start_ms_ = 0;  // first byte of the reply in progress
  uint32_t last_progress_ms_ = 0;  // last accepted scan (or MD acknowledgement)
  uint16_t discard_quiet_ms_ = 0;  // the silence that ends the current flush or drain
  uint16_t garbage_since_send_ = 0;  // malformed bytes since the command went out
  uint16_t clean_since_send_ = 0;    // and the others (printable, LF)

  // Bit rate.
  bool rate_control_ = false;    // an RS-232 model with a rate to keep (see the sequence)
  uint32_t uart_rate_bps_ = 0;   // what the UART is set to
  uint8_t probe_index_ = 0;      // the rate being tried in this connect
  bool ss_refused_ = false;      // this connect runs at the rate found

  // Sensor and scan.
  bool have_spec_ = false;
  SensorSpec spec_;
  ScanGeometry geometry_;
  uint32_t stall_timeout_ms_ = 0;
  StampUnwrapper stamps_;

  uint32_t in_flight_[kMaxValues] = {};  // the codec decodes into this
  uint16_t complete_[kMaxValues] = {};
  scip::ReplyParser parser_;
  bool ready_ = false;
  ScanView view_;
};

}  // namespace icam::drivers
