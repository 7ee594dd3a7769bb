// libFuzzer: the lockstep receiver (protocol/lockstep/receiver, on the shared framing decoder), fed
// as tests/fuzz/fuzz_receiver.h describes.
#include "protocol/lockstep/receiver.h"
#include "tests/fuzz/fuzz_receiver.h"

namespace {
struct Sink final : icam::lockstep::Handler {};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_receiver<icam::lockstep::Receiver, Sink>(data, size);
}
