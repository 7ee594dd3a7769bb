// libFuzzer: the boardlink receiver (protocol/boardlink/receiver, on the shared framing decoder), fed
// as tests/fuzz/fuzz_receiver.h describes.
#include "protocol/boardlink/receiver.h"
#include "tests/fuzz/fuzz_receiver.h"

namespace {
struct Sink final : icam::boardlink::Handler {};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_receiver<icam::boardlink::Receiver, Sink>(data, size);
}
