#include "protocol/boardlink/receiver.h"

namespace icam::boardlink {

Receiver::Receiver(Handler& handler)
    : decoder_(framing::DecoderConfig{kLink, kVersion, kMessages, kMessageCount}), handler_(handler) {}

namespace {
template <typename M, typename Deliver>
bool decode(const framing::Frame& frame, Deliver deliver) {
  M m;
  if (!m.read(frame.payload)) return false;
  deliver(m);
  return true;
}
}  // namespace

void Receiver::on_frame(const framing::Frame& frame) {
  bool ok = false;
  switch (frame.msg_id) {
    case Heartbeat::kId:
      ok = decode<Heartbeat>(frame, [&](const Heartbeat& m) { handler_.on_heartbeat(m, frame.source); });
      break;
    case Pose::kId: ok = decode<Pose>(frame, [&](const Pose& m) { handler_.on_pose(m); }); break;
    case Walls::kId: ok = decode<Walls>(frame, [&](const Walls& m) { handler_.on_walls(m); }); break;
    case SlamState::kId: ok = decode<SlamState>(frame, [&](const SlamState& m) { handler_.on_slam_state(m); }); break;
    case NavState::kId: ok = decode<NavState>(frame, [&](const NavState& m) { handler_.on_nav_state(m); }); break;
    case SlamCommand::kId:
      ok = decode<SlamCommand>(frame, [&](const SlamCommand& m) { handler_.on_slam_command(m); });
      break;
    case NavFaults::kId: ok = decode<NavFaults>(frame, [&](const NavFaults& m) { handler_.on_nav_faults(m); }); break;
    default: break;  // unreachable: the decoder only passes ids from kMessages
  }
  if (ok) {
    ++messages_;
  } else {
    ++bad_payloads_;
  }
}

}  // namespace icam::boardlink
