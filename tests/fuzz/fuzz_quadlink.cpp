// libFuzzer: the quadlink receiver (protocol/quadlink/receiver, on the shared framing decoder), fed
// as tests/fuzz/fuzz_receiver.h describes.
#include "protocol/quadlink/receiver.h"
#include "tests/fuzz/fuzz_receiver.h"

namespace {
struct Sink final : icam::quadlink::Handler {};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_receiver<icam::quadlink::Receiver, Sink>(data, size);
}
