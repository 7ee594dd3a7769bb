// The pty wire as a host build of the firmware uses it: open the symlinked slave, talk,
// close, reopen, talk again, while the rig's master never sees EOF or EIO.
#include "rig/transport/pty_link.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <vector>

#include "rig/transport/termios_rate.h"
#include "rig/transport/transport_error.h"
#include "tests/rig/transport/temp_dir.h"

namespace rig::transport {
namespace {

using namespace std::chrono_literals;
using testing::TempDir;

// The client side: what the firmware's host port does with the path it is given.
class Client {
 public:
  explicit Client(const std::filesystem::path& path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) throw std::runtime_error("client open failed");
  }
  ~Client() { close(); }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  int fd() const { return fd_; }
  void send(const std::string& s) {
    ASSERT_EQ(::write(fd_, s.data(), s.size()), static_cast<ssize_t>(s.size()));
  }
  // Reads until n bytes came or the timeout passed.
  std::string receive(std::size_t n, std::chrono::milliseconds timeout = 2000ms) {
    std::string got;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (got.size() < n && std::chrono::steady_clock::now() < deadline) {
      pollfd p{fd_, POLLIN, 0};
      ::poll(&p, 1, 20);
      char buf[256];
      const ssize_t r = ::read(fd_, buf, sizeof buf);
      if (r > 0) got.append(buf, static_cast<std::size_t>(r));
    }
    return got;
  }

 private:
  int fd_ = -1;
};

// Reads from the rig's master until n bytes came or the timeout passed.
std::string rig_receive(PtyLink& link, std::size_t n, std::chrono::milliseconds timeout = 2000ms) {
  std::string got;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (got.size() < n && std::chrono::steady_clock::now() < deadline) {
    pollfd p{link.fd(), POLLIN, 0};
    ::poll(&p, 1, 20);
    uint8_t buf[256];
    const std::size_t r = link.read_available(buf);
    got.append(reinterpret_cast<const char*>(buf), r);
  }
  return got;
}

void rig_send(PtyLink& link, const std::string& s) {
  ASSERT_EQ(link.write({reinterpret_cast<const uint8_t*>(s.data()), s.size()}), s.size());
}

TEST(PtyLink, SymlinkPointsAtTheSlave) {
  TempDir dir;
  PtyLink link(dir / "laser");
  ASSERT_TRUE(std::filesystem::is_symlink(dir / "laser"));
  EXPECT_EQ(std::filesystem::read_symlink(dir / "laser").string(), link.slave_path());
  EXPECT_EQ(link.slave_path().rfind("/dev/pts/", 0), 0u);
}

TEST(PtyLink, RoundTripBothWaysUnchanged) {
  TempDir dir;
  PtyLink link(dir / "laser");
  Client client(dir / "laser");
  // Every byte value, including CR, LF, ^C, ^D and XON/XOFF, which a cooked tty would eat.
  std::string all;
  for (int i = 0; i < 256; ++i) all.push_back(static_cast<char>(i));
  client.send(all);
  EXPECT_EQ(rig_receive(link, all.size()), all);
  rig_send(link, all);
  EXPECT_EQ(client.receive(all.size()), all);
}

TEST(PtyLink, ClientClosesAndReopensWithoutBreakingTheMaster) {
  TempDir dir;
  PtyLink link(dir / "vehicle");
  {
    Client client(dir / "vehicle");
    client.send("first");
    EXPECT_EQ(rig_receive(link, 5), "first");
    rig_send(link, "reply1");
    EXPECT_EQ(client.receive(6), "reply1");
  }
  // Nobody has the port open now: the master reads nothing (not EIO) and accepts writes.
  uint8_t buf[16];
  EXPECT_EQ(link.read_available(buf), 0u);
  rig_send(link, "lost");
  link.discard_unread_output();  // as a UART with nobody listening would have lost them

  Client again(dir / "vehicle");
  again.send("second");
  EXPECT_EQ(rig_receive(link, 6), "second");
  rig_send(link, "reply2");
  EXPECT_EQ(again.receive(6), "reply2");
}

TEST(PtyLink, CountsItsClientsButNotItsOwnHold) {
  TempDir dir;
  PtyLink link(dir / "laser");
  EXPECT_EQ(link.client_count(), 0);
  {
    Client a(dir / "laser");
    EXPECT_EQ(link.client_count(), 1);
    Client b(link.slave_path());  // by the slave's own name too
    EXPECT_EQ(link.client_count(), 2);
    a.close();
    EXPECT_EQ(link.client_count(), 1);
  }
  EXPECT_EQ(link.client_count(), 0);
  link.reopen();  // a new pair starts from no client
  EXPECT_EQ(link.client_count(), 0);
  Client c(dir / "laser");
  EXPECT_EQ(link.client_count(), 1);
  EXPECT_FALSE(link.rig_sets_bit_rate());  // its client sets the rate
  EXPECT_THROW(link.set_bit_rate(57600), TransportError);
}

TEST(PtyLink, BitRateIsWhatTheClientSet) {
  TempDir dir;
  PtyLink link(dir / "laser", 19200);
  EXPECT_EQ(link.bit_rate(), 19200u);
  Client client(dir / "laser");
  for (uint32_t rate : {9600u, 57600u, 115200u, 230400u, 500000u}) {
    termios t{};
    ASSERT_EQ(::tcgetattr(client.fd(), &t), 0);
    ::cfmakeraw(&t);
    ASSERT_EQ(::cfsetospeed(&t, static_cast<speed_t>(*speed_code_for(rate))), 0);
    ASSERT_EQ(::cfsetispeed(&t, static_cast<speed_t>(*speed_code_for(rate))), 0);
    ASSERT_EQ(::tcsetattr(client.fd(), TCSANOW, &t), 0);
    EXPECT_EQ(link.bit_rate(), rate);
  }
}

TEST(PtyLink, BitRateWithoutAClassicCodeReadsBackThroughTermios2) {
  // SCIP's SS allows 250000 and 750000, which have no Bxxx code.
  TempDir dir;
  PtyLink link(dir / "laser");
  Client client(dir / "laser");
  for (uint32_t rate : {250000u, 750000u}) {
    set_bit_rate(client.fd(), rate);
    EXPECT_EQ(link.bit_rate(), rate);
  }
}

TEST(PtyLink, CablePullHangsUpTheClientAndReopenWorks) {
  TempDir dir;
  PtyLink link(dir / "laser");
  Client client(dir / "laser");
  const std::string old_slave = link.slave_path();
  link.close();
  EXPECT_FALSE(link.is_open());
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(dir / "laser")));
  pollfd p{client.fd(), POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 500), 1);
  EXPECT_TRUE(p.revents & POLLHUP);
  uint8_t buf[4];
  EXPECT_THROW(link.read_available(buf), TransportError);

  link.reopen();
  ASSERT_TRUE(link.is_open());
  EXPECT_EQ(std::filesystem::read_symlink(dir / "laser").string(), link.slave_path());
  Client fresh(dir / "laser");
  fresh.send("hi");
  EXPECT_EQ(rig_receive(link, 2), "hi");
}

TEST(PtyLink, ReplacesAStaleSymlinkButNotARealFile) {
  TempDir dir;
  std::filesystem::create_symlink("/dev/pts/does-not-exist", dir / "stale");
  PtyLink link(dir / "stale");
  EXPECT_EQ(std::filesystem::read_symlink(dir / "stale").string(), link.slave_path());

  { std::ofstream(dir / "real.txt") << "keep me"; }
  try {
    PtyLink refused(dir / "real.txt");
    FAIL() << "a regular file was replaced";
  } catch (const TransportError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBusy);
    EXPECT_NE(std::string(e.what()).find("not a symlink"), std::string::npos);
  }
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "real.txt"));
}

TEST(PtyLink, AFullLineTakesWhatFitsWithoutBlockingOrThrowing) {
  // Nobody reads: the kernel's buffer fills and write() says how much it took, so the
  // caller keeps the rest (the loop never blocks inside a link).
  TempDir dir;
  PtyLink link(dir / "laser");
  const std::vector<uint8_t> big(1 << 20, 0x41);
  std::size_t taken = link.write(big);
  EXPECT_GT(taken, 0u);
  EXPECT_LT(taken, big.size());
  // The kernel moves bytes from the pty's write side to the reader's input buffer in a worker,
  // so room can open up just after a full write (one CI run under load saw a second write take
  // bytes). What matters: writes stay non-blocking and end up taking nothing while the buffers
  // are full, and the buffers are finite.
  constexpr int kMaxWrites = 1000;
  std::size_t more = 0;
  for (int i = 0; i < kMaxWrites && (more = link.write(big)) != 0; ++i) taken += more;
  EXPECT_EQ(more, 0u);
  EXPECT_LT(taken, big.size());
  // Dropping what nobody read makes room again.
  link.discard_unread_output();
  EXPECT_GT(link.write(big), 0u);
}

TEST(PtyLink, DestructorRemovesTheLink) {
  TempDir dir;
  { PtyLink link(dir / "telemetry"); }
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(dir / "telemetry")));
}

}  // namespace
}  // namespace rig::transport
