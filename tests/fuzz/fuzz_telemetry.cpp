// libFuzzer: the telemetry receiver (protocol/telemetry/receiver, on the shared framing decoder), fed
// as tests/fuzz/fuzz_receiver.h describes.
#include "protocol/telemetry/receiver.h"
#include "tests/fuzz/fuzz_receiver.h"

namespace {
struct Sink final : icam::telemetry::Handler {};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_receiver<icam::telemetry::Receiver, Sink>(data, size);
}
