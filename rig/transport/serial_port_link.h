// A real serial port (the bench with boards), driven through libserialport so the rig runs
// the same on Linux, macOS and Windows. libserialport does not open ptys (it looks the
// device up in the system's port registry): the CI wires are PtyLink.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rig/transport/byte_link.h"

struct sp_port;  // libserialport's handle; its header stays out of ours.

namespace rig::transport {

enum class FlowControl { kNone, kRtsCts, kXonXoff };

// Parameter table of a serial port. The frame is always 8N1: every ICAM line uses it, and
// the pacer's 10 bits per byte assumes it.
struct SerialOptions {
  uint32_t bit_rate = 115200;  // bits/s, any rate the driver accepts
  FlowControl flow_control = FlowControl::kNone;
};

class SerialPortLink : public ByteLink {
 public:
  // Opens port_name (e.g. /dev/ttyUSB0, COM3) read/write. Throws TransportError with the
  // kind of fault: kNotFound, kPermission, kBusy, kNotASerialPort, kBadSetting, kIo.
  SerialPortLink(const std::string& port_name, const SerialOptions& options);
  ~SerialPortLink() override;
  SerialPortLink(const SerialPortLink&) = delete;
  SerialPortLink& operator=(const SerialPortLink&) = delete;

  std::string name() const override { return name_; }
  std::size_t read_available(std::span<uint8_t> out) override;
  std::size_t write(std::span<const uint8_t> bytes) override;
  uint32_t bit_rate() const override { return options_.bit_rate; }
  int fd() const override { return fd_; }

  // The port is the rig's UART: its rate changes with the twin's (after SCIP's SS, for
  // example). set_bit_rate waits (sp_drain) until what was written has been sent at the old
  // rate, then switches.
  bool rig_sets_bit_rate() const override { return true; }
  void set_bit_rate(uint32_t bits_per_s) override;

 private:
  std::string name_;
  SerialOptions options_;
  sp_port* port_ = nullptr;
  int fd_ = -1;
};

// One line of `benchrig ports`.
struct PortInfo {
  std::string name;         // what to pass to SerialPortLink
  std::string description;  // libserialport's human description
  std::string transport;    // "native", "usb", "bluetooth"
  std::optional<uint16_t> usb_vid;
  std::optional<uint16_t> usb_pid;
  std::string usb_manufacturer;
  std::string usb_product;
  std::string usb_serial;
};

// The serial ports the system knows (possibly none). Throws TransportError(kIo) only when
// the enumeration itself fails.
std::vector<PortInfo> list_serial_ports();

}  // namespace rig::transport
