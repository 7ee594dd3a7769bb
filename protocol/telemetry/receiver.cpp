#include "protocol/telemetry/receiver.h"

// The shared receiver (protocol/framing/receiver.h), instantiated once for this link.
template class icam::framing::Receiver<icam::telemetry::ReceiverLink>;
