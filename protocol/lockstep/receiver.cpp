#include "protocol/lockstep/receiver.h"

// The shared receiver (protocol/framing/receiver.h), instantiated once for this link.
template class icam::framing::Receiver<icam::lockstep::ReceiverLink>;

namespace icam::lockstep {

void Receiver::note_time(uint64_t t_us) {
  if (have_t_ && t_us < last_t_us_) ++time_reversals_;
  last_t_us_ = t_us;
  have_t_ = true;
}

void Receiver::on_run_until(const RunUntil& m) {
  note_time(m.t_us);
  handler_.on_run_until(m);
}

void Receiver::on_done(const Done& m) {
  note_time(m.t_us);
  handler_.on_done(m);
}

}  // namespace icam::lockstep
