// The rig's side of lockstep (DESIGN.md "Time", protocol/lockstep/README.md): the rig owns
// simulated time. Each tick it writes the bytes due into each pty, tells the firmware "run
// until t" with how many bytes it has written into each port so far, and waits for "done t"
// with the firmware's own counts; it reads the ptys until it has that many from each, so a
// tick is complete however the kernel chunked the bytes. Same seed, same bytes.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "protocol/lockstep/receiver.h"
#include "rig/sim/wire.h"

namespace rig::sim {

struct LockstepOptions {
  int reply_timeout_ms = 10000;  // ms: a firmware silent this long is hung (a rig fault)
};

class LockstepMaster final : private icam::lockstep::Handler {
 public:
  // fd: the rig's end of the clock channel (a socketpair; made blocking with a receive
  // time-out). wires: in the order of `kinds`.
  LockstepMaster(int fd, std::vector<Wire*> wires, std::vector<icam::lockstep::PortKind> kinds,
                 LockstepOptions options = {});

  // Hello both ways. Throws std::runtime_error when the firmware does not answer.
  void handshake(uint64_t start_t_us);
  // One tick: RunUntil(t) with the rig's counts, then Done(t) and every byte it counts.
  // Board bytes are queued on each wire as sent from tick_start_s. Throws on a fault.
  void run_until(uint64_t t_us, double tick_start_s);
  void quit(icam::lockstep::QuitReason reason);

  uint64_t ticks() const { return ticks_; }

 private:
  void on_hello(const icam::lockstep::Hello& m) override;
  void on_done(const icam::lockstep::Done& m) override;
  void on_quit(const icam::lockstep::Quit& m) override;
  template <typename M>
  void send(const M& m);
  // Reads the clock channel and the wires until pred() or the time-out.
  template <typename Pred>
  void wait(Pred pred, const char* what, double tick_start_s);
  // ms: one sleep while waiting for the firmware (the reply time-out is checked between them)
  static constexpr int kPollSliceMs = 20;

  int fd_;
  std::vector<Wire*> wires_;
  std::vector<icam::lockstep::PortKind> kinds_;
  LockstepOptions options_;
  icam::lockstep::Receiver rx_;
  icam::framing::Encoder tx_;
  bool got_hello_ = false;
  bool got_done_ = false;
  bool got_quit_ = false;
  icam::lockstep::Done done_{};
  std::vector<uint64_t> received_;  // bytes read from each wire so far
  uint64_t ticks_ = 0;
};

}  // namespace rig::sim
