// libserialport on a machine that may have no serial ports at all (CI): the listing runs,
// and each way of naming the wrong thing gets its own kind of error and a clear message.
#include "rig/transport/serial_port_link.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "rig/transport/pty_link.h"
#include "rig/transport/transport_error.h"
#include "tests/rig/transport/temp_dir.h"

namespace rig::transport {
namespace {

ErrorKind kind_of_opening(const std::string& name) {
  try {
    SerialPortLink link(name, SerialOptions{});
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    return e.kind();
  }
  ADD_FAILURE() << name << " opened";
  return ErrorKind::kIo;
}

TEST(SerialPort, ListingRunsAndEveryEntryHasAName) {
  const std::vector<PortInfo> ports = list_serial_ports();
  for (const PortInfo& p : ports) {
    EXPECT_FALSE(p.name.empty());
    EXPECT_TRUE(p.transport == "native" || p.transport == "usb" || p.transport == "bluetooth");
    if (p.transport != "usb") {
      EXPECT_FALSE(p.usb_vid.has_value());
    }
  }
}

TEST(SerialPort, APortThatDoesNotExistIsNotFound) {
  const std::string name = "/dev/ttyICAM_DOES_NOT_EXIST";
  try {
    SerialPortLink link(name, SerialOptions{});
    FAIL() << "opened";
  } catch (const TransportError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kNotFound);
    const std::string text = e.what();
    EXPECT_NE(text.find(name), std::string::npos) << text;
    EXPECT_NE(text.find("does not exist"), std::string::npos) << text;
    EXPECT_NE(text.find("benchrig ports"), std::string::npos) << text;
  }
}

TEST(SerialPort, ARegularFileIsNotASerialPort) {
  testing::TempDir dir;
  { std::ofstream(dir / "file") << "x"; }
  EXPECT_EQ(kind_of_opening((dir / "file").string()), ErrorKind::kNotASerialPort);
}

TEST(SerialPort, ACharacterDeviceThatIsNoTtyIsNotASerialPort) {
  EXPECT_EQ(kind_of_opening("/dev/null"), ErrorKind::kNotASerialPort);
}

TEST(SerialPort, APtyIsRefusedWithAPointerToThePtyTransport) {
  testing::TempDir dir;
  PtyLink pty(dir / "p");
  try {
    SerialPortLink link(pty.slave_path(), SerialOptions{});
    FAIL() << "libserialport opened a pty";
  } catch (const TransportError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kNotASerialPort);
    EXPECT_NE(std::string(e.what()).find("--target external"), std::string::npos) << e.what();
  }
}

TEST(SerialPort, KindsHaveStableNames) {
  EXPECT_EQ(to_string(ErrorKind::kNotFound), "not found");
  EXPECT_EQ(to_string(ErrorKind::kPermission), "permission denied");
  EXPECT_EQ(to_string(ErrorKind::kBusy), "busy");
}

}  // namespace
}  // namespace rig::transport
