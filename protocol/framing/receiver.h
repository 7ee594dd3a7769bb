// The byte-fed receiver every link shares: frames (decoder.h) -> typed messages -> the link's
// Handler. A link supplies only what differs, as a traits struct:
//
//   struct ReceiverLink {
//     using Handler = boardlink::Handler;                       // its handler interface
//     static DecoderConfig config() { return {kLink, kVersion, kMessages, kMessageCount}; }
//     using Routes = framing::Routes<&Handler::on_heartbeat, &Handler::on_pose, ...>;
//   };
//   using Receiver = framing::Receiver<ReceiverLink>;
//
// Each route is a Handler member `void on_x(const M&)` or `void on_x(const M&, uint8_t source)`:
// the message type M (its kId and read(ByteView)) is taken from the member's signature, so a
// message is named once. Ids and lengths are checked by the decoder against kMessages before
// a payload is read; a payload whose fields are out of range (M::read returns false) is
// counted in bad_payloads() and not delivered.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "protocol/common/bytes.h"
#include "protocol/framing/decoder.h"

namespace icam::framing {

// What a route's handler member looks like: the message it takes, and whether it also takes
// the frame's source.
template <typename Member>
struct RouteSignature;

template <typename H, typename M>
struct RouteSignature<void (H::*)(const M&)> {
  using Message = M;
  static constexpr bool kTakesSource = false;
};

template <typename H, typename M>
struct RouteSignature<void (H::*)(const M&, uint8_t)> {
  using Message = M;
  static constexpr bool kTakesSource = true;
};

// One handler member per message of the link.
template <auto... Members>
struct Routes {
  // Decodes the frame with the route whose message id matches and delivers it. Returns
  // false when the payload did not read (or, unreachable behind the decoder, no route has
  // that id).
  template <typename Handler>
  static bool deliver(const Frame& frame, Handler& handler) {
    bool ok = false;
    // Short-circuits at the first route with the frame's id.
    (void)(... || route<Members>(frame, handler, ok));
    return ok;
  }

 private:
  template <auto Member, typename Handler>
  static bool route(const Frame& frame, Handler& handler, bool& ok) {
    using Sig = RouteSignature<decltype(Member)>;
    using M = typename Sig::Message;
    if (frame.msg_id != M::kId) return false;
    M m;
    ok = m.read(frame.payload);
    if (ok) {
      if constexpr (Sig::kTakesSource) {
        (handler.*Member)(m, frame.source);
      } else {
        (handler.*Member)(m);
      }
    }
    return true;
  }
};

template <typename Link>
class Receiver final : private FrameSink {
 public:
  using Handler = typename Link::Handler;

  explicit Receiver(Handler& handler) : decoder_(Link::config()), handler_(handler) {}

  void push(uint8_t byte) { decoder_.push(byte, *this); }
  void push(ByteView bytes) { decoder_.push(bytes, *this); }
  void line_idle() { decoder_.line_idle(*this); }

  const DecoderStats& frame_stats() const { return decoder_.stats(); }
  // Good frames whose payload had a field out of range (typed: kBadPayload in the READMEs).
  uint32_t bad_payloads() const { return bad_payloads_; }
  uint32_t messages() const { return messages_; }

 private:
  void on_frame(const Frame& frame) override {
    if (Link::Routes::deliver(frame, handler_)) {
      ++messages_;
    } else {
      ++bad_payloads_;
    }
  }

  Decoder decoder_;
  Handler& handler_;
  uint32_t bad_payloads_ = 0;
  uint32_t messages_ = 0;
};

}  // namespace icam::framing
