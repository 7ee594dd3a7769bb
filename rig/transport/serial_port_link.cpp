#include "rig/transport/serial_port_link.h"

#include <libserialport.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "rig/transport/transport_error.h"

namespace rig::transport {
namespace {

// libserialport's own text for the last SP_ERR_FAIL (the OS's message).
std::string last_os_message() {
  char* text = sp_last_error_message();
  std::string out = text ? text : "unknown error";
  sp_free_error_message(text);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// Maps an OS error code to the side at fault.
ErrorKind kind_for_os_error(int code) {
  switch (code) {
    case ENOENT:
    case ENODEV:
    case ENXIO: return ErrorKind::kNotFound;
    case EACCES:
    case EPERM: return ErrorKind::kPermission;
    case EBUSY: return ErrorKind::kBusy;
    case ENOTTY: return ErrorKind::kNotASerialPort;
    default: return ErrorKind::kIo;
  }
}

std::string hint_for(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kNotFound: return " (check the name with `benchrig ports`; is it plugged in?)";
    case ErrorKind::kPermission:
      return " (add your user to the group owning the device, e.g. dialout, and log in again)";
    case ErrorKind::kBusy: return " (another program has it open)";
    default: return "";
  }
}

[[noreturn]] void fail(ErrorKind kind, const std::string& port, const std::string& what) {
  throw TransportError(kind, "serial port " + port + ": " + what + hint_for(kind));
}

// Checks a libserialport result in the middle of opening or configuring; arg_kind is whom a
// refusal of this step blames.
void check(sp_return r, const std::string& port, const char* step, ErrorKind arg_kind) {
  if (r == SP_OK) return;
  if (r == SP_ERR_FAIL) {
    // EINVAL from the driver means "not this setting": the caller's choice, not the OS.
    const int code = sp_last_error_code();
    const ErrorKind kind = code == EINVAL ? arg_kind : kind_for_os_error(code);
    fail(kind, port, std::string(step) + ": " + last_os_message());
  }
  if (r == SP_ERR_SUPP) fail(ErrorKind::kBadSetting, port, std::string(step) + ": not supported");
  if (r == SP_ERR_MEM) fail(ErrorKind::kIo, port, std::string(step) + ": out of memory");
  fail(arg_kind, port, std::string(step) + ": refused");
}

sp_flowcontrol to_sp(FlowControl f) {
  switch (f) {
    case FlowControl::kRtsCts: return SP_FLOWCONTROL_RTSCTS;
    case FlowControl::kXonXoff: return SP_FLOWCONTROL_XONXOFF;
    case FlowControl::kNone: break;
  }
  return SP_FLOWCONTROL_NONE;
}

std::string c_str_or_empty(const char* s) { return s ? s : ""; }

}  // namespace

SerialPortLink::SerialPortLink(const std::string& port_name, const SerialOptions& options)
    : name_(port_name), options_(options) {
  // libserialport reports a missing device as "invalid argument" (it fails to find it in
  // the registry), which would blame the wrong party: ask the file system first.
  struct stat st {};
  if (::stat(port_name.c_str(), &st) != 0) {
    const ErrorKind kind = kind_for_os_error(errno) == ErrorKind::kPermission
                               ? ErrorKind::kPermission
                               : ErrorKind::kNotFound;
    fail(kind, port_name, std::string("does not exist: ") + std::strerror(errno));
  }
  if (!S_ISCHR(st.st_mode)) fail(ErrorKind::kNotASerialPort, port_name, "not a character device");

  if (sp_get_port_by_name(port_name.c_str(), &port_) != SP_OK) {
    port_ = nullptr;
    fail(ErrorKind::kNotASerialPort, port_name,
         "the system does not list it as a serial port (a pty? benchrig run --target external drives ptys)");
  }
  try {
    check(sp_open(port_, SP_MODE_READ_WRITE), port_name, "open", ErrorKind::kNotASerialPort);
    check(sp_set_baudrate(port_, static_cast<int>(options_.bit_rate)), port_name,
          "set bit rate", ErrorKind::kBadSetting);
    check(sp_set_bits(port_, 8), port_name, "set data bits", ErrorKind::kBadSetting);
    check(sp_set_parity(port_, SP_PARITY_NONE), port_name, "set parity", ErrorKind::kBadSetting);
    check(sp_set_stopbits(port_, 1), port_name, "set stop bits", ErrorKind::kBadSetting);
    check(sp_set_flowcontrol(port_, to_sp(options_.flow_control)), port_name,
          "set flow control", ErrorKind::kBadSetting);
    check(sp_get_port_handle(port_, &fd_), port_name, "get handle", ErrorKind::kIo);
  } catch (...) {
    sp_close(port_);
    sp_free_port(port_);
    port_ = nullptr;
    throw;
  }
}

SerialPortLink::~SerialPortLink() {
  if (port_) {
    sp_close(port_);
    sp_free_port(port_);
  }
}

std::size_t SerialPortLink::read_available(std::span<uint8_t> out) {
  if (out.empty()) return 0;
  const sp_return r = sp_nonblocking_read(port_, out.data(), out.size());
  if (r >= 0) return static_cast<std::size_t>(r);
  fail(r == SP_ERR_FAIL ? kind_for_os_error(sp_last_error_code()) : ErrorKind::kIo, name_,
       "read: " + last_os_message());
}

std::size_t SerialPortLink::write(std::span<const uint8_t> bytes) {
  if (bytes.empty()) return 0;
  const sp_return r = sp_nonblocking_write(port_, bytes.data(), bytes.size());
  if (r >= 0) return static_cast<std::size_t>(r);
  fail(r == SP_ERR_FAIL ? kind_for_os_error(sp_last_error_code()) : ErrorKind::kIo, name_,
       "write: " + last_os_message());
}

void SerialPortLink::set_bit_rate(uint32_t bits_per_s) {
  if (bits_per_s == options_.bit_rate) return;
  // A UART's rate register applies to the byte being shifted out: without the drain, the
  // tail of the reply that announced the change (SCIP SS's 00) would go at the new rate.
  check(sp_drain(port_), name_, "drain before changing the bit rate", ErrorKind::kIo);
  check(sp_set_baudrate(port_, static_cast<int>(bits_per_s)), name_, "set bit rate",
        ErrorKind::kBadSetting);
  options_.bit_rate = bits_per_s;
}

std::vector<PortInfo> list_serial_ports() {
  sp_port** list = nullptr;
  const sp_return r = sp_list_ports(&list);
  if (r != SP_OK) {
    throw TransportError(ErrorKind::kIo, "listing serial ports failed: " + last_os_message());
  }
  std::vector<PortInfo> ports;
  for (sp_port** p = list; *p; ++p) {
    PortInfo info;
    info.name = c_str_or_empty(sp_get_port_name(*p));
    info.description = c_str_or_empty(sp_get_port_description(*p));
    switch (sp_get_port_transport(*p)) {
      case SP_TRANSPORT_USB: {
        info.transport = "usb";
        int vid = 0, pid = 0;
        if (sp_get_port_usb_vid_pid(*p, &vid, &pid) == SP_OK) {
          info.usb_vid = static_cast<uint16_t>(vid);
          info.usb_pid = static_cast<uint16_t>(pid);
        }
        info.usb_manufacturer = c_str_or_empty(sp_get_port_usb_manufacturer(*p));
        info.usb_product = c_str_or_empty(sp_get_port_usb_product(*p));
        info.usb_serial = c_str_or_empty(sp_get_port_usb_serial(*p));
        break;
      }
      case SP_TRANSPORT_BLUETOOTH: info.transport = "bluetooth"; break;
      case SP_TRANSPORT_NATIVE: info.transport = "native"; break;
    }
    ports.push_back(std::move(info));
  }
  sp_free_port_list(list);
  return ports;
}

}  // namespace rig::transport
