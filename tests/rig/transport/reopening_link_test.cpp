// A port that vanishes and comes back (a USB adapter pulled and plugged in): the link says
// so once, counts it, loses what is written meanwhile, retries no faster than its period,
// and carries bytes again through the new port. The ports are real ptys; "absent" is the
// opener refusing as SerialPortLink does for a device node that is not there.
#include "rig/transport/reopening_link.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "rig/transport/pty_link.h"
#include "rig/transport/transport_error.h"
#include "tests/rig/transport/fake_serial_port.h"
#include "tests/rig/transport/temp_dir.h"

namespace rig::transport {
namespace {

using testing::TempDir;

struct Recorded {
  PortEvent event;
  std::string port, why;
};

class ReopeningLinkTest : public ::testing::Test {
 protected:
  ReopeningLink make() {
    ReopenOptions o;
    o.retry_period_s = 0.5;
    return ReopeningLink(
        "laser",
        [this]() -> std::unique_ptr<ByteLink> {
          ++opens;
          if (!present) throw TransportError(ErrorKind::kNotFound, "serial port laser: does not exist");
          return std::make_unique<PtyLink>(dir / "laser", 115200);
        },
        o);
  }
  // The board's side: opens the symlink, writes, returns the fd.
  int board_open() {
    const int fd = ::open((dir / "laser").c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    EXPECT_GE(fd, 0);
    return fd;
  }
  static std::string read_all(ByteLink& link) {
    std::string got;
    std::vector<uint8_t> buf(256);
    for (int i = 0; i < 200 && got.empty(); ++i) {
      pollfd p{link.fd(), POLLIN, 0};
      ::poll(&p, 1, 10);
      for (std::size_t n; (n = link.read_available(buf)) > 0;) got.append(buf.begin(), buf.begin() + n);
    }
    return got;
  }

  TempDir dir;
  bool present = true;
  int opens = 0;
};

TEST_F(ReopeningLinkTest, TheFirstOpenFailurePropagates) {
  present = false;
  try {
    make();
    FAIL() << "expected TransportError";
  } catch (const TransportError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kNotFound);
  }
}

TEST_F(ReopeningLinkTest, VanishesOnceCountsLossesAndComesBack) {
  ReopeningLink link = make();
  std::vector<Recorded> events;
  link.set_listener([&](PortEvent e, const std::string& port, const std::string& why) { events.push_back({e, port, why}); });
  ASSERT_TRUE(link.is_up());

  int board = board_open();
  ASSERT_EQ(::write(board, "QT\n", 3), 3);
  EXPECT_EQ(read_all(link), "QT\n");

  // The adapter is pulled: the device node goes, and the open port fails on the next read.
  present = false;
  static_cast<PtyLink*>(link.inner())->close();
  std::vector<uint8_t> buf(64);
  EXPECT_EQ(link.read_available(buf), 0u);
  EXPECT_EQ(link.read_available(buf), 0u);
  ASSERT_EQ(events.size(), 1u) << "one vanish, however many reads fail";
  EXPECT_EQ(events[0].event, PortEvent::kVanished);
  EXPECT_EQ(events[0].port, "laser");
  EXPECT_FALSE(events[0].why.empty());
  EXPECT_FALSE(link.is_up());
  EXPECT_EQ(link.fd(), -1);
  EXPECT_EQ(link.vanished_count(), 1u);
  EXPECT_EQ(link.bit_rate(), 115200u) << "the rate is remembered while the port is away";

  const std::vector<uint8_t> scan(100, 'x');
  EXPECT_EQ(link.write(scan), scan.size()) << "taken, as a cut line takes them";
  EXPECT_EQ(link.bytes_lost_while_down(), scan.size());

  // Retries: none before one period after the loss, then one per period while absent.
  const int opens_before = opens;
  link.maintain(10.0);
  link.maintain(10.2);
  EXPECT_EQ(opens, opens_before);
  link.maintain(10.6);
  EXPECT_EQ(opens, opens_before + 1);
  link.maintain(10.7);
  EXPECT_EQ(opens, opens_before + 1) << "no faster than the retry period";
  EXPECT_FALSE(link.is_up());
  EXPECT_NE(link.last_error().find("does not exist"), std::string::npos) << link.last_error();

  // Plugged back: the next attempt opens it, and bytes flow through the new port.
  present = true;
  link.maintain(11.2);
  ASSERT_TRUE(link.is_up());
  EXPECT_EQ(link.reopened_count(), 1u);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].event, PortEvent::kBack);
  ::close(board);
  board = board_open();
  ASSERT_EQ(::write(board, "PP\n", 3), 3);
  EXPECT_EQ(read_all(link), "PP\n");
  const std::string reply = "PP\n00P\n\n";
  EXPECT_EQ(link.write({reinterpret_cast<const uint8_t*>(reply.data()), reply.size()}), reply.size());
  char got[32] = {};
  ssize_t n = -1;
  for (int i = 0; i < 100 && n <= 0; ++i) {
    pollfd p{board, POLLIN, 0};
    ::poll(&p, 1, 10);
    n = ::read(board, got, sizeof got);
  }
  EXPECT_EQ(std::string(got, n > 0 ? static_cast<std::size_t>(n) : 0), reply);
  EXPECT_EQ(link.bytes_lost_while_down(), scan.size()) << "nothing lost once it is back";
  ::close(board);
}

TEST_F(ReopeningLinkTest, AClosedDescriptorFoundByMaintainIsAVanish) {
  ReopeningLink link = make();
  int vanished = 0;
  link.set_listener([&](PortEvent e, const std::string&, const std::string&) { vanished += e == PortEvent::kVanished; });
  link.maintain(0.0);
  EXPECT_TRUE(link.is_up()) << "a healthy port stays up";
  static_cast<PtyLink*>(link.inner())->close();
  link.maintain(0.1);
  EXPECT_EQ(vanished, 1);
  EXPECT_FALSE(link.is_up());
}


// A serial port is the twin's UART: the rate the rig set is set again on the port that comes
// back (the opener opens at the first one), also when it was set while the port was gone.
TEST(ReopeningLinkRate, TheRateSetIsKeptAcrossAVanishedPort) {
  std::vector<testing::FakeSerialPort*> ports;
  ReopenOptions o;
  o.retry_period_s = 0.5;
  ReopeningLink link(
      "laser",
      [&]() -> std::unique_ptr<ByteLink> {
        auto p = std::make_unique<testing::FakeSerialPort>(19200);
        ports.push_back(p.get());
        return p;
      },
      o);
  ASSERT_TRUE(link.rig_sets_bit_rate());
  link.set_bit_rate(115200);
  EXPECT_EQ(ports[0]->bit_rate(), 115200u);
  EXPECT_EQ(link.bit_rate(), 115200u);

  ports[0]->pull();
  std::vector<uint8_t> buf(16);
  EXPECT_EQ(link.read_available(buf), 0u);
  ASSERT_FALSE(link.is_up());
  EXPECT_TRUE(link.rig_sets_bit_rate());  // still a serial port while it is gone
  EXPECT_EQ(link.bit_rate(), 115200u);
  link.maintain(10.0);
  link.maintain(10.6);
  ASSERT_TRUE(link.is_up());
  ASSERT_EQ(ports.size(), 2u);
  EXPECT_EQ(ports[1]->bit_rate(), 115200u);

  ports[1]->pull();
  EXPECT_EQ(link.read_available(buf), 0u);
  link.set_bit_rate(57600);  // RS or SS while the adapter is out
  EXPECT_EQ(link.bit_rate(), 57600u);
  link.maintain(20.0);
  link.maintain(20.6);
  ASSERT_TRUE(link.is_up());
  EXPECT_EQ(ports[2]->bit_rate(), 57600u);
  EXPECT_EQ(link.reopened_count(), 2u);
}

TEST_F(ReopeningLinkTest, APtyBehindItSetsNoRate) {
  ReopeningLink link = make();
  EXPECT_FALSE(link.rig_sets_bit_rate());
  EXPECT_THROW(link.set_bit_rate(57600), TransportError);
}

}  // namespace
}  // namespace rig::transport
