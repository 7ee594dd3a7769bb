#include "target/drivers/scip/command_sender.h"

#include "protocol/scip/command_builder.h"

namespace icam::drivers {

void CommandSender::begin(bool broken_line) {
  size_ = 0;
  sent_ = 0;
  if (broken_line) bytes_[size_++] = '\n';
}

bool CommandSender::append(const scip::Command& cmd) {
  const size_t n = scip::format_command(cmd, bytes_ + size_, kCapacity - size_);
  if (n == 0) {
    size_ = 0;
    return false;
  }
  size_ += n;
  return true;
}

bool CommandSender::start(const scip::Command& cmd) {
  begin(sent_ > 0 && sent_ < size_);
  return append(cmd);
}

void CommandSender::start_empty_line() {
  // A broken line is ended by this LF anyway.
  begin(false);
  bytes_[size_++] = '\n';
}

bool CommandSender::start_after_empty_line(const scip::Command& cmd) {
  begin(true);
  return append(cmd);
}

bool CommandSender::pump(hal::Uart& uart) {
  if (done()) return false;
  sent_ += uart.write(bytes_ + sent_, size_ - sent_);
  return !done();
}

}  // namespace icam::drivers
